// Small text helpers for the readers: whole files, tokens, numbers.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace esoc {

// What a whole-file reader takes unless it says otherwise: a world, journal
// or calibration file is far smaller; a larger one is not one of them.
constexpr std::size_t kMaxTextFileBytes = std::size_t{256} << 20;
// The longest line a line reader takes: a pose line is under 300 bytes.
constexpr std::size_t kMaxLineBytes = std::size_t{64} << 10;

// The file's bytes; throws naming the file when it cannot be read, or when
// it is larger than `max_bytes` (found from stat, before any allocation).
std::string read_file(const std::string& path, std::size_t max_bytes = kMaxTextFileBytes);
// Its first `max_bytes` bytes, or all of a shorter file.
std::string read_prefix(const std::string& path, std::size_t max_bytes);
// The next line of `in` (line number `line_no` of `path`, for the message)
// without its newline; false at the end. Throws naming the file and line
// when the line is longer than kMaxLineBytes or holds a NUL byte (a binary
// file, or a text file torn): found before the line is read whole.
bool read_line(std::istream& in, std::string& line, const std::string& path, std::size_t line_no);

// `text` fit to be echoed in a message: bytes that are not printable ASCII
// (control codes, escape sequences, binary) as \xNN, and at most `max` of
// them, then "...".
std::string printable(const std::string& text, std::size_t max = 60);

std::vector<std::string> split_whitespace(const std::string& line);

// Splits on `sep`, trimming blanks; a trailing empty item (as in "1,2,") is dropped.
std::vector<std::string> split_on(const std::string& line, char sep);

// A whole token as a number (also "nan", "inf"); false if anything is left over.
bool parse_number(const std::string& token, double* value);

}  // namespace esoc
