#pragma once
/// @file Exceptions for misuse and bad input. Expected failures (no path, deadline) are result statuses instead.

#include <sstream>
#include <stdexcept>
#include <string>

namespace arena {

/// Bad input: the message names the field (or file) and the offending value.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Formats a value for an error message (doubles with full precision, strings quoted by the caller).
template <typename T>
std::string describe(const T& value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

/// Throws InvalidInput("<field> = <value>: <reason>") unless `ok`.
template <typename T>
void require(bool ok, const std::string& field, const T& value, const std::string& reason) {
  if (!ok) throw InvalidInput(field + " = " + describe(value) + ": " + reason);
}

/// Throws InvalidInput unless `value` is finite.
void requireFinite(double value, const std::string& field);

}  // namespace arena
