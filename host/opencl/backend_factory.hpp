// The one place that turns a backend name into a backend: "reference" (the
// CPU oracle) or "opencl" (any OpenCL device: PoCL, or the FPGA through
// --binary), for either engine.
#pragma once

#include <memory>
#include <string>

#include "opencl/cl_device.hpp"
#include "core/hash_backend.hpp"
#include "core/map_engine.hpp"
#include "core/pipeline.hpp"
#include "core/paper_backend.hpp"

namespace esoc {

// Throws std::invalid_argument for another name.
std::unique_ptr<PaperBackend> make_paper_backend(const std::string& name, const Params& params,
                                                 const OpenClOptions& options = {});
std::unique_ptr<HashBackend> make_hash_backend(const std::string& name, const Params& params,
                                               const OpenClOptions& options = {});

// Throws std::invalid_argument("<what>: expected opencl or reference, ...")
// unless `name` is a backend's.
void check_backend_name(const std::string& name, const std::string& what = "backend");

// New hash backends of the kind `name` names, on `options`' device.
HashBackendMaker hash_backend_maker(const std::string& name, const OpenClOptions& options = {});

// The engine params.engine names, on that backend.
std::unique_ptr<MapEngine> make_engine(const std::string& backend, const Params& params,
                                       const OpenClOptions& options = {});

// The pipeline of a run: that engine and, with registration on, the
// registrar on its map, whose coarse levels run on the same kind of backend.
Pipeline make_pipeline(const std::string& backend, const Params& params, const OpenClOptions& options = {});

}  // namespace esoc
