#include "core/gp/compiled.h"

#include <algorithm>
#include <cstring>

#include "core/base/assert.h"
#include "core/base/enum_table.h"

namespace kgp::gp {
namespace {

// [SECTION] Values --------------------------------------------------------------------------------
// The compiler's intermediate form: a DAG of values in creation order (operands before their
// users, so creation order is an evaluation order), interned so that equal values are one.

enum class ValueKind : std::uint8_t { kInput, kParam, kConstant, kOperation };

struct Value {
  ValueKind kind = ValueKind::kConstant;
  VmOp op = VmOp::kAdd;    // kOperation
  std::int32_t number = 0; // input index, parameter index, constant, or called function
  int operand[4] = {-1, -1, -1, -1};  // a call: its first argument in callArgs_ and their count
};

bool IsCommutative(VmOp op) {
  return op == VmOp::kAdd || op == VmOp::kMul || op == VmOp::kXor || op == VmOp::kOr || op == VmOp::kAnd;
}

// Operands a value reads: up to four, or a call's arguments.
int OperandCount(const Value& v) {
  if (v.kind != ValueKind::kOperation) return 0;
  if (v.op == VmOp::kCall) return v.operand[1];
  return v.op == VmOp::kIfLte ? 4 : 2;
}

std::int32_t Fold(VmOp op, std::int32_t a, std::int32_t b) {
  if (op == VmOp::kDiv) return ProtectedDiv(a, b);
  return ApplyBinary(static_cast<BinaryOp>(static_cast<int>(op)), a, b);
}

class Dag {
 public:
  Dag() { table_.assign(64, -1); }

  int Input(int index) { return Leaf(ValueKind::kInput, index); }
  int Param(int index) { return Leaf(ValueKind::kParam, index); }
  int Constant(std::int32_t value) { return Leaf(ValueKind::kConstant, value); }
  int Binary(VmOp op, int a, int b);
  int IfLte(int a, int b, int c, int d);
  int Call(int function, const int* args, const CompiledFunctions& functions);

  /// The chunk computing `results` (value ids); *stackSize receives what one run of it needs.
  Chunk Emit(const std::vector<int>& results, const CompiledFunctions& functions, std::size_t* stackSize) const;

 private:
  std::vector<bool> Live(const std::vector<int>& results) const;
  // Slots of the live inputs, parameters and constants (the chunk's leaf area); returns the
  // first free slot.
  std::size_t PlaceLeaves(const std::vector<bool>& live, Chunk* chunk, std::vector<std::uint16_t>* slot) const;
  std::vector<int> Schedule(const std::vector<int>& results) const;
  // Emits value id; `previous` is the value computed just before (−1 if none).
  void EmitOperation(std::size_t id, const std::vector<std::uint16_t>& slot, int previous, Chunk* chunk) const;
  bool IsConstant(int v) const { return values_[static_cast<std::size_t>(v)].kind == ValueKind::kConstant; }
  std::int32_t ConstantOf(int v) const { return values_[static_cast<std::size_t>(v)].number; }
  bool Is(int v, std::int32_t constant) const { return IsConstant(v) && ConstantOf(v) == constant; }
  int Identity(VmOp op, int a, int b);
  int Leaf(ValueKind kind, std::int32_t number);
  int Operation(VmOp op, std::int32_t number, const int* operands, int count);
  int Intern(const Value& v);
  std::size_t HashOf(const Value& v) const;
  bool Equal(const Value& x, const Value& y) const;
  const int* OperandsOf(const Value& v) const;
  void Grow();

  std::vector<Value> values_;
  std::vector<int> callArgs_;
  std::vector<int> table_;  // open addressing over values_, −1 empty; at most half full
};

int Dag::Leaf(ValueKind kind, std::int32_t number) {
  Value v;
  v.kind = kind;
  v.number = number;
  return Intern(v);
}

int Dag::Binary(VmOp op, int a, int b) {
  if (IsCommutative(op) && b < a) std::swap(a, b);
  if (IsConstant(a) && IsConstant(b)) return Constant(Fold(op, ConstantOf(a), ConstantOf(b)));
  int same = Identity(op, a, b);
  if (same >= 0) return same;
  const int operands[2] = {a, b};
  return Operation(op, 0, operands, 2);
}

// The value of a op b when one known operand, or one value on both sides, decides it exactly
// (int32 wrap-around, protected division, 5-bit shift counts); −1 if none does.
int Dag::Identity(VmOp op, int a, int b) {
  const bool same = a == b;
  switch (op) {
    case VmOp::kAdd: return Is(a, 0) ? b : Is(b, 0) ? a : -1;
    case VmOp::kSub: return Is(b, 0) ? a : same ? Constant(0) : -1;
    case VmOp::kMul: return Is(a, 0) || Is(b, 0) ? Constant(0) : Is(a, 1) ? b : Is(b, 1) ? a : -1;
    case VmOp::kShl: case VmOp::kShr: {
      const bool noShift = IsConstant(b) && (static_cast<std::uint32_t>(ConstantOf(b)) & 31u) == 0;
      const bool fixed = Is(a, 0) || (op == VmOp::kShr && Is(a, -1));  // 0 and −1 shift into themselves
      return noShift || fixed ? a : -1;
    }
    case VmOp::kXor: return Is(a, 0) ? b : Is(b, 0) ? a : same ? Constant(0) : -1;
    case VmOp::kOr: return Is(a, 0) ? b : Is(b, 0) || same ? a : Is(a, -1) || Is(b, -1) ? Constant(-1) : -1;
    case VmOp::kAnd: return Is(a, 0) || Is(b, 0) ? Constant(0) : Is(a, -1) ? b : Is(b, -1) || same ? a : -1;
    case VmOp::kDiv: return Is(b, 1) ? a : Is(b, 0) || same ? Constant(1) : -1;  // x / x is 1 for every x
    default: return -1;
  }
}

int Dag::IfLte(int a, int b, int c, int d) {
  if (c == d || a == b) return c;
  if (IsConstant(a) && IsConstant(b)) return ConstantOf(a) <= ConstantOf(b) ? c : d;
  const int operands[4] = {a, b, c, d};
  return Operation(VmOp::kIfLte, 0, operands, 4);
}

// `args` holds a value for each of the function's parameters; only those its body reads are
// passed.
int Dag::Call(int function, const int* args, const CompiledFunctions& functions) {
  const std::int32_t shapeValue = functions.ShapeValue(function);
  switch (functions.Shape(function)) {
    case BodyShape::kConstant: return Constant(shapeValue);
    case BodyShape::kInput: return Input(shapeValue);
    case BodyShape::kParam: return args[shapeValue];
    case BodyShape::kGeneral: break;
  }
  const std::vector<std::uint16_t>& params = functions.Body(function).params;
  std::vector<int> passed(params.size());
  for (std::size_t k = 0; k < params.size(); ++k) passed[k] = args[params[k]];
  return Operation(VmOp::kCall, function, passed.data(), static_cast<int>(passed.size()));
}

int Dag::Operation(VmOp op, std::int32_t number, const int* operands, int count) {
  Value v;
  v.kind = ValueKind::kOperation;
  v.op = op;
  v.number = number;
  if (op != VmOp::kCall) {
    std::copy(operands, operands + count, v.operand);
    return Intern(v);
  }
  // A call's arguments go to callArgs_; they are taken back if the call exists already.
  const std::size_t mark = callArgs_.size();
  callArgs_.insert(callArgs_.end(), operands, operands + count);
  v.operand[0] = static_cast<int>(mark);
  v.operand[1] = count;
  const std::size_t before = values_.size();
  int id = Intern(v);
  if (values_.size() == before) callArgs_.resize(mark);
  return id;
}

const int* Dag::OperandsOf(const Value& v) const {
  return v.op == VmOp::kCall && v.kind == ValueKind::kOperation ? callArgs_.data() + v.operand[0] : v.operand;
}

std::size_t Dag::HashOf(const Value& v) const {
  std::uint64_t h = (static_cast<std::uint64_t>(v.kind) << 8 | static_cast<std::uint64_t>(v.op)) * 0x9e3779b97f4a7c15ULL;
  h = (h ^ static_cast<std::uint32_t>(v.number)) * 0x100000001b3ULL;
  const int* operands = OperandsOf(v);
  for (int k = 0; k < OperandCount(v); ++k) h = (h ^ static_cast<std::uint32_t>(operands[k])) * 0x100000001b3ULL;
  return static_cast<std::size_t>(h ^ (h >> 29));
}

bool Dag::Equal(const Value& x, const Value& y) const {
  if (x.kind != y.kind || x.op != y.op || x.number != y.number || OperandCount(x) != OperandCount(y)) return false;
  return std::equal(OperandsOf(x), OperandsOf(x) + OperandCount(x), OperandsOf(y));
}

int Dag::Intern(const Value& v) {
  const std::size_t mask = table_.size() - 1;
  std::size_t at = HashOf(v) & mask;
  for (; table_[at] >= 0; at = (at + 1) & mask)
    if (Equal(values_[static_cast<std::size_t>(table_[at])], v)) return table_[at];
  const int id = static_cast<int>(values_.size());
  values_.push_back(v);
  table_[at] = id;
  if (2 * values_.size() > table_.size()) Grow();
  return id;
}

void Dag::Grow() {
  table_.assign(2 * table_.size(), -1);
  const std::size_t mask = table_.size() - 1;
  for (std::size_t id = 0; id < values_.size(); ++id) {
    std::size_t at = HashOf(values_[id]) & mask;
    while (table_[at] >= 0) at = (at + 1) & mask;
    table_[at] = static_cast<int>(id);
  }
}

// [SECTION] Emitting ------------------------------------------------------------------------------

std::uint16_t Slot(std::size_t slot) {
  KGP_ASSERT(slot <= 0xffff);
  return static_cast<std::uint16_t>(slot);
}

std::vector<bool> Dag::Live(const std::vector<int>& results) const {
  // Later values read only earlier ones, so one backward pass finds everything reached.
  std::vector<bool> live(values_.size(), false);
  for (int r : results) live[static_cast<std::size_t>(r)] = true;
  for (std::size_t id = values_.size(); id-- > 0;) {
    if (!live[id]) continue;
    const int* operands = OperandsOf(values_[id]);
    for (int k = 0; k < OperandCount(values_[id]); ++k) live[static_cast<std::size_t>(operands[k])] = true;
  }
  return live;
}

std::size_t Dag::PlaceLeaves(const std::vector<bool>& live, Chunk* chunk, std::vector<std::uint16_t>* slot) const {
  for (std::size_t id = 0; id < values_.size(); ++id)
    if (live[id] && values_[id].kind == ValueKind::kParam) chunk->params.push_back(Slot(values_[id].number));
  std::sort(chunk->params.begin(), chunk->params.end());
  chunk->constantBase = Slot(kParamBase + chunk->params.size());
  std::size_t next = chunk->constantBase;
  for (std::size_t id = 0; id < values_.size(); ++id) {
    const Value& v = values_[id];
    if (!live[id]) continue;
    switch (v.kind) {
      case ValueKind::kInput:
        chunk->readsInputs = true;
        (*slot)[id] = Slot(static_cast<std::size_t>(v.number));
        break;
      case ValueKind::kParam: {
        auto rank = std::lower_bound(chunk->params.begin(), chunk->params.end(), v.number) - chunk->params.begin();
        (*slot)[id] = Slot(kParamBase + static_cast<std::size_t>(rank));
        break;
      }
      case ValueKind::kConstant:
        chunk->constants.push_back(v.number);
        (*slot)[id] = Slot(next++);
        break;
      case ValueKind::kOperation: break;
    }
  }
  return next;
}

// The live operations in emission order: a post-order walk from the results in which each
// operation's operands come in order of height, the highest last, so that the operand on the
// longest chain is the one computed just before its user.
std::vector<int> Dag::Schedule(const std::vector<int>& results) const {
  std::vector<int> height(values_.size(), 0);  // longest chain of operations down to a leaf
  for (std::size_t id = 0; id < values_.size(); ++id) {
    const int* operands = OperandsOf(values_[id]);
    for (int k = 0; k < OperandCount(values_[id]); ++k)
      height[id] = std::max(height[id], height[static_cast<std::size_t>(operands[k])] + 1);
  }
  std::vector<int> order;
  std::vector<bool> emitted(values_.size(), false);
  std::vector<std::pair<int, bool>> todo;  // (value, operands pushed)
  std::vector<int> children;
  for (int r : results) {
    todo.push_back({r, false});
    while (!todo.empty()) {
      const auto [id, expanded] = todo.back();
      const Value& v = values_[static_cast<std::size_t>(id)];
      if (emitted[static_cast<std::size_t>(id)] || v.kind != ValueKind::kOperation) {
        todo.pop_back();
        continue;
      }
      if (expanded) {
        todo.pop_back();
        emitted[static_cast<std::size_t>(id)] = true;
        order.push_back(id);
        continue;
      }
      todo.back().second = true;
      const int* operands = OperandsOf(v);
      children.assign(operands, operands + OperandCount(v));
      std::stable_sort(children.begin(), children.end(), [&](int x, int y) {
        return height[static_cast<std::size_t>(x)] > height[static_cast<std::size_t>(y)];
      });
      for (int c : children) todo.push_back({c, false});  // the lowest on top: walked first
    }
  }
  return order;
}

void Dag::EmitOperation(std::size_t id, const std::vector<std::uint16_t>& slot, int previous, Chunk* chunk) const {
  const Value& v = values_[id];
  const int* operands = OperandsOf(v);
  auto slotOf = [&](int k) { return slot[static_cast<std::size_t>(operands[k])]; };
  VmInstruction ins{v.op, 0, slot[id], 0, 0};
  if (v.op == VmOp::kCall) {
    ins.argCount = static_cast<std::uint8_t>(OperandCount(v));
    ins.a = Slot(static_cast<std::size_t>(v.number));
    ins.b = Slot(chunk->argSlots.size());
    for (int k = 0; k < OperandCount(v); ++k) chunk->argSlots.push_back(slotOf(k));
    chunk->code.push_back(ins);
    return;
  }
  // Words holding operands k and k + 1 of v; an operand in the accumulator reads slot 0.
  auto word = [&](VmOp op, std::uint16_t dst, int k) {
    VmInstruction w{op, 0, dst, slotOf(k), slotOf(k + 1)};
    if (operands[k] == previous) w.argCount |= kVmAccA, w.a = 0;
    if (operands[k + 1] == previous) w.argCount |= kVmAccB, w.b = 0;
    return w;
  };
  chunk->code.push_back(word(v.op, slot[id], 0));
  if (v.op == VmOp::kIfLte) chunk->code.push_back(word(VmOp::kOperands, 0, 2));
}

Chunk Dag::Emit(const std::vector<int>& results, const CompiledFunctions& functions, std::size_t* stackSize) const {
  const std::vector<bool> live = Live(results);
  Chunk chunk;
  std::vector<std::uint16_t> slot(values_.size(), 0);
  std::size_t next = PlaceLeaves(live, &chunk, &slot);
  std::size_t callStack = 0;  // the deepest call's need
  int previous = -1;          // the value in the accumulator
  for (int id : Schedule(results)) {
    const auto at = static_cast<std::size_t>(id);
    slot[at] = Slot(next++);
    EmitOperation(at, slot, previous, &chunk);
    previous = id;
    if (values_[at].op == VmOp::kCall) callStack = std::max(callStack, functions.StackSize(values_[at].number));
  }
  for (int r : results) chunk.results.push_back(slot[static_cast<std::size_t>(r)]);
  chunk.frameSize = Slot(next);
  *stackSize = next + callStack;
  return chunk;
}

// [SECTION] Front ends ----------------------------------------------------------------------------

// The value of `tree` (postfix: one stack of value ids); ARGk is parameter k.
int TreeValue(Dag* dag, const Tree& tree, const CompiledFunctions& functions) {
  std::vector<int> stack;
  stack.reserve(tree.size());
  for (const Node& n : tree) {
    const int arity = n.arity;
    int* args = stack.data() + stack.size() - static_cast<std::size_t>(arity);
    int value = -1;
    switch (n.op) {
      case Op::kConst: value = dag->Constant(n.value); break;
      case Op::kSensor: value = dag->Input(n.value); break;
      case Op::kLight: value = dag->Input(kInputsPerKind + n.value); break;
      case Op::kArg: value = dag->Param(n.value); break;
      case Op::kIflte: value = dag->IfLte(args[0], args[1], args[2], args[3]); break;
      case Op::kCall: value = dag->Call(n.value, args, functions); break;
      case Op::kDiv: value = dag->Binary(VmOp::kDiv, args[0], args[1]); break;
      default: value = dag->Binary(VmOpOf(BinaryOf(n.op)), args[0], args[1]); break;
    }
    stack.resize(stack.size() - static_cast<std::size_t>(arity));
    stack.push_back(value);
  }
  KGP_ASSERT(stack.size() == 1);
  return stack.back();
}

struct VmOpName {
  VmOp op;
  const char* name;
};
// ORDER VMOP
constexpr VmOpName kVmOpNames[] = {
    {VmOp::kAdd, "Add"}, {VmOp::kSub, "Sub"},     {VmOp::kMul, "Mul"},       {VmOp::kShl, "SHL"},
    {VmOp::kShr, "SHR"}, {VmOp::kXor, "XOR"},     {VmOp::kOr, "OR"},         {VmOp::kAnd, "AND"},
    {VmOp::kDiv, "Div"}, {VmOp::kIfLte, "IFLTE"}, {VmOp::kOperands, "(operands)"}, {VmOp::kCall, "call"},
};
static_assert(base::IsEnumTable(kVmOpNames, &VmOpName::op), "ORDER VMOP: one name per opcode");

// [SECTION] The VM --------------------------------------------------------------------------------

void Enter(const Chunk& chunk, std::int32_t* fp, const ProgramInputs& in) {
  if (chunk.readsInputs) {
    std::memcpy(fp, in.s, sizeof in.s);
    std::memcpy(fp + kInputsPerKind, in.l, sizeof in.l);
  }
  if (!chunk.constants.empty())
    std::memcpy(fp + chunk.constantBase, chunk.constants.data(), chunk.constants.size() * sizeof(std::int32_t));
}

void Execute(const Chunk& chunk, std::int32_t* fp, const ProgramInputs& in, const CompiledFunctions& functions);

// A call's value: the callee's frame follows the caller's.
std::int32_t CallBody(const VmInstruction& ins, const Chunk& caller, std::int32_t* fp, const ProgramInputs& in,
                      const CompiledFunctions& functions) {
  const Chunk& body = functions.Body(ins.a);
  std::int32_t* frame = fp + caller.frameSize;
  const std::uint16_t* args = caller.argSlots.data() + ins.b;
  for (int k = 0; k < ins.argCount; ++k) frame[kParamBase + k] = fp[args[k]];
  Enter(body, frame, in);
  Execute(body, frame, in, functions);
  return frame[body.results[0]];
}

// An operand: its slot, or the accumulator when `flag` is set.
inline std::int32_t Operand(const std::int32_t* fp, std::uint16_t slot, std::uint8_t flags, std::uint8_t flag,
                            std::int32_t acc) {
  const std::int32_t value = fp[slot];
  return (flags & flag) != 0 ? acc : value;
}

// The case label of an instruction: its opcode and its two accumulator flags. A two-operand
// operation has a case for each way of reading its operands, so the accumulator is read without
// a select; IFLTE's c and d and a call's arguments are read through Operand.
constexpr unsigned DispatchKey(VmOp op, unsigned accFlags) { return 4u * static_cast<unsigned>(op) + accFlags; }

// The four cases of a two-operand operation: x and y from the frame or the accumulator. The
// operators are named one by one (ORDER BINARY, the semantics of gp/primitives.h): Fold, which
// picks from ApplyBinary's array of all eight, made the baseline workload 10 % slower here even
// with a constant opcode.
#define KGP_VM_BINARY(OP, EXPR)                                     \
  case DispatchKey(OP, 0): x = fp[ins.a], y = fp[ins.b]; acc = EXPR; break; \
  case DispatchKey(OP, kVmAccA): x = acc, y = fp[ins.b]; acc = EXPR; break; \
  case DispatchKey(OP, kVmAccB): x = fp[ins.a], y = acc; acc = EXPR; break; \
  case DispatchKey(OP, kVmAccA | kVmAccB): x = y = acc; acc = EXPR; break;

// The dispatch loop: one switch over opcode and flags. On-line evaluation runs one program for
// many consecutive steps, so the indirect jump learns its sequence of cases; measured end to end
// this beats computing the operators without a branch (docs/gp-methods.md, "Program engine").
// acc holds the last result; it is stored to its slot too, for later users.
void Execute(const Chunk& chunk, std::int32_t* fp, const ProgramInputs& in, const CompiledFunctions& functions) {
  std::int32_t acc = 0, x = 0, y = 0;
  const VmInstruction* end = chunk.code.data() + chunk.code.size();
  for (const VmInstruction* ip = chunk.code.data(); ip != end; ++ip) {
    const VmInstruction ins = *ip;
    switch (DispatchKey(ins.op, ins.argCount & (kVmAccA | kVmAccB))) {  // ORDER VMOP
      KGP_VM_BINARY(VmOp::kAdd, WrapAdd(x, y))
      KGP_VM_BINARY(VmOp::kSub, WrapSub(x, y))
      KGP_VM_BINARY(VmOp::kMul, WrapMul(x, y))
      KGP_VM_BINARY(VmOp::kShl, ShiftLeft(x, y))
      KGP_VM_BINARY(VmOp::kShr, ShiftRight(x, y))
      KGP_VM_BINARY(VmOp::kXor, x ^ y)
      KGP_VM_BINARY(VmOp::kOr, x | y)
      KGP_VM_BINARY(VmOp::kAnd, x & y)
      KGP_VM_BINARY(VmOp::kDiv, ProtectedDiv(x, y))
      default:
        if (ins.op == VmOp::kIfLte) {
          acc = IfLte(Operand(fp, ins.a, ins.argCount, kVmAccA, acc), Operand(fp, ins.b, ins.argCount, kVmAccB, acc),
                      Operand(fp, ip[1].a, ip[1].argCount, kVmAccA, acc),
                      Operand(fp, ip[1].b, ip[1].argCount, kVmAccB, acc));
          ++ip;  // the kOperands word
        } else {
          KGP_ASSERT(ins.op == VmOp::kCall);  // a call's argCount is its count, not flags
          acc = CallBody(ins, chunk, fp, in, functions);
        }
        break;
    }
    fp[ins.dst] = acc;
  }
}
#undef KGP_VM_BINARY

// What a body reduces to, for its callers: a body without code returns an input, a parameter
// or a constant.
BodyShape ShapeOf(const Chunk& body, std::int32_t* value) {
  if (!body.code.empty()) return BodyShape::kGeneral;
  const int slot = body.results[0];
  if (slot < kParamBase) {
    *value = slot;
    return BodyShape::kInput;
  }
  if (slot < body.constantBase) {
    *value = body.params[static_cast<std::size_t>(slot - kParamBase)];
    return BodyShape::kParam;
  }
  *value = body.constants[static_cast<std::size_t>(slot - body.constantBase)];
  return BodyShape::kConstant;
}

}  // namespace

// [SECTION] Public API ----------------------------------------------------------------------------

int CompiledFunctions::InstructionCount() const {
  int count = 0;
  for (const Chunk& c : chunks_) count += static_cast<int>(c.code.size());
  return count;
}

void CompiledFunctions::CompileBody(const FunctionTable& table, std::size_t f, std::vector<char>* state) {
  if ((*state)[f] == 2) return;
  KGP_ASSERT((*state)[f] == 0);  // 1: f is being compiled, so it calls itself
  (*state)[f] = 1;
  for (const Node& n : table[f])
    if (n.op == Op::kCall) CompileBody(table, static_cast<std::size_t>(n.value), state);
  Dag dag;
  const int result = TreeValue(&dag, table[f], *this);
  chunks_[f] = dag.Emit({result}, *this, &stackSizes_[f]);
  shapes_[f].shape = ShapeOf(chunks_[f], &shapes_[f].value);
  (*state)[f] = 2;
}

CompiledFunctions CompileFunctions(const FunctionTable& table) {
  const std::size_t n = table.size();
  CompiledFunctions out;
  out.chunks_.resize(n);
  out.shapes_.resize(n);
  out.stackSizes_.assign(n, 0);
  std::vector<char> state(n, 0);  // 0 to do, 1 in progress, 2 done
  for (std::size_t f = 0; f < n; ++f) out.CompileBody(table, f, &state);
  return out;
}

CompiledProgram CompileTreeProgram(const TreeProgram& program, const CompiledFunctions& functions) {
  Dag dag;
  std::vector<int> results;
  for (const Tree& tree : program.results) results.push_back(TreeValue(&dag, tree, functions));
  CompiledProgram out;
  out.chunk_ = dag.Emit(results, functions, &out.stackSize_);
  return out;
}

CompiledIndividual CompileWithFunctions(const TreeProgram& program, const FunctionTable& functions) {
  CompiledIndividual c;
  c.functions = CompileFunctions(functions);
  c.program = CompileTreeProgram(program, c.functions);
  return c;
}

CompiledProgram CompileLinearProgram(const LinearProgram& program, bool memory) {
  Dag dag;
  int reg[kLinearDestCount];  // the value in each destination register: m1, m2, a..f
  for (int d = 0; d < kLinearDestCount; ++d) reg[d] = memory ? dag.Param(d) : dag.Constant(0);
  auto read = [&](int source) { return source < kInputSlots ? dag.Input(source) : reg[2 + source - kInputSlots]; };
  for (const Instruction& ins : program) {
    const int a = read(ins.source);
    const int b = ins.immediate ? dag.Constant(ins.operand) : read(ins.operand);
    reg[ins.dest] = dag.Binary(VmOpOf(ins.op), a, b);
  }
  std::vector<int> results(reg, reg + (memory ? kLinearDestCount : 2));
  CompiledProgram out;
  out.chunk_ = dag.Emit(results, CompiledFunctions{}, &out.stackSize_);
  return out;
}

void CompiledProgram::Run(const ProgramInputs& in, const std::int32_t* params, std::int32_t* results,
                          const CompiledFunctions& functions, VmStack* stack) const {
  KGP_ASSERT(stack->Size() >= stackSize_);
  std::int32_t* fp = stack->Data();
  for (std::size_t k = 0; k < chunk_.params.size(); ++k) fp[kParamBase + k] = params[chunk_.params[k]];
  Enter(chunk_, fp, in);
  Execute(chunk_, fp, in, functions);
  for (std::size_t r = 0; r < chunk_.results.size(); ++r) results[r] = fp[chunk_.results[r]];
}

ProgramOutputs CompiledProgram::Run(const ProgramInputs& in, const CompiledFunctions& functions,
                                    VmStack* stack) const {
  KGP_ASSERT(ResultCount() == 2 && chunk_.params.empty());
  std::int32_t results[2];
  Run(in, nullptr, results, functions, stack);
  return {results[0], results[1]};
}

int CompiledProgram::InstructionCount() const { return static_cast<int>(chunk_.code.size()); }

std::string Disassemble(const Chunk& chunk) {
  auto r = [](std::uint16_t slot) { return " r" + std::to_string(slot); };
  // Operands of a word: "acc" for one flagged as the accumulator.
  auto operands = [&](const VmInstruction& w) {
    return ((w.argCount & kVmAccA) != 0 ? std::string(" acc") : r(w.a)) +
           ((w.argCount & kVmAccB) != 0 ? std::string(" acc") : r(w.b));
  };
  std::string out = "frame " + std::to_string(chunk.frameSize) + ", parameters";
  for (std::uint16_t p : chunk.params) out += " ARG" + std::to_string(p);
  out += ", constants";
  for (std::size_t k = 0; k < chunk.constants.size(); ++k)
    out += r(static_cast<std::uint16_t>(chunk.constantBase + k)) + "=" + std::to_string(chunk.constants[k]);
  out += "\n";
  for (std::size_t i = 0; i < chunk.code.size(); ++i) {
    const VmInstruction& ins = chunk.code[i];
    out += " " + r(ins.dst) + " = " + kVmOpNames[static_cast<int>(ins.op)].name;
    if (ins.op == VmOp::kCall) {
      out += " F" + std::to_string(ins.a);
      for (int k = 0; k < ins.argCount; ++k) out += r(chunk.argSlots[ins.b + static_cast<std::size_t>(k)]);
    } else {
      out += operands(ins);
    }
    if (ins.op == VmOp::kIfLte) {
      out += operands(chunk.code[++i]);
    }
    out += "\n";
  }
  out += "results";
  for (std::uint16_t s : chunk.results) out += r(s);
  return out + "\n";
}

}  // namespace kgp::gp
