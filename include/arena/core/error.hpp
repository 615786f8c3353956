#pragma once
/// @file Exceptions for misuse and bad input. Expected failures (no path, deadline) are result statuses instead.

#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace arena {

/// Bad input: the message names the field (or file) and the offending value.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The shortest decimal form that reads back as the same double: "0.3", not "0.29999999999999999"; "inf", "nan".
std::string shortestDecimal(double value);
std::string shortestDecimal(float value);  ///< the shortest that reads back as the same float

namespace error_detail {
template <typename T, typename = void>
struct IsCoefficientVector : std::false_type {};
template <typename T>  // Eigen vectors and expressions of them (a transposed Vec3)
struct IsCoefficientVector<T, std::void_t<typename T::Scalar, decltype(std::declval<const T&>().size()),
                                          decltype(std::declval<const T&>().coeff(0))>> : std::true_type {};
}  // namespace error_detail

/// Formats a value for an error message: numbers in their shortest exact decimal form, vectors as their
/// coefficients separated by spaces, anything else as the stream prints it (strings quoted by the caller).
template <typename T>
std::string describe(const T& value) {
  if constexpr (std::is_floating_point_v<T>) {
    return shortestDecimal(static_cast<std::conditional_t<std::is_same_v<T, float>, float, double>>(value));
  } else if constexpr (error_detail::IsCoefficientVector<T>::value) {
    std::string out;
    for (decltype(value.size()) i = 0; i < value.size(); ++i)
      out += (i ? " " : "") + shortestDecimal(static_cast<double>(value.coeff(i)));
    return out;
  } else {
    std::ostringstream out;
    out << value;
    return out.str();
  }
}

/// Throws InvalidInput("<field> = <value>: <reason>") unless `ok`.
template <typename T>
void require(bool ok, const std::string& field, const T& value, const std::string& reason) {
  if (!ok) throw InvalidInput(field + " = " + describe(value) + ": " + reason);
}

/// Throws InvalidInput unless `value` is finite.
void requireFinite(double value, const std::string& field);

}  // namespace arena
