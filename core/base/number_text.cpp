#include "core/base/number_text.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace kgp::base {

// Shortest round-trip digits, laid out like JavaScript's Number.toString: plain notation for
// exponents -7 < e < 21 ("1000", "0.25"), scientific otherwise ("1e+21", "5e-324").
std::string FormatNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0) return std::signbit(v) ? "-0" : "0";
  char text[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*e", digits - 1, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  std::string scientific = text;  // [-]d[.ddd]e[+-]xx
  std::size_t e = scientific.find('e');
  int exponent = std::atoi(scientific.c_str() + e + 1);
  std::string sign = v < 0 ? "-" : "";
  std::string mantissa = scientific.substr(sign.size(), e - sign.size());
  std::string digits = mantissa.substr(0, 1) + (mantissa.size() > 2 ? mantissa.substr(2) : "");
  if (exponent <= -7 || exponent >= 21)
    return sign + mantissa + (exponent < 0 ? "e-" : "e+") + std::to_string(std::abs(exponent));
  if (exponent < 0) return sign + "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
  auto point = static_cast<std::size_t>(exponent) + 1;
  if (digits.size() <= point) return sign + digits + std::string(point - digits.size(), '0');
  return sign + digits.substr(0, point) + "." + digits.substr(point);
}

}  // namespace kgp::base
