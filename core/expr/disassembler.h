// Disassembler: a Chunk as text, for `kgp fitness disasm` and for debugging the compiler.
//
//   ; 12 instructions, 2 constants, 1 param, 1 local, stack depth 2
//      0   2:9   input       0       ; m1
//      1   2:6   abs
//      2   2:14  push.input  1       ; m2
#ifndef KGP_EXPR_DISASSEMBLER_H
#define KGP_EXPR_DISASSEMBLER_H

#include <string>
#include <vector>

#include "core/expr/bytecode.h"

namespace kgp::expr {

/// One line per instruction: index, source line:column, mnemonic, argument and what it names
/// (`params` gives param names and current values).
std::string DisassembleChunk(const detail::Chunk& chunk, const std::vector<ParamInfo>& params);

}  // namespace kgp::expr

#endif
