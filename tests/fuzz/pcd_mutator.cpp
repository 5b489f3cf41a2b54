#include "pcd_mutator.hpp"

#include <algorithm>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace esoc::fuzz {
namespace {

const char* const kEdges[] = {"0", "1", "2", "3", "4", "7", "8", "-1", "255", "65536", "2147483647", "2147483648",
                              "4294967295", "4294967296", "9223372036854775807", "18446744073709551615",
                              "99999999999999999999", "1e9", "nan", ""};
const char* const kSizes[] = {"1", "2", "4", "8", "0", "3", "16"};
const char* const kTypes[] = {"F", "U", "I", "X"};
const char* const kData[] = {"ascii", "binary", "binary_compressed", "binaryx", ""};
const char* const kFieldNames[] = {"x", "y", "z", "intensity", "rgb", "_", "x"};

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    const std::size_t j = line.find(' ', i);
    if (i < line.size()) out.push_back(line.substr(i, j == std::string::npos ? std::string::npos : j - i));
    i = j == std::string::npos ? line.size() : j;
  }
  return out;
}

std::string joined(const std::vector<std::string>& w) {
  std::string s;
  for (std::size_t i = 0; i < w.size(); ++i) s += (i ? " " : "") + w[i];
  return s;
}

template <std::size_t N>
const char* pick(const char* const (&options)[N], std::mt19937& rng) {
  return options[rng() % N];
}

}  // namespace

std::size_t mutate_pcd(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned int seed,
                       ByteMutator bytes) {
  std::mt19937 rng(seed);
  const std::string text(reinterpret_cast<const char*>(data), size);
  // The header: lines up to the DATA line.
  std::vector<std::string> header;
  std::size_t at = 0, data_at = std::string::npos;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
    header.push_back(line);
    at = end == std::string::npos ? text.size() : end + 1;
    if (line.rfind("DATA", 0) == 0) {
      data_at = at;
      break;
    }
  }
  if (data_at == std::string::npos || header.empty() || rng() % 4 == 0)
    return bytes(data, size, max_size);  // no header to edit, or the bytes' turn
  std::string body = text.substr(data_at);
  const std::size_t which = rng() % header.size();
  std::vector<std::string> w = words(header[which]);
  const std::string key = w.empty() ? "" : w[0];
  switch (rng() % 6) {
    case 0:  // a value at the edge
      if (w.size() > 1) w[1 + rng() % (w.size() - 1)] = pick(kEdges, rng);
      break;
    case 1:  // the field list one longer or shorter, across FIELDS SIZE TYPE COUNT
      for (auto& line : header) {
        std::vector<std::string> l = words(line);
        if (l.empty()) continue;
        const bool grow = rng() % 2 == 0;
        if (l[0] == "FIELDS") grow ? l.push_back(pick(kFieldNames, rng)) : (l.size() > 1 ? l.pop_back() : void());
        if (l[0] == "SIZE") grow ? l.push_back(pick(kSizes, rng)) : (l.size() > 1 ? l.pop_back() : void());
        if (l[0] == "TYPE") grow ? l.push_back(pick(kTypes, rng)) : (l.size() > 1 ? l.pop_back() : void());
        if (l[0] == "COUNT") grow ? l.push_back(pick(kEdges, rng)) : (l.size() > 1 ? l.pop_back() : void());
        line = joined(l);
      }
      w = words(header[which]);
      break;
    case 2:  // a size or type changed
      if (key == "SIZE" && w.size() > 1) w[1 + rng() % (w.size() - 1)] = pick(kSizes, rng);
      else if (key == "TYPE" && w.size() > 1) w[1 + rng() % (w.size() - 1)] = pick(kTypes, rng);
      else if (w.size() > 1) w[1 + rng() % (w.size() - 1)] = pick(kEdges, rng);
      break;
    case 3:  // another encoding for the same data
      for (auto& line : header)
        if (line.rfind("DATA", 0) == 0) line = std::string("DATA ") + pick(kData, rng);
      w = words(header[which]);
      break;
    case 4:  // a line dropped or doubled
      if (rng() % 2 && header.size() > 1) {
        header.erase(header.begin() + static_cast<long>(which));
        w.clear();
      } else {
        header.insert(header.begin() + static_cast<long>(which), header[which]);
      }
      break;
    default: {  // the data mutated, the header kept
      std::vector<std::uint8_t> b(body.begin(), body.end());
      const std::size_t room = max_size > data_at ? max_size - data_at : 0;
      b.resize(std::max({room, body.size(), std::size_t{1}}));
      const std::size_t n = bytes(b.data(), body.size(), b.size());
      body.assign(b.begin(), b.begin() + static_cast<long>(std::min(n, b.size())));
    }
  }
  if (!w.empty() && which < header.size()) header[which] = joined(w);
  std::string out;
  for (const auto& line : header) out += line + "\n";
  out += body;
  if (out.size() > max_size) out.resize(max_size);
  std::memcpy(data, out.data(), out.size());
  return out.size();
}

}  // namespace esoc::fuzz
