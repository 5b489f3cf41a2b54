// Small text helpers for the readers: whole files, tokens, numbers.
#pragma once

#include <string>
#include <vector>

namespace esoc {

// The file's bytes; throws naming the file when it cannot be read.
std::string read_file(const std::string& path);

std::vector<std::string> split_whitespace(const std::string& line);

// Splits on `sep`, trimming blanks; a trailing empty item (as in "1,2,") is dropped.
std::vector<std::string> split_on(const std::string& line, char sep);

// A whole token as a number (also "nan", "inf"); false if anything is left over.
bool parse_number(const std::string& token, double* value);

}  // namespace esoc
