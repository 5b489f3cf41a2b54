// The command line's flag parsing: the input is split into tokens at
// newlines (so a token may hold spaces), parsed as `esoc-lam map` parses
// its flags (the parameter table, the input flags, the map command's own),
// and every flag given must be consumed or refused.
#include <exception>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/input_flags.hpp"
#include "cli/params_flags.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> tokens;
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t end = text.find('\n', at);
    tokens.push_back(text.substr(at, end == std::string::npos ? std::string::npos : end - at));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  try {
    esoc::cli::Args args(tokens, {"in-order", "onchip"});
    args.text("out", "");
    args.count("max-scans", 0);
    args.count("snapshot-every", 0);
    esoc::cli::read_input_flags(args);
    esoc::cli::read_params(args).validate();
    args.finish();
  } catch (const std::exception&) {
  }
  return 0;
}
