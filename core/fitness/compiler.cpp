#include "core/fitness/detail/compiler.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/base/assert.h"
#include "core/base/number_text.h"
#include "core/fitness/detail/builtins.h"
#include "core/fitness/detail/ops.h"

namespace kgp::fitness {
namespace {

bool IsInfix(NodeKind k) { return k == NodeKind::kBinary || k == NodeKind::kAnd || k == NodeKind::kOr; }

// The fused compare-and-jump for comparison `op`, or kReturn if `op` is not a comparison.
OpCode UnlessFor(OpCode op) {
  switch (op) {
    case OpCode::kLess: return OpCode::kUnlessLess;
    case OpCode::kLessEqual: return OpCode::kUnlessLessEqual;
    case OpCode::kGreater: return OpCode::kUnlessGreater;
    case OpCode::kGreaterEqual: return OpCode::kUnlessGreaterEqual;
    case OpCode::kEqual: return OpCode::kUnlessEqual;
    case OpCode::kNotEqual: return OpCode::kUnlessNotEqual;
    default: return OpCode::kReturn;
  }
}

// During emission a register is virtual: a class tag in the top two bits and an index in
// the class. Relocate() maps them to frame registers once the number of constants, locals
// and temporaries is known. Fixed registers (inputs, params) are already final.
enum class RegisterClass : std::uint16_t { kFixed = 0, kConstant = 1, kLocal = 2, kTemp = 3 };
constexpr int kClassShift = 14;
constexpr std::uint16_t kIndexMask = (1u << kClassShift) - 1;
constexpr int kNoTarget = -1;

std::uint16_t Virtual(RegisterClass c, int index) {
  KGP_ASSERT(index >= 0 && index <= kIndexMask);
  return static_cast<std::uint16_t>((static_cast<unsigned>(c) << kClassShift) | static_cast<unsigned>(index));
}
RegisterClass ClassOf(std::uint16_t r) { return static_cast<RegisterClass>(r >> kClassShift); }
int IndexOf(std::uint16_t r) { return r & kIndexMask; }

class Compiler {
 public:
  Compiler(const Script& script, const CompileOptions& options, Reporter* reporter, detail::Chunk* chunk)
      : script_(script), nodes_(script.nodes), options_(options), reporter_(reporter), chunk_(chunk) {}

  bool Run(std::vector<double>* defaults);

 private:
  // Analysis.
  void FoldAll();
  void FoldNode(int id);
  void CheckFolded(int id, OpCode op, double left, double right, bool operandsFinite);
  void CheckConstantIndex(const Node& n);
  void ParamDefaults(std::vector<double>* defaults);
  void FindLiveLets();
  void WarnUnused();
  template <typename Visit>
  void Walk(int root, Visit visit) const;

  // Emission. Emit returns the register holding a node's value; an operation writes it to
  // `target` when one is given.
  void EmitLets();
  std::uint16_t Emit(int id, int target = kNoTarget);
  void EmitInto(int id, std::uint16_t target);
  bool LeafRegister(int id, std::uint16_t* reg);
  std::uint16_t EmitChain(int id, int target);
  std::uint16_t EmitTail(int id, std::uint16_t left, int leftNode, int target);
  std::uint16_t EmitIf(const Node& n, int target);
  bool WantsSelect(const Node& n) const;
  std::uint16_t EmitSelect(const Node& n, int target);
  int EmitCondition(int id);
  std::uint16_t EmitUnary(const Node& n, OpCode op, int operand, int target);
  void EmitOp(OpCode op, std::uint16_t d, std::uint16_t a, std::uint16_t b, const Node& at, int nodeA = kNoNode,
              int nodeB = kNoNode);
  int EmitJump(OpCode op, std::uint16_t d, std::uint16_t a, const Node& at, int nodeA = kNoNode);
  void PatchJump(int at);
  std::uint16_t Constant(double value);
  std::uint16_t Destination(int target);
  void Release(std::uint16_t reg);
  bool Relocate();
  bool Folded(int id) const { return options_.foldConstants && constant_[id]; }
  void Error(const Node& at, const std::string& message) { reporter_->Error(at.line, at.column, message); }

  const Script& script_;
  const std::vector<Node>& nodes_;
  CompileOptions options_;
  Reporter* reporter_;
  detail::Chunk* chunk_;
  std::vector<char> constant_;              // per node: its value is known at compile time
  std::vector<double> value_;               // per node: that value
  std::vector<char> live_;                  // per let: it can affect the result
  std::vector<std::uint16_t> letRegister_;  // per live let: where its value is
  std::map<std::uint64_t, std::uint16_t> constantIndex_;
  int temps_ = 0, maxTemps_ = 0;  // temporaries in use, and at most
};

bool Compiler::Run(std::vector<double>* defaults) {
  int before = reporter_->ErrorCount();
  FoldAll();
  ParamDefaults(defaults);
  FindLiveLets();
  if (reporter_->ErrorCount() != before) return false;
  WarnUnused();
  chunk_->paramCount = static_cast<int>(script_.params.size());
  EmitLets();
  std::uint16_t result = Emit(script_.result);
  Release(result);
  EmitOp(OpCode::kReturn, 0, result, 0, nodes_[script_.result], script_.result);
  KGP_ASSERT(temps_ == 0);
  return Relocate();
}

// [SECTION] Analysis ------------------------------------------------------------------------------

// Children come before their parents in nodes_, so one forward pass folds bottom-up.
void Compiler::FoldAll() {
  constant_.assign(nodes_.size(), 0);
  value_.assign(nodes_.size(), 0.0);
  for (std::size_t i = 0; i < nodes_.size(); ++i) FoldNode(static_cast<int>(i));
}

void Compiler::FoldNode(int id) {
  const Node& n = nodes_[id];
  auto known = [&](int child) { return child != kNoNode && constant_[child]; };
  auto set = [&](double v) {
    constant_[id] = 1;
    value_[id] = v;
  };
  switch (n.kind) {
    case NodeKind::kNumber: return set(n.number);
    case NodeKind::kIndex: return CheckConstantIndex(n);
    case NodeKind::kUnary:
      if (!known(n.a)) return;
      set(ops::ApplyUnary(n.op, value_[n.a]));
      return CheckFolded(id, n.op, 0, value_[n.a], std::isfinite(value_[n.a]));
    case NodeKind::kBinary:
      if (!known(n.a) || !known(n.b)) return;
      set(ops::ApplyBinary(n.op, value_[n.a], value_[n.b]));
      return CheckFolded(id, n.op, value_[n.a], value_[n.b], std::isfinite(value_[n.a]) && std::isfinite(value_[n.b]));
    case NodeKind::kAnd:
      if (known(n.a) && value_[n.a] == 0) return set(0);
      if (known(n.a) && known(n.b)) return set(value_[n.b] != 0 ? 1 : 0);
      return;
    case NodeKind::kOr:
      if (known(n.a) && value_[n.a] != 0) return set(1);
      if (known(n.a) && known(n.b)) return set(value_[n.b] != 0 ? 1 : 0);
      return;
    case NodeKind::kIf: {
      if (!known(n.a)) return;
      int taken = value_[n.a] != 0 ? n.b : n.c;
      if (known(taken)) set(value_[taken]);
      return;
    }
    default: return;  // inputs, params, locals and reductions vary at run time
  }
}

// A constant that is NaN or infinite is a mistake in the script, reported where it arises
// (not again at each enclosing operation).
void Compiler::CheckFolded(int id, OpCode op, double left, double right, bool operandsFinite) {
  if (std::isfinite(value_[id]) || !operandsFinite) return;
  Error(nodes_[id], "this constant expression is " + base::FormatNumber(value_[id]) + ": " +
                        ops::DescribeNonFinite(op, 0, left, right, value_[id]));
}

void Compiler::CheckConstantIndex(const Node& n) {
  if (!constant_[n.a]) return;
  double index = value_[n.a];
  if (index >= 0 && index < kArrayLength && index == std::floor(index)) return;
  Error(nodes_[n.a], ops::DescribeNonFinite(OpCode::kIndex, static_cast<std::uint32_t>(n.slot), 0, index, ops::kNaN));
}

void Compiler::ParamDefaults(std::vector<double>* defaults) {
  defaults->clear();
  for (const Binding& p : script_.params) {
    defaults->push_back(constant_[p.value] ? value_[p.value] : 0.0);
    if (constant_[p.value]) continue;
    int culprit = kNoNode;  // the first thing in the value that varies at run time
    Walk(p.value, [&](int id, const Node& n) {
      bool varies = n.kind == NodeKind::kInput || n.kind == NodeKind::kParam || n.kind == NodeKind::kLocal ||
                    n.kind == NodeKind::kReduce || n.kind == NodeKind::kIndex;
      if (varies && culprit == kNoNode) culprit = id;
      return culprit == kNoNode;
    });
    const Node& n = nodes_[culprit == kNoNode ? p.value : culprit];
    std::string what = n.kind == NodeKind::kInput   ? "the input '" + InputName(n.slot) + "'"
                       : n.kind == NodeKind::kParam ? "the param '" + script_.params[n.slot].name + "'"
                       : n.kind == NodeKind::kLocal ? "the let '" + script_.lets[n.slot].name + "'"
                                                    : std::string("the array '") + ArrayName(n.slot) + "'";
    Error(n, "the default of param '" + p.name + "' must be a constant, but it uses " + what);
  }
}

// A let is live if the result uses it, directly or through other live lets.
void Compiler::FindLiveLets() {
  live_.assign(script_.lets.size(), 0);
  std::vector<char>& live = live_;
  std::vector<int> pending = {script_.result};
  while (!pending.empty()) {
    int root = pending.back();
    pending.pop_back();
    Walk(root, [&](int, const Node& n) {
      if (n.kind == NodeKind::kLocal && !live[n.slot]) {
        live[n.slot] = 1;
        pending.push_back(script_.lets[n.slot].value);
      }
      return true;
    });
  }
}

void Compiler::WarnUnused() {
  for (std::size_t i = 0; i < script_.lets.size(); ++i) {
    const Binding& let = script_.lets[i];
    if (live_[i]) continue;
    reporter_->Warning(let.line, let.column,
                       "let '" + let.name + (let.uses == 0 ? "' is never used" : "' is only used by unused lets"));
  }
  for (const Binding& p : script_.params)
    if (p.uses == 0) reporter_->Warning(p.line, p.column, "param '" + p.name + "' is never used");
}

// Calls visit(id, node) on the tree under `root` in source order (children left to right),
// without recursion; visit returns false to stop.
template <typename Visit>
void Compiler::Walk(int root, Visit visit) const {
  std::vector<int> stack = {root};
  while (!stack.empty()) {
    int id = stack.back();
    stack.pop_back();
    const Node& n = nodes_[id];
    if (!visit(id, n)) return;
    for (int child : {n.c, n.b, n.a})
      if (child != kNoNode) stack.push_back(child);
  }
}

// [SECTION] Emission ------------------------------------------------------------------------------

// A live let whose value is a leaf just names that leaf's register; others get a local.
void Compiler::EmitLets() {
  letRegister_.assign(script_.lets.size(), 0);
  for (std::size_t i = 0; i < script_.lets.size(); ++i) {
    if (!live_[i]) continue;
    const Binding& let = script_.lets[i];
    if (LeafRegister(let.value, &letRegister_[i])) continue;
    letRegister_[i] = Virtual(RegisterClass::kLocal, static_cast<int>(chunk_->localNames.size()));
    chunk_->localNames.push_back(let.name);
    EmitInto(let.value, letRegister_[i]);
  }
}

std::uint16_t Compiler::Emit(int id, int target) {
  const Node& n = nodes_[id];
  std::uint16_t reg;
  if (LeafRegister(id, &reg)) return reg;
  switch (n.kind) {
    case NodeKind::kReduce: {
      std::uint16_t d = Destination(target);
      EmitOp(n.op, d, Virtual(RegisterClass::kFixed, n.slot), 0, n);
      return d;
    }
    case NodeKind::kIndex: return EmitUnary(n, OpCode::kIndex, n.a, target);
    case NodeKind::kUnary: return EmitUnary(n, n.op, n.a, target);
    case NodeKind::kIf: return EmitIf(n, target);
    default: return EmitChain(id, target);
  }
}

void Compiler::EmitInto(int id, std::uint16_t target) {
  std::uint16_t reg = Emit(id, target);
  if (reg != target) EmitOp(OpCode::kMove, target, reg, 0, nodes_[id], id);
}

// Values that live in a register already: constants, inputs, params, lets, and an array
// element at a constant index.
bool Compiler::LeafRegister(int id, std::uint16_t* reg) {
  const Node& n = nodes_[id];
  if (Folded(id) || n.kind == NodeKind::kNumber) {
    *reg = Constant(Folded(id) ? value_[id] : n.number);
    return true;
  }
  switch (n.kind) {
    case NodeKind::kInput: *reg = Virtual(RegisterClass::kFixed, n.slot); return true;
    case NodeKind::kParam: *reg = Virtual(RegisterClass::kFixed, kFirstParamRegister + n.slot); return true;
    case NodeKind::kLocal: *reg = letRegister_[static_cast<std::size_t>(n.slot)]; return true;
    case NodeKind::kIndex:
      if (!Folded(n.a)) return false;
      *reg = Virtual(RegisterClass::kFixed, n.slot + static_cast<int>(value_[n.a]));
      return true;
    default: return false;
  }
}

// A chain of infix operations `x0 op1 x1 op2 x2 ...` is left-deep; walking down its left spine
// with a loop keeps compile-time recursion within the parser's nesting limit however long
// the chain is.
std::uint16_t Compiler::EmitChain(int id, int target) {
  std::vector<int> spine;
  for (int n = id; IsInfix(nodes_[n].kind) && !Folded(n); n = nodes_[n].a) spine.push_back(n);
  int leftNode = nodes_[spine.back()].a;
  std::uint16_t left = Emit(leftNode);
  for (auto it = spine.rbegin(); it != spine.rend(); ++it) {
    left = EmitTail(*it, left, leftNode, *it == id ? target : kNoTarget);
    leftNode = *it;
  }
  return left;
}

// The part of an infix operation after its left operand, which is in register `left`.
std::uint16_t Compiler::EmitTail(int id, std::uint16_t left, int leftNode, int target) {
  const Node& n = nodes_[id];
  if (n.kind == NodeKind::kBinary) {
    std::uint16_t right = Emit(n.b);
    Release(right);
    Release(left);
    std::uint16_t d = Destination(target);
    EmitOp(n.op, d, left, right, n, leftNode, n.b);
    return d;
  }
  Release(left);
  std::uint16_t d = Destination(target);
  int skip = EmitJump(n.kind == NodeKind::kAnd ? OpCode::kAndJump : OpCode::kOrJump, d, left, n, leftNode);
  std::uint16_t right = Emit(n.b);
  Release(right);
  EmitOp(OpCode::kBool, d, right, 0, n, n.b);
  PatchJump(skip);
  return d;
}

std::uint16_t Compiler::EmitIf(const Node& n, int target) {
  if (Folded(n.a)) return Emit(value_[n.a] != 0 ? n.b : n.c, target);
  if (WantsSelect(n)) return EmitSelect(n, target);
  std::uint16_t d = Destination(target);
  int toElse = EmitCondition(n.a);
  int nanToEnd = EmitJump(OpCode::kNanExit, d, 0, n, n.a);  // a NaN condition makes the if NaN
  EmitInto(n.b, d);
  int toEnd = EmitJump(OpCode::kJump, 0, 0, n);
  PatchJump(toElse);
  EmitInto(n.c, d);
  PatchJump(nanToEnd);
  PatchJump(toEnd);
  return d;
}

// A small if costs less computed both ways with one branch kept (kSelect) than a jump the
// processor mispredicts when the condition follows unpredictable inputs. NaN contagion makes
// the two equal in value: the branch not kept is never seen. Calls to exp and log are too
// dear to compute for nothing.
bool Compiler::WantsSelect(const Node& n) const {
  constexpr int kMaxBranchNodes = 12;  // in both branches together; a folded constant is one
  if (!options_.selects) return false;
  int size = 0;
  std::vector<int> pending = {n.b, n.c};
  while (!pending.empty() && size <= kMaxBranchNodes) {
    const Node& m = nodes_[pending.back()];
    bool folded = Folded(pending.back());
    pending.pop_back();
    ++size;
    if (folded) continue;
    if (m.kind == NodeKind::kUnary && (m.op == OpCode::kExp || m.op == OpCode::kLog)) return false;
    for (int child : {m.a, m.b, m.c})
      if (child != kNoNode) pending.push_back(child);
  }
  return size <= kMaxBranchNodes;
}

std::uint16_t Compiler::EmitSelect(const Node& n, int target) {
  std::uint16_t d = Destination(target);
  EmitInto(n.b, d);
  std::uint16_t otherwise = Emit(n.c);
  std::uint16_t condition = Emit(n.a);
  Release(condition);
  Release(otherwise);
  EmitOp(OpCode::kSelect, d, condition, otherwise, n, n.a, n.c);
  return d;
}

// The jump to an if's else branch; a comparison fuses with it.
int Compiler::EmitCondition(int id) {
  const Node& n = nodes_[id];
  OpCode fused = n.kind != NodeKind::kBinary ? OpCode::kReturn : UnlessFor(n.op);
  if (fused == OpCode::kReturn) {
    std::uint16_t condition = Emit(id);
    Release(condition);
    return EmitJump(OpCode::kJumpIfFalse, 0, condition, n, id);
  }
  std::uint16_t a = Emit(n.a), b = Emit(n.b);
  Release(b);
  Release(a);
  EmitOp(fused, 0, a, b, n, n.a, n.b);
  return static_cast<int>(chunk_->code.size()) - 1;
}

std::uint16_t Compiler::EmitUnary(const Node& n, OpCode op, int operand, int target) {
  std::uint16_t a = Emit(operand);
  Release(a);
  std::uint16_t d = Destination(target);
  std::uint16_t b = op == OpCode::kIndex ? Virtual(RegisterClass::kFixed, n.slot) : 0;
  EmitOp(op, d, a, b, n, operand);
  return d;
}

void Compiler::EmitOp(OpCode op, std::uint16_t d, std::uint16_t a, std::uint16_t b, const Node& at, int nodeA,
                      int nodeB) {
  auto position = [&](int id) {
    return id == kNoNode ? detail::Chunk::Position{} : detail::Chunk::Position{nodes_[id].line, nodes_[id].column};
  };
  chunk_->code.push_back({op, d, a, b});
  chunk_->origins.push_back({{at.line, at.column}, position(nodeA), position(nodeB)});
}

int Compiler::EmitJump(OpCode op, std::uint16_t d, std::uint16_t a, const Node& at, int nodeA) {
  EmitOp(op, d, a, 0, at, nodeA);
  return static_cast<int>(chunk_->code.size()) - 1;
}

void Compiler::PatchJump(int at) {
  Instruction& jump = chunk_->code[static_cast<std::size_t>(at)];
  auto target = static_cast<std::uint16_t>(chunk_->code.size());
  (GetOpInfo(jump.op).shape == OpShape::kCompare ? jump.d : jump.b) = target;
}

std::uint16_t Compiler::Constant(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  auto [it, added] = constantIndex_.emplace(bits, static_cast<std::uint16_t>(chunk_->constants.size()));
  if (added) chunk_->constants.push_back(value);
  return Virtual(RegisterClass::kConstant, it->second);
}

std::uint16_t Compiler::Destination(int target) {
  if (target != kNoTarget) return static_cast<std::uint16_t>(target);
  maxTemps_ = std::max(maxTemps_, temps_ + 1);
  return Virtual(RegisterClass::kTemp, temps_++);
}

// Temporaries are freed in the reverse order of allocation, so they form a stack.
void Compiler::Release(std::uint16_t reg) {
  if (ClassOf(reg) != RegisterClass::kTemp) return;
  KGP_ASSERT(IndexOf(reg) == temps_ - 1);
  --temps_;
}

// Maps virtual registers to frame registers: [inputs | params | constants | locals | temps].
bool Compiler::Relocate() {
  int base[4] = {0, chunk_->FirstConstantRegister(), chunk_->FirstLocalRegister(), chunk_->FirstTempRegister()};
  chunk_->frameSize = base[3] + maxTemps_;
  KGP_ASSERT(chunk_->code.size() <= 0xffffu);  // at most 5 instructions per node
  if (chunk_->frameSize > kFrameCapacity) {
    reporter_->Error(0, 0,
                     "the script is too large to evaluate: it needs " + std::to_string(chunk_->frameSize) +
                         " values (constants, lets and temporaries); the limit is " + std::to_string(kFrameCapacity));
    return false;
  }
  auto map = [&](std::uint16_t& r) { r = static_cast<std::uint16_t>(base[static_cast<int>(ClassOf(r))] + IndexOf(r)); };
  for (Instruction& ins : chunk_->code) {
    switch (GetOpInfo(ins.op).shape) {
      case OpShape::kJump: break;
      case OpShape::kReturn: map(ins.a); break;
      case OpShape::kNanExit: map(ins.d); break;
      case OpShape::kCompare:
        map(ins.a);
        map(ins.b);
        break;
      case OpShape::kBinary:
      case OpShape::kSelect:
      case OpShape::kIndex:
        map(ins.d);
        map(ins.a);
        map(ins.b);
        break;
      default:  // kBranch's b is a target; the others do not use b
        map(ins.d);
        map(ins.a);
        break;
    }
  }
  return true;
}

}  // namespace

bool CompileScript(const Script& script, const CompileOptions& options, Reporter* reporter, detail::Chunk* chunk,
                   std::vector<double>* defaults) {
  *chunk = detail::Chunk{};
  return Compiler(script, options, reporter, chunk).Run(defaults);
}

}  // namespace kgp::fitness
