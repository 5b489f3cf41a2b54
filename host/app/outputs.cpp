#include "app/outputs.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <optional>
#include <set>

#include "app/usage_error.hpp"
#include "io/atomic_file.hpp"

namespace esoc::app {
namespace {

namespace fs = std::filesystem;

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec) && !ec) return true;
  return fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec);
}

struct Identity {
  dev_t device;
  ino_t inode;
};

std::optional<Identity> identity(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return Identity{st.st_dev, st.st_ino};
}

std::string name(const Output& o) { return "--" + o.flag + " " + o.path; }

// Whether a new file can be made beside `path`: by making one, named as
// its temporaries are, so that a run killed before removing it leaves what
// the next run's sweep removes.
bool can_create_beside(const std::string& path) {
  try {
    const Temporary probe(path);
    std::error_code ignored;
    fs::remove(probe.path(), ignored);
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

const char* kind_of(fs::file_type t) {
  switch (t) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

}  // namespace

std::string output_path(const std::string& flag, const std::string& path, Stream stream) {
  if (path.empty()) return path;  // not asked for
  if (path == kStdout) {
    if (stream == Stream::Allowed) return path;
    throw UsageError("--" + flag + " -: this output cannot go to stdout; give a file name");
  }
  std::error_code followed_ec;
  const fs::file_type followed = fs::status(path, followed_ec).type();  // the kernel's own reading of the links
  if (followed != fs::file_type::regular && followed != fs::file_type::not_found && followed != fs::file_type::none)
    throw UsageError("--" + flag + " " + path + ": is " + kind_of(followed) +
                     "; expected a regular file or a new file name");
  fs::path at = path;  // the links followed by hand: where the file is to be made
  for (int hops = 0;; ++hops) {  // 40: Linux's own bound on a chain of links
    std::error_code ec;
    if (fs::symlink_status(at, ec).type() != fs::file_type::symlink) return at.string();
    if (hops == 40) throw UsageError("--" + flag + " " + path + ": its symlinks loop");
    const fs::path target = fs::read_symlink(at, ec);
    if (ec) throw UsageError("--" + flag + " " + path + ": cannot read the link " + at.string() + ": " + ec.message());
    at = target.is_absolute() ? target : at.parent_path() / target;
  }
}

InputFiles input_files(const std::vector<std::string>& paths) {
  return [paths](const std::function<void(const std::string&)>& each) {
    for (const auto& p : paths)
      if (!p.empty()) each(p);
  };
}

void check_outputs(const std::vector<Output>& outputs, const InputFiles& inputs) {
  // Only an output that exists can be an input: those are compared by inode
  // with every input, one stat each.
  std::vector<std::pair<const Output*, Identity>> existing;
  for (const Output& o : outputs)
    if (const auto id = o.path.empty() || o.path == kStdout ? std::nullopt : identity(o.path))
      existing.emplace_back(&o, *id);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const Output& o = outputs[i];
    if (o.path.empty()) continue;
    if (o.path == kStdout) {
      for (std::size_t j = 0; j < i; ++j)
        if (outputs[j].path == kStdout) throw UsageError(name(o) + ": so is " + name(outputs[j]) + "; one output can go to stdout");
      continue;
    }
    if (output_path(o.flag, o.path) != o.path) throw std::logic_error(name(o) + ": a link not resolved by output_path");
    std::error_code ec;
    const fs::path dir = fs::absolute(o.path).parent_path();
    if (!fs::is_directory(dir, ec)) throw UsageError(name(o) + ": its folder " + dir.string() + " does not exist");
    if (!can_create_beside(o.path)) throw UsageError(name(o) + ": cannot create a file in " + dir.string() + " (read-only?)");
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].path.empty() && same_file(o.path, outputs[j].path))
        throw UsageError(name(o) + ": is also " + name(outputs[j]) + "; give each output its own file");
  }
  if (!existing.empty())
    inputs([&](const std::string& in) {
      const auto id = identity(in);
      for (const auto& [o, out] : existing)
        if (id && id->device == out.device && id->inode == out.inode)
          throw UsageError(name(*o) + ": is the input " + in + "; refusing to overwrite an input");
    });
  for (const Output& o : outputs)
    if (!o.path.empty() && o.path != kStdout) sweep_stale_temporaries(o.path);
}

void check_snapshot_dir(const std::string& dir, const InputFiles& inputs) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UsageError("--snapshot-dir " + dir + ": not a directory");
  std::set<std::string> folders;  // few: the inputs' folders by name, then each compared once
  std::string example;
  inputs([&](const std::string& in) {
    const fs::path folder = fs::path(in).parent_path().empty() ? fs::path(".") : fs::path(in).parent_path();
    if (folders.insert(folder.string()).second && fs::equivalent(folder, dir, ec) && example.empty()) example = in;
  });
  if (!example.empty())
    throw UsageError("--snapshot-dir " + dir + ": holds the input " + example + "; snapshots could overwrite inputs");
  if (!can_create_beside((fs::path(dir) / "snapshot").string()))
    throw UsageError("--snapshot-dir " + dir + ": cannot create a file there (read-only?)");
  sweep_stale_temporaries_in(dir);
}

}  // namespace esoc::app
