// Numbers as text for files and messages: the shortest form that reads back exactly, so CSV,
// JSON and diagnostics print the same digits on every platform.
#ifndef KGP_BASE_NUMBER_TEXT_H
#define KGP_BASE_NUMBER_TEXT_H

#include <string>

namespace kgp::base {

/// The fewest digits that read back as exactly `v`, in plain notation for exponents -7 < e < 21:
/// "14", "0.1", "-0.000125", "1e+21", "5e-324"; and "nan", "inf", "-inf".
std::string FormatNumber(double v);

}  // namespace kgp::base

#endif
