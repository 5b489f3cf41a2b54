// The one place that turns a backend name into a backend: "reference" (the
// CPU oracle) or "opencl" (any OpenCL device: PoCL, or the FPGA through
// --binary), for either engine.
#pragma once

#include <memory>
#include <string>

#include "cl_device.hpp"
#include "hash_backend.hpp"
#include "map_engine.hpp"
#include "paper_backend.hpp"

namespace esoc {

// Throws std::invalid_argument for another name.
std::unique_ptr<PaperBackend> make_paper_backend(const std::string& name, const Params& params,
                                                 const OpenClOptions& options = {});
std::unique_ptr<HashBackend> make_hash_backend(const std::string& name, const Params& params,
                                               const OpenClOptions& options = {});

// The engine params.engine names, on that backend.
std::unique_ptr<MapEngine> make_engine(const std::string& backend, const Params& params,
                                       const OpenClOptions& options = {});

}  // namespace esoc
