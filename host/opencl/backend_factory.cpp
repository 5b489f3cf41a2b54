#include "backend_factory.hpp"

#include <stdexcept>

#include "hash_engine.hpp"
#include "opencl_hash_backend.hpp"
#include "opencl_paper_backend.hpp"
#include "paper_engine.hpp"
#include "reference_backend.hpp"

namespace esoc {
namespace {

void check_name(const std::string& name) {
  if (name != "reference" && name != "opencl")
    throw std::invalid_argument("backend: expected opencl or reference, found '" + name + "'");
}

}  // namespace

std::unique_ptr<PaperBackend> make_paper_backend(const std::string& name, const Params& params,
                                                 const OpenClOptions& options) {
  check_name(name);
  if (name == "reference") return std::make_unique<ReferencePaperBackend>(params);
  return std::make_unique<OpenClPaperBackend>(params, options);
}

std::unique_ptr<HashBackend> make_hash_backend(const std::string& name, const Params& params,
                                               const OpenClOptions& options) {
  check_name(name);
  if (options.onchip) throw std::invalid_argument("the hash engine has no on-chip (FPGA) variant");
  if (name == "reference") return std::make_unique<ReferenceHashBackend>(params);
  return std::make_unique<OpenClHashBackend>(params, options);
}

std::unique_ptr<MapEngine> make_engine(const std::string& backend, const Params& params,
                                       const OpenClOptions& options) {
  if (params.engine == Engine::Hash) return std::make_unique<HashEngine>(params, make_hash_backend(backend, params, options));
  return std::make_unique<PaperEngine>(params, make_paper_backend(backend, params, options));
}

}  // namespace esoc
