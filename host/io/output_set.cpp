#include "io/output_set.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/text.hpp"

namespace esoc {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHeader = "esoc-lam journal 1";

// A journal: "rename" + temporary + target, "remove" + path, one item a
// line, "end" last (a journal is renamed into place whole, so a missing end
// is a file someone else made).
struct Journal {
  std::vector<std::pair<std::string, std::string>> renames;
  std::vector<std::string> removals;
};

std::string text_of(const Journal& j) {
  std::ostringstream out;
  out << kHeader << "\n";
  for (const auto& [from, to] : j.renames) out << "rename\n" << from << "\n" << to << "\n";
  for (const auto& path : j.removals) out << "remove\n" << path << "\n";
  out << "end\n";
  return out.str();
}

Journal parse(const std::string& path) {
  std::istringstream in(read_file(path));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  auto bad = [&](std::size_t line, const std::string& what) {
    return std::runtime_error(path + ":" + std::to_string(line + 1) + ": " + what +
                              "; not an esoc-lam journal (remove it if no esoc-lam run writes there)");
  };
  if (lines.empty() || lines[0] != kHeader) throw bad(0, std::string("expected '") + kHeader + "'");
  Journal j;
  std::size_t i = 1;
  auto take = [&](std::size_t n) {
    if (i + n > lines.size()) throw bad(lines.size() - 1, "the file ends inside an item");
    i += n;
    return i - n;
  };
  for (;;) {
    const std::size_t at = take(1);
    const std::string& key = lines[at];
    if (key == "end") break;
    if (key == "rename") {
      const std::size_t v = take(2);
      j.renames.emplace_back(lines[v], lines[v + 1]);
    } else if (key == "remove") {
      j.removals.push_back(lines[take(1)]);
    } else {
      throw bad(at, "expected rename, remove or end, found '" + key + "'");
    }
  }
  return j;
}

// Renames what is still to be renamed, removes what is still there, flushes
// every folder touched; idempotent, so a kill during it is mended by redoing it.
void apply(const Journal& j) {
  std::set<std::string> folders;
  for (const auto& [from, to] : j.renames) {
    std::error_code ec;
    if (fs::exists(from, ec)) fs::rename(from, to);
    folders.insert(folder_of(to));
  }
  for (const auto& path : j.removals) {
    std::error_code ec;
    fs::remove(path, ec);
    folders.insert(folder_of(path));
  }
  for (const auto& f : folders) flush_folder(f);
}

void drop_journal(const std::string& path) {
  fs::remove(path);
  flush_folder(folder_of(path));
}

std::runtime_error failed(const std::string& path, const char* what) {
  return std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

std::string journal_path(const std::string& first) {
  const fs::path p(first);
  return (fs::path(folder_of(first)) / ("." + p.filename().string() + ".esoc-journal")).string();
}

OutputSet::OutputSet(std::string first) : journal_(journal_path(first)) {}

OutputSet::~OutputSet() {
  if (journaled_) return;  // the journal owns the temporaries now
  for (auto& s : staged_) {
    s.out.reset();
    std::error_code ignored;
    fs::remove(s.temporary.path(), ignored);
  }
}

OutputSet::Staged& OutputSet::find(const std::string& path) {
  for (auto& s : staged_)
    if (s.target == path) return s;
  throw std::logic_error(path + ": not an output of this run");
}

std::ostream& OutputSet::open(const std::string& path) {
  if (journaled_) throw std::logic_error(path + ": the run's outputs are already committed");
  if (path == kStdout) {
    if (stdout_) throw std::logic_error("two outputs to stdout");
    stdout_ = std::make_unique<std::ostringstream>();
    return *stdout_;
  }
  if (path.find('\n') != std::string::npos) throw std::runtime_error(path + ": a file name with a line break");
  Staged s{path, Temporary(path), nullptr};
  s.out = std::make_unique<std::ofstream>(s.temporary.path(), std::ios::binary | std::ios::trunc);
  if (!*s.out) {
    const std::string why = std::strerror(errno);  // EMFILE: each staged output holds its temporary open
    fs::remove(s.temporary.path());
    throw std::runtime_error(path + ": cannot open " + s.temporary.path() + ": " + why);
  }
  staged_.push_back(std::move(s));
  return *staged_.back().out;
}

void OutputSet::close(const std::string& path) {
  if (path != kStdout) close(find(path));
}

void OutputSet::close(Staged& s) {
  const std::string& path = s.target;
  if (!s.out) return;
  s.out->flush();
  const bool good = static_cast<bool>(*s.out);
  s.out.reset();
  if (!good) throw std::runtime_error(path + ": writing " + s.temporary.path() + " failed (disk full?)");
  try {
    flush_file(s.temporary.path());
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void OutputSet::write(const std::string& path, const std::function<void(std::ostream&)>& write) {
  write(open(path));
  if (path != kStdout) close(staged_.back());  // the one just opened (a run may stage thousands of snapshots)
}

void OutputSet::remove_at_commit(const std::string& path) { removals_.push_back(path); }

void OutputSet::write_journal() {
  Journal j;
  std::set<std::string> folders;
  for (auto& s : staged_) {
    close(s);
    j.renames.emplace_back(fs::absolute(s.temporary.path()).string(), fs::absolute(s.target).string());
    folders.insert(folder_of(s.temporary.path()));
  }
  for (const auto& r : removals_) j.removals.push_back(fs::absolute(r).string());
  for (const auto& f : folders) flush_folder(f);  // the temporaries' names, before the journal names them
  // Written like write_atomically, but locked from before the rename until the
  // journal is applied: the lock tells a later run whether its writer is alive.
  const std::string text = text_of(j);
  journal_lock_.emplace(journal_);
  const std::string tmp = journal_lock_->path();
  const int fd = journal_lock_->fd();
  try {
    if (::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) throw failed(tmp, "writing the journal");
    if (::fsync(fd) != 0) throw failed(tmp, "flushing the journal");
    fs::rename(tmp, journal_);
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
  journaled_ = true;  // the commit point, once the folder holds it:
  flush_folder(folder_of(journal_));
}

void OutputSet::commit() {
  if (committed_) return;
  if (!journaled_) write_journal();
  apply(parse(journal_));
  drop_journal(journal_);
  committed_ = true;
  if (stdout_) {
    std::cout << stdout_->str() << std::flush;
    if (!std::cout) throw std::runtime_error("writing to stdout failed (a closed pipe?)");
  }
}

bool recover_outputs(const std::string& first) {
  const std::string path = journal_path(first);
  std::error_code ec;
  if (!fs::exists(path, ec)) return false;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 && errno == ENOENT) return false;  // its run finished it meanwhile
  if (fd < 0) throw failed(path, "cannot open the journal");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw std::runtime_error(path + ": another esoc-lam run is committing these outputs right now");
  }
  try {
    apply(parse(path));
    drop_journal(path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
  return true;
}

}  // namespace esoc
