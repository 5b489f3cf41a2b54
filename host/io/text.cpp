#include "io/text.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <memory>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace esoc {

namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

File open_regular(const std::string& path, std::size_t* size) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  File file(f, &std::fclose);
  struct stat st {};
  if (fstat(fileno(f), &st) != 0) throw std::runtime_error(path + ": cannot stat (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) throw std::runtime_error(path + ": not a regular file");
  *size = static_cast<std::size_t>(st.st_size);
  return file;
}

}  // namespace

std::string read_file(const std::string& path, std::size_t max_bytes) {
  // One read into a string sized from the file: no growing copies per scan.
  std::size_t size = 0;
  const File f = open_regular(path, &size);
  if (size > max_bytes)
    throw std::runtime_error(path + ": " + std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) +
                             " this reader takes for it");
  std::string bytes(size, '\0');
  if (std::fread(bytes.data(), 1, bytes.size(), f.get()) != bytes.size() || std::fgetc(f.get()) != EOF)
    throw std::runtime_error(path + ": read error or the file changed while it was read");
  return bytes;
}

std::string read_prefix(const std::string& path, std::size_t max_bytes) {
  std::size_t size = 0;
  const File f = open_regular(path, &size);
  std::string bytes(std::min(size, max_bytes), '\0');
  if (std::fread(bytes.data(), 1, bytes.size(), f.get()) != bytes.size())
    throw std::runtime_error(path + ": read error or the file shrank while it was read");
  return bytes;
}

bool read_line(std::istream& in, std::string& line, const std::string& path, std::size_t line_no) {
  line.clear();
  auto bad = [&](const std::string& what) {
    return std::runtime_error(path + ":" + std::to_string(line_no) + ": " + what + "; expected a line of text");
  };
  std::streambuf* buf = in.rdbuf();
  for (;;) {
    const int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return !line.empty();
    }
    if (c == '\n') return true;
    if (c == '\0') throw bad("a NUL byte at column " + std::to_string(line.size() + 1));
    if (line.size() == kMaxLineBytes) throw bad("a line longer than " + std::to_string(kMaxLineBytes) + " bytes");
    line.push_back(static_cast<char>(c));
  }
}

std::string printable(const std::string& text, std::size_t max) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (i == max) return out + "...";
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
    } else {
      char hex[5];
      std::snprintf(hex, sizeof(hex), "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

std::vector<std::string> split_whitespace(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

std::vector<std::string> split_on(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(sep, start);
    std::string item = line.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const auto first = item.find_first_not_of(" \t\r");
    const auto last = item.find_last_not_of(" \t\r");
    out.push_back(first == std::string::npos ? "" : item.substr(first, last - first + 1));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  if (out.size() > 1 && out.back().empty()) out.pop_back();
  return out;
}

bool parse_number(const std::string& token, double* value) {
  if (token.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(token.c_str(), &end);
  return *end == '\0';
}

}  // namespace esoc
