#include "opencl/backend_factory.hpp"

#include <stdexcept>

#include "core/hash_engine.hpp"
#include "opencl/opencl_hash_backend.hpp"
#include "opencl/opencl_paper_backend.hpp"
#include "core/paper_engine.hpp"
#include "core/reference_backend.hpp"

namespace esoc {
void check_backend_name(const std::string& name, const std::string& what) {
  if (name != "reference" && name != "opencl")
    throw std::invalid_argument(what + ": expected opencl or reference, found '" + name + "'");
}

std::unique_ptr<PaperBackend> make_paper_backend(const std::string& name, const Params& params,
                                                 const OpenClOptions& options) {
  check_backend_name(name);
  if (name == "reference") return std::make_unique<ReferencePaperBackend>(params);
  return std::make_unique<OpenClPaperBackend>(params, options);
}

std::unique_ptr<HashBackend> make_hash_backend(const std::string& name, const Params& params,
                                               const OpenClOptions& options) {
  check_backend_name(name);
  if (options.onchip) throw std::invalid_argument("the hash engine has no on-chip (FPGA) variant");
  if (name == "reference") return std::make_unique<ReferenceHashBackend>(params);
  return std::make_unique<OpenClHashBackend>(params, options);
}

HashBackendMaker hash_backend_maker(const std::string& name, const OpenClOptions& options) {
  check_backend_name(name);
  return [name, options](const Params& params) { return make_hash_backend(name, params, options); };
}

std::unique_ptr<MapEngine> make_engine(const std::string& backend, const Params& params,
                                       const OpenClOptions& options) {
  if (params.engine == Engine::Hash)
    return std::make_unique<HashEngine>(make_hash_backend(backend, params, options), hash_backend_maker(backend, options),
                                        params);
  return std::make_unique<PaperEngine>(params, make_paper_backend(backend, params, options));
}

Pipeline make_pipeline(const std::string& backend, const Params& params, const OpenClOptions& options) {
  if (params.engine == Engine::Paper || params.registration.mode == Registration::Off)
    return Pipeline(params, make_engine(backend, params, options));
  auto engine = std::make_unique<HashEngine>(make_hash_backend(backend, params, options),
                                             hash_backend_maker(backend, options), params);
  auto registrar = std::make_unique<Registrar>(params, *engine, hash_backend_maker(backend, options));
  return Pipeline(params, std::move(engine), std::move(registrar));
}

}  // namespace esoc
