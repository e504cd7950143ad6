#pragma once
// Conversions of numbers read from files. A static_cast of a double beyond the
// target's range is undefined behaviour in C++ (to float: [conv.double]; to an
// integer, NaN included: [conv.fpint]), and a file can hold any number: the
// readers convert through these and say what is wrong.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>

namespace seamline {

// v as a float. NaN and the infinities convert as they are (a cloud marks
// missing points with NaN); nullopt when v is finite but beyond the float range.
inline std::optional<float> floatOf(double v) {
  if (std::isfinite(v) && std::abs(v) > static_cast<double>(std::numeric_limits<float>::max())) return std::nullopt;
  return static_cast<float>(v);
}

// v as an integer of type T when it is a whole number within T's range; nullopt
// otherwise (a fraction, NaN, an infinity, too large).
template <class T> std::optional<T> wholeOf(double v) {
  static_assert(std::is_integral_v<T>);
  if (!(v == std::floor(v))) return std::nullopt;  // NaN, or a fraction
  // The bounds are powers of two, exact in a double: min and max + 1 (for a
  // 64-bit type max + 1.0 rounds to 2^63 or 2^64, which is still the bound).
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max()) + 1.0;
  if (!(v >= lo && v < hi)) return std::nullopt;  // the infinities too
  return static_cast<T>(v);
}

// A colour channel 0..255 from a value (out-of-range values clamped, fractions
// truncated). NaN, which some writers give an invalid point's colour, reads as 0.
inline std::uint8_t channelOf(double v) {
  if (std::isnan(v)) return 0;
  return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
}

}  // namespace seamline
