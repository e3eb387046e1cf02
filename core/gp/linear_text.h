// Linear programs as text: one instruction per line (docs/gp-methods.md).
//
//   a = s0 + 120
//   m1 = a SHL l3
//   m2 = l1 XOR a
//
// Canonical text: `dest = source op operand`, single spaces, each line ending in a newline.
// The parser also accepts any spacing, blank lines and ';' comments. Formatting is exact:
// ParseLinearProgram(FormatLinearProgram(p)) == p, and canonical text survives a parse and
// format unchanged.
#ifndef KGP_GP_LINEAR_TEXT_H
#define KGP_GP_LINEAR_TEXT_H

#include <string>
#include <string_view>

#include "core/base/diagnostic.h"
#include "core/gp/linear.h"

namespace kgp::gp {

/// One instruction: "a = s0 + 120".
std::string FormatInstruction(const Instruction& instruction);
/// The program, one instruction per line, each line ending in '\n'.
std::string FormatLinearProgram(const LinearProgram& program);
/// Parses program text of 1..maxInstructions instructions; on failure returns false with one
/// located error and leaves *out unchanged.
bool ParseLinearProgram(std::string_view text, int maxInstructions, LinearProgram* out, base::Diagnostics* errors);

}  // namespace kgp::gp

#endif
