#pragma once
// Numbers in the text formats (PLY ascii, PCD ascii, XYZ): tokens split on blanks (and, for XYZ, commas and
// semicolons), parsed with std::from_chars (locale-independent, no allocation).

#include <charconv>
#include <string_view>
#include <vector>

namespace arena::pointcloud::detail {

/// Splits `line` into tokens at any character of `separators`, empty tokens dropped.
inline void splitTokens(std::string_view line, std::string_view separators, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t pos = 0;
  while (pos < line.size()) {
    const std::size_t start = line.find_first_not_of(separators, pos);
    if (start == std::string_view::npos) break;
    std::size_t end = line.find_first_of(separators, start);
    if (end == std::string_view::npos) end = line.size();
    out.push_back(line.substr(start, end - start));
    pos = end;
  }
}

/// The whole token as a number ("nan" and "inf" included); false when it is not one.
inline bool parseNumber(std::string_view token, double& value) {
  const char* first = token.data();
  const char* last = token.data() + token.size();
  if (first != last && *first == '+') ++first;  // from_chars refuses a leading '+'
  const auto [end, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && end == last && first != last;
}

}  // namespace arena::pointcloud::detail
