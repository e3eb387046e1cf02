// Disassembler: a Chunk as text, for `kgp fitness disasm` and for debugging the compiler.
// Registers show as what they hold: input and param names, constants' values, let names,
// and t0, t1, ... for temporaries.
//
//   ; 11 instructions; registers: 23 inputs, 2 params, 0 constants, 0 lets, 2 temporaries
//   ; param alpha = 10 (default 10)
//       0  10:10   abs         t0, m1
//       1  10:20   abs         t1, m2
//       2  10:18   add         t0, t0, t1
#ifndef KGP_FITNESS_DETAIL_DISASSEMBLER_H
#define KGP_FITNESS_DETAIL_DISASSEMBLER_H

#include <string>
#include <vector>

#include "core/fitness/detail/bytecode.h"

namespace kgp::fitness {

/// One line per instruction: index, source line:column, mnemonic, argument and what it names
/// (`params` gives param names and current values).
std::string DisassembleChunk(const detail::Chunk& chunk, const std::vector<ParamInfo>& params);

}  // namespace kgp::fitness

#endif
