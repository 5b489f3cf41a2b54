#include "output_paths.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "args.hpp"
#include "atomic_file.hpp"

namespace esoc::cli {
namespace {

namespace fs = std::filesystem;

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec) && !ec) return true;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

std::string name(const Output& o) { return "--" + o.flag + " " + o.path; }

// Whether a new file can be made in `dir`: by making one.
bool can_create_in(const fs::path& dir) {
  const fs::path probe = dir / (".esoc-lam-probe." + std::to_string(::getpid()));
  { std::ofstream f(probe); if (!f) return false; }
  std::error_code ignored;
  fs::remove(probe, ignored);
  return true;
}

}  // namespace

void check_outputs(const std::vector<Output>& outputs, const std::vector<std::string>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const Output& o = outputs[i];
    if (o.path.empty()) continue;
    std::error_code ec;
    if (fs::is_directory(o.path, ec)) throw UsageError(name(o) + ": is a directory; expected a file name");
    const fs::path dir = fs::absolute(o.path).parent_path();
    if (!fs::is_directory(dir, ec)) throw UsageError(name(o) + ": its folder " + dir.string() + " does not exist");
    if (!can_create_in(dir)) throw UsageError(name(o) + ": cannot create a file in " + dir.string() + " (read-only?)");
    for (const std::string& in : inputs)
      if (!in.empty() && same_file(o.path, in)) throw UsageError(name(o) + ": is the input " + in + "; refusing to overwrite an input");
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].path.empty() && same_file(o.path, outputs[j].path))
        throw UsageError(name(o) + ": is also " + name(outputs[j]) + "; give each output its own file");
  }
  for (const Output& o : outputs)
    if (!o.path.empty()) sweep_stale_temporaries(o.path);
}

void check_snapshot_dir(const std::string& dir, const std::vector<std::string>& inputs) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UsageError("--snapshot-dir " + dir + ": not a directory");
  for (const std::string& in : inputs)
    if (!in.empty() && fs::equivalent(fs::absolute(in).parent_path(), dir, ec))
      throw UsageError("--snapshot-dir " + dir + ": holds the input " + in + "; snapshots could overwrite inputs");
  if (!can_create_in(dir)) throw UsageError("--snapshot-dir " + dir + ": cannot create a file there (read-only?)");
  sweep_stale_temporaries_in(dir);
}

}  // namespace esoc::cli
