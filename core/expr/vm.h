// The VM: runs a Chunk on one step's inputs. A switch over three-address instructions; the
// frame is a fixed array on the C stack, so evaluation never allocates, and forward-only
// jumps mean it always ends.
//
// NaN semantics: every operation propagates NaN (ops.h). A NaN tested for truth (by if, and,
// or, not) cannot pick a branch honestly, so it marks the run and the result becomes NaN.
#ifndef KGP_EXPR_VM_H
#define KGP_EXPR_VM_H

#include "core/expr/bytecode.h"

namespace kgp::expr {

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
  bool viaCondition = false;   ///< it reached the result by being tested for truth
};

/// Run, also tracking where non-finite values come from. Same result as Run, bit for bit;
/// slower, and allocates.
double RunTraced(const detail::Chunk& chunk, const double* params, const FitnessInputs& in, NonFiniteOrigin* origin);

}  // namespace kgp::expr

#endif
