// A cache of built programs, so a run does not pay for the OpenCL compiler's
// front end each time it starts (PoCL preprocesses the whole source to find
// its own cached build: about 40 ms of a hash-engine start-up here). Entries
// are the enveloped binaries of program_file.hpp, named by a hash of the
// source, the build options and the platform, device and driver versions.
//
// Where: $ESOC_PROGRAM_CACHE if set ("off" turns the cache off), else
// $XDG_CACHE_HOME/esoc-lam, else $HOME/.cache/esoc-lam.
#pragma once

#include <string>

#include "opencl/cl.hpp"

namespace esoc {

class ProgramCache {
 public:
  // The cache directory for this process; empty when the cache is off.
  static std::string directory();

  ProgramCache(const cl::Device& device, const std::string& source, const std::string& options);

  // The entry's file name; empty when the cache is off.
  const std::string& path() const { return path_; }

  // The program built from the cached binary, or an empty handle when there
  // is none or it does not load (a cache is never an error).
  cl::Program load(const cl::Context& context, const cl::Device& device) const;
  // Stores the program's binary; a failure to write is ignored (the next
  // run builds from source again).
  void store(const cl::Program& program) const;

 private:
  std::string path_;
};

}  // namespace esoc
