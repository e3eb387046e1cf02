// The program engine: every individual of every method compiled, once, into register code
// that computes exactly what the reference interpreters compute (EvaluateTree in gp/tree.h,
// RunLinear in gp/linear.h), bit for bit, for every input.
//
// Compiler. A genome becomes a DAG of values, hash-consed, so a subexpression that occurs twice
// (within a tree, across the two result trees, or recomputed by a linear program) is one value.
// While it is built every operation is simplified exactly under the int32 semantics of
// gp/primitives.h: constant operands are folded, identities such as x + 0, x − x, x & x,
// Div(x, x) = 1 collapse, an IFLTE whose condition is known (constant, or a ≤ a) or whose two
// branches are one value becomes that branch. Only the values the results reach are emitted,
// so dead subtrees and a linear program's introns disappear; for a linear program with memory
// the results are all eight registers carried to the next step, and the registers it reads
// before writing are parameters.
//
// Functions (ADF branches, MA modules, ARL's global set) stay functions: CompileFunctions
// compiles each body of a table once, and a call passes the argument values its body reads (an
// argument a body ignores is never computed: nothing has side effects). A call of a body that
// is a constant, an input or one of its arguments becomes that value.
//
// Chunk format (one per function body and one per program), in the manner of a clox chunk:
//
//   frame    [0, 16)           the inputs s0..s7, l0..l7 (copied in when the chunk reads one)
//            [16, 16 + P)      the parameters the chunk reads (ARGk of a body; a linear
//                              program's registers with memory), in ascending order
//            [.., + K)         the chunk's constants, copied in from `constants`
//            [.., frameSize)   one slot per emitted instruction
//   code     3-address instructions over frame slots: dst = a op b. IFLTE takes two words, the
//            second (kOperands) holding c and d in a and b. A call's a is the function index,
//            b the first of its argument slots in `argSlots` (one per parameter the callee
//            reads); the callee's frame starts at the caller's frameSize.
//   results  the slots holding the results after the code has run (m1, m2; a body's value;
//            the eight registers of a linear program with memory).
//
// Accumulator. The VM keeps the value of the last instruction in a register as well as in its
// slot; an operand flagged kVmAccA / kVmAccB is taken from there, so a chain of operations
// does not wait on store-to-load forwarding through the frame. Instructions are emitted in a
// post-order walk of the DAG from the results in which each operation's highest operand (the
// longest chain) comes last, directly before its user.
//
// The VM is a switch on opcode and accumulator flags together over a compact instruction
// array: no computed goto, so it builds with Emscripten too. Run never allocates; the caller
// owns a VmStack of at least StackSize() slots.
// The genome stays the individual: sizes and complexities are measured on it, never on the code.
#ifndef KGP_GP_COMPILED_H
#define KGP_GP_COMPILED_H

#include <cstdint>
#include <string>
#include <vector>

#include "core/gp/linear.h"
#include "core/gp/method.h"
#include "core/gp/tree.h"

namespace kgp::gp {

// [SECTION] Instructions --------------------------------------------------------------------------

/// Opcodes of compiled code. ORDER VMOP: this enum, kVmOpNames in compiled.cpp and the switch in
/// Execute list them in the same order; the first eight follow BinaryOp (ORDER BINARY).
enum class VmOp : std::uint8_t {
  kAdd, kSub, kMul, kShl, kShr, kXor, kOr, kAnd,  ///< dst = a op b
  kDiv,       ///< dst = ProtectedDiv(a, b)
  kIfLte,     ///< dst = a <= b ? c : d, c and d in the next word
  kOperands,  ///< the second word of kIfLte (never executed on its own)
  kCall,      ///< dst = function a over the argument slots argSlots[b..]
  kCount
};
inline constexpr int kVmOpCount = static_cast<int>(VmOp::kCount);
static_assert(kVmOpCount == 12, "ORDER VMOP: update kVmOpNames and Execute");
static_assert(static_cast<int>(VmOp::kAnd) == static_cast<int>(BinaryOp::kAnd) && kBinaryOpCount == 8,
              "ORDER BINARY: the first eight VmOps follow BinaryOp");

/// One instruction word (8 bytes): slots are frame-relative.
struct VmInstruction {
  VmOp op = VmOp::kAdd;
  /// kCall: the arguments passed (the parameters the body reads). Any other op: kVmAccA and
  /// kVmAccB flags (in a kOperands word: for c and d).
  std::uint8_t argCount = 0;
  std::uint16_t dst = 0, a = 0, b = 0;
};
static_assert(sizeof(VmInstruction) == 8, "one instruction is one 8-byte word");

/// Flags of an operation: its a (b) is the accumulator, the value of the instruction executed
/// just before; the slot then names slot 0, which the code never writes.
inline constexpr std::uint8_t kVmAccA = 1, kVmAccB = 2;

/// Frame slots of the inputs s0..s7, l0..l7 (slots 0..15).
inline constexpr int kInputSlots = 2 * kInputsPerKind;
/// First frame slot after the inputs: where a chunk's parameters begin.
inline constexpr int kParamBase = kInputSlots;

/// The VmOp of a shared two-operand operator.
constexpr VmOp VmOpOf(BinaryOp op) { return static_cast<VmOp>(static_cast<int>(op)); }

/// The compiled form of one body or program (the format is in the header comment).
struct Chunk {
  std::vector<VmInstruction> code;
  std::vector<std::int32_t> constants;    ///< copied to the frame from slot constantBase
  std::vector<std::uint16_t> argSlots;    ///< caller slots of every call's arguments
  std::vector<std::uint16_t> params;      ///< parameter indices read, ascending (frame 16, 17, ...)
  std::vector<std::uint16_t> results;     ///< result slots
  std::uint16_t constantBase = kParamBase;
  std::uint16_t frameSize = kParamBase;
  bool readsInputs = false;
};

// [SECTION] Compiled code -------------------------------------------------------------------------

/// Scratch slots for the VM: frames of the running chunk and of the calls below it.
class VmStack {
 public:
  /// Makes room for `slots` (allocates only when it grows; done at compile time, not in Run).
  void Reserve(std::size_t slots) {
    if (slots_.size() < slots) slots_.resize(slots);
  }
  std::int32_t* Data() { return slots_.data(); }
  std::size_t Size() const { return slots_.size(); }

 private:
  std::vector<std::int32_t> slots_;
};

/// What a body reduces to when it is not a computation: callers then use the value directly.
enum class BodyShape : std::uint8_t { kGeneral, kConstant, kInput, kParam };

/// The compiled bodies of one function table, indexed like it.
class CompiledFunctions {
 public:
  int Count() const { return static_cast<int>(chunks_.size()); }
  const Chunk& Body(int function) const { return chunks_[static_cast<std::size_t>(function)]; }
  BodyShape Shape(int function) const { return shapes_[static_cast<std::size_t>(function)].shape; }
  /// The constant, input index or parameter index a body of that shape reduces to.
  std::int32_t ShapeValue(int function) const { return shapes_[static_cast<std::size_t>(function)].value; }
  /// Slots one call of `function` needs on the VmStack (its frame and its calls' frames).
  std::size_t StackSize(int function) const { return stackSizes_[static_cast<std::size_t>(function)]; }
  /// Instructions of every body.
  int InstructionCount() const;

 private:
  friend CompiledFunctions CompileFunctions(const FunctionTable& table);
  // Compiles body f after the bodies it calls; state[g] is 0 (to do), 1 (in progress), 2 (done).
  void CompileBody(const FunctionTable& table, std::size_t f, std::vector<char>* state);
  struct ShapeEntry {
    BodyShape shape = BodyShape::kGeneral;
    std::int32_t value = 0;
  };
  std::vector<Chunk> chunks_;
  std::vector<ShapeEntry> shapes_;
  std::vector<std::size_t> stackSizes_;
};

/// One compiled program: its results from the inputs (and parameters), calling `functions`.
class CompiledProgram {
 public:
  /// Runs the code on `in`, reading ParamCount() parameters from params (indexed as compiled;
  /// null when there are none), writing ResultCount() values to results, with `functions`
  /// those it was compiled against. Never allocates: *stack holds at least StackSize() slots.
  void Run(const ProgramInputs& in, const std::int32_t* params, std::int32_t* results,
           const CompiledFunctions& functions, VmStack* stack) const;
  /// {m1, m2} of a program of two results and no parameters.
  ProgramOutputs Run(const ProgramInputs& in, const CompiledFunctions& functions, VmStack* stack) const;

  int ResultCount() const { return static_cast<int>(chunk_.results.size()); }
  /// Instructions of the program itself (not of the bodies it calls).
  int InstructionCount() const;
  std::size_t StackSize() const { return stackSize_; }
  const Chunk& Code() const { return chunk_; }

 private:
  friend CompiledProgram CompileTreeProgram(const TreeProgram& program, const CompiledFunctions& functions);
  friend CompiledProgram CompileLinearProgram(const LinearProgram& program, bool memory);
  Chunk chunk_;
  std::size_t stackSize_ = 0;
};

/// An individual's compiled form: its program and, for methods whose individuals own their
/// functions (ADF, MA), their bodies (empty otherwise).
struct CompiledIndividual {
  CompiledFunctions functions;
  CompiledProgram program;
};

// [SECTION] Compiling -----------------------------------------------------------------------------

/// Compiles every body of `table` (free of recursion; a body may call any other).
CompiledFunctions CompileFunctions(const FunctionTable& table);
/// Compiles both result trees into one program of two results {m1, m2}; calls name the bodies
/// of `functions`, compiled from the table the trees call into.
CompiledProgram CompileTreeProgram(const TreeProgram& program, const CompiledFunctions& functions = {});
/// Compiles the bodies of `functions`, then `program` against them (ADF and MA individuals).
CompiledIndividual CompileWithFunctions(const TreeProgram& program, const FunctionTable& functions);
/// Compiles a linear program. Without memory: two results {m1, m2}, no parameters. With
/// memory: eight parameters and eight results, the registers m1, m2, a..f before and after
/// the step (LinearState's order).
CompiledProgram CompileLinearProgram(const LinearProgram& program, bool memory);

/// Readable listing of a chunk, one instruction a line ("r18 = Add r0 acc"), for debugging.
std::string Disassemble(const Chunk& chunk);

}  // namespace kgp::gp

#endif
