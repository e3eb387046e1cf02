// libFuzzer target over the program engine (core/gp/compiled.h): the bytes are decoded into a
// function table of up to four ADF-style bodies (body k takes 1..4 arguments, reads inputs,
// constants of any int32 value and its arguments, and calls bodies before it), two result
// trees calling them, a linear program with or without memory, and the inputs to run them on.
// It traps when compiled code and the reference interpreters (EvaluateProgram, RunLinear)
// disagree on any output or register.
// Built by the optional compiled_fuzz target (clang, -DKGP_BUILD_FUZZERS=ON); the normal build
// replays the seed corpus through the same function (compiled_fuzz_replay, a ctest test).
#include <cstddef>
#include <algorithm>
#include <climits>
#include <cstdint>
#include <vector>

#include "core/exp/evolution.h"
#include "core/gp/compiled.h"
#include "core/gp/linear.h"
#include "core/gp/tree.h"
#include "core/gp/tree_calls.h"
#include "tests/fuzz/fuzz_common.h"

namespace {

using namespace kgp::gp;
using kgp::fuzz::Require;

constexpr int kMaxFunctions = 4;
constexpr int kMaxTreeBytes = 96;  // symbols per tree at most
constexpr int kSteps = 3;          // linear steps (registers carried with memory)
constexpr double kMaxWork = 1e5;   // node evaluations of one reference run

// The fuzz input, read front to back; zeros once it is used up.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t Next() { return at_ < size_ ? data_[at_++] : 0; }
  std::int32_t Next32() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = v << 8 | Next();
    return static_cast<std::int32_t>(v);
  }
  bool Done() const { return at_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

// A constant: small ones mostly, any int32 sometimes.
std::int32_t DecodeConstant(Bytes* bytes) {
  const std::uint8_t kind = bytes->Next();
  if (kind % 4 == 0) return bytes->Next32();
  const std::int32_t small[] = {0, 1, -1, 31, 32, INT32_MIN, INT32_MAX, 8192};
  return kind % 4 == 1 ? small[kind / 4 % 8] : static_cast<std::int32_t>(kind) * (kind % 4 == 2 ? 1 : 37);
}

// Appends a node of `op` over `arity` pending subtrees, if there are that many.
bool AppendIfPending(Tree* tree, int* pending, Op op, int arity, int value = 0) {
  if (*pending < arity) return false;
  AppendFunction(tree, op, arity, value);
  *pending += 1 - arity;
  return true;
}

// One symbol over the pending subtrees of *tree: one of the ten functions or a call of a
// function before (arities in `arity`) when enough subtrees are pending, else a terminal.
void AppendSymbol(Bytes* bytes, int args, const std::vector<int>& arity, Tree* tree, int* pending) {
  constexpr int kTerminalKinds = 4, kFirstCall = kTerminalKinds + kFunctionSetSize;
  const int symbol = bytes->Next() % (kFirstCall + static_cast<int>(arity.size()));
  if (symbol >= kFirstCall) {
    const int f = symbol - kFirstCall;
    if (AppendIfPending(tree, pending, Op::kCall, arity[static_cast<std::size_t>(f)], f)) return;
  } else if (symbol >= kTerminalKinds) {
    const Op op = static_cast<Op>(static_cast<int>(kFirstFunction) + symbol - kTerminalKinds);
    if (AppendIfPending(tree, pending, op, OpArity(op))) return;
  }
  const int leaf = symbol % kTerminalKinds;
  const std::uint8_t index = bytes->Next();
  if (leaf == 0 || (leaf == 3 && args == 0)) tree->push_back(Terminal(Op::kConst, DecodeConstant(bytes)));
  else if (leaf == 3) tree->push_back(Terminal(Op::kArg, index % args));
  else tree->push_back(Terminal(leaf == 1 ? Op::kSensor : Op::kLight, index % kInputsPerKind));
  ++*pending;
}

// A tree of up to kMaxTreeBytes symbols; pending subtrees are joined by Sub at the end.
Tree DecodeTree(Bytes* bytes, int args, const std::vector<int>& arity) {
  Tree tree;
  int pending = 0;
  const int symbols = 1 + bytes->Next() % kMaxTreeBytes;
  for (int s = 0; s < symbols; ++s) AppendSymbol(bytes, args, arity, &tree, &pending);
  while (pending > 1) AppendIfPending(&tree, &pending, Op::kSub, 2);
  return tree;
}

ProgramInputs DecodeInputs(Bytes* bytes) {
  ProgramInputs in;
  for (int i = 0; i < kInputsPerKind; ++i) {
    in.s[i] = DecodeConstant(bytes);
    in.l[i] = DecodeConstant(bytes);
  }
  return in;
}

void CheckTrees(Bytes* bytes, const std::vector<ProgramInputs>& inputs) {
  FunctionTable table;
  std::vector<int> arity;
  const int count = bytes->Next() % (kMaxFunctions + 1);
  for (int k = 0; k < count; ++k) {
    const int args = 1 + bytes->Next() % 4;
    table.push_back(DecodeTree(bytes, args, arity));
    arity.push_back(args);
  }
  TreeProgram program;
  for (Tree& tree : program.results) tree = DecodeTree(bytes, 0, arity);
  const Complexity c = MeasureWithCalls({&program.results[0], &program.results[1]}, table);
  if (c.evaluational > kMaxWork) return;  // calls nested so that the reference takes too long
  const CompiledFunctions functions = CompileFunctions(table);
  const CompiledProgram compiled = CompileTreeProgram(program, functions);
  VmStack stack;
  stack.Reserve(compiled.StackSize());
  for (const ProgramInputs& in : inputs) {
    const ProgramOutputs want = EvaluateProgram(program, in, &table), got = compiled.Run(in, functions, &stack);
    Require(got.m1 == want.m1 && got.m2 == want.m2);
  }
}

void CheckLinear(Bytes* bytes, const std::vector<ProgramInputs>& inputs) {
  const bool memory = bytes->Next() % 2 == 1;
  LinearProgram program;
  const int length = 1 + bytes->Next() % 64;
  for (int i = 0; i < length; ++i) program.push_back(DecodeInstruction(static_cast<std::uint32_t>(bytes->Next32())));
  const CompiledProgram compiled = CompileLinearProgram(program, memory);
  VmStack stack;
  stack.Reserve(compiled.StackSize());
  LinearState reference, state;
  for (int d = 0; d < kLinearDestCount && memory; ++d) reference.reg[d] = state.reg[d] = DecodeConstant(bytes);
  for (int step = 0; step < kSteps; ++step) {
    for (const ProgramInputs& in : inputs) {
      LinearState fresh;
      const ProgramOutputs want = RunLinear(program, in, memory ? &reference : &fresh);
      std::int32_t got[kLinearDestCount] = {};
      compiled.Run(in, state.reg, got, CompiledFunctions{}, &stack);
      Require(got[0] == want.m1 && got[1] == want.m2);
      for (int d = 0; d < kLinearDestCount && memory; ++d) Require(got[d] == reference.reg[d]);
      if (memory) std::copy(got, got + kLinearDestCount, state.reg);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes bytes(data, size);
  std::vector<ProgramInputs> inputs = {DecodeInputs(&bytes), DecodeInputs(&bytes)};
  for (int which = 0; which < kgp::fuzz::kSampleCount; ++which) {
    inputs.push_back(kgp::exp::ProgramInputsFor(kgp::fuzz::SampleReadings(which)));
  }
  CheckTrees(&bytes, inputs);
  CheckLinear(&bytes, inputs);
  return 0;
}
