// The VM: runs a Chunk on one step's inputs. A switch over three-address instructions; the
// frame is a fixed array on the C stack, so evaluation never allocates, and forward-only
// jumps mean it always ends.
//
// NaN semantics: NaN is contagious. Every operation given a NaN gives NaN (ops.h), and so does
// every test of one: a NaN condition makes its if-expression NaN, and `and`, `or`, `not` of a
// NaN are NaN. Only values that are not used (a branch not taken, the side of `and`/`or` that
// is skipped) cannot make the result NaN.
#ifndef KGP_FITNESS_DETAIL_VM_H
#define KGP_FITNESS_DETAIL_VM_H

#include "core/fitness/detail/bytecode.h"

namespace kgp::fitness {

/// Evaluates `chunk` with `params` (chunk.paramCount values) on `in`.
double Run(const detail::Chunk& chunk, const double* params, const FitnessInputs& in);

/// Where the first non-finite value that reached a run's result came from.
struct NonFiniteOrigin {
  int instruction = -1;        ///< the instruction that produced it (or read it, for an input);
                               ///< -1 if the result was finite
  int input = -1;              ///< the input slot, when the value came in as a non-finite input
  bool inputIsB = false;       ///< that input was the instruction's b operand (else its a)
  double left = 0, right = 0;  ///< the instruction's operands (right alone for unary operations)
  double value = 0;            ///< the non-finite value
};

/// Run, also tracking where non-finite values come from. Same result as Run, bit for bit;
/// slower, and allocates.
double RunTraced(const detail::Chunk& chunk, const double* params, const FitnessInputs& in, NonFiniteOrigin* origin);

}  // namespace kgp::fitness

#endif
