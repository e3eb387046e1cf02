#include "core/expr/vm.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/expr/builtins.h"
#include "core/expr/ops.h"

namespace kgp::expr {
namespace {

inline double LoadIndexed(const double* array, double index) {
  if (index >= 0 && index < kArrayLength) {
    auto k = static_cast<int>(index);
    if (k == index) return array[k];
  }
  return ops::kNaN;
}

// Left to right, so sum(s) is bit-identical to s0 + s1 + ... + s7.
inline double SumOf(const double* array) {
  double sum = array[0];
  for (int k = 1; k < kArrayLength; ++k) sum = sum + array[k];
  return sum;
}

template <double (*Pick)(double, double)>
inline double Reduce(const double* array) {
  double best = array[0];
  for (int k = 1; k < kArrayLength; ++k) best = Pick(best, array[k]);
  return best;
}

// Truth of a condition; a NaN is false and marks the run as poisoned.
inline bool Truth(double x, bool* poisoned) {
  if (x == 0) return false;
  if (x != x) {
    *poisoned = true;
    return false;
  }
  return true;
}

// Truth as a value, 1 or 0, without a branch on the value itself; NaN poisons.
inline double TruthValue(double x, bool* poisoned) {
  if (x != x) *poisoned = true;
  return x != 0 && x == x ? 1.0 : 0.0;
}

// The jump of a fused comparison: taken unless the comparison holds; NaN operands poison.
inline bool Fails(bool holds, double a, double b, bool* poisoned) {
  if (holds) return false;
  if (ops::Unordered(a, b)) *poisoned = true;
  return true;
}

// Follows non-finite values back to where they arose. Every register carries an origin: the
// index of a record, or -1 while its value is finite. An operation whose operands are finite
// but whose result is not starts a new record; otherwise the result inherits an operand's.
class Tracer {
 public:
  Tracer() {
    for (int& o : origin_) o = -1;
  }

  void Before(int pc, const Instruction& ins, const double* r);
  void After(const Instruction& ins, const double* r);
  void Finish(double result, bool poisoned, NonFiniteOrigin* out) const;

 private:
  int Operand(std::uint16_t reg, bool isB, const double* r);
  int NewRecord(double value, int input = -1, bool inputIsB = false);

  std::vector<NonFiniteOrigin> records_;
  int origin_[kFrameCapacity];
  int poisonOrigin_ = -1;
  // The instruction being executed: its index, operand values and their origins.
  int pc_ = 0;
  double left_ = 0, right_ = 0;
  int leftOrigin_ = -1, rightOrigin_ = -1;
};

// The origin of operand `reg`; a non-finite input gets one the first time it is read.
int Tracer::Operand(std::uint16_t reg, bool isB, const double* r) {
  if (reg < kInputCount && origin_[reg] < 0 && !std::isfinite(r[reg])) origin_[reg] = NewRecord(r[reg], reg, isB);
  return origin_[reg];
}

void Tracer::Before(int pc, const Instruction& ins, const double* r) {
  pc_ = pc;
  leftOrigin_ = rightOrigin_ = -1;
  OpShape shape = GetOpInfo(ins.op).shape;
  bool twoOperands = shape == OpShape::kBinary || shape == OpShape::kCompare;
  if (twoOperands) {
    left_ = r[ins.a];
    right_ = r[ins.b];
    leftOrigin_ = Operand(ins.a, false, r);
    rightOrigin_ = Operand(ins.b, true, r);
  } else if (shape != OpShape::kReduce && shape != OpShape::kJump) {  // one operand, in a
    right_ = r[ins.a];
    rightOrigin_ = Operand(ins.a, false, r);
  }
  // A NaN tested for truth poisons the run: remember where the first such NaN came from.
  bool tests = shape == OpShape::kTest || shape == OpShape::kBranch || shape == OpShape::kCompare;
  bool nan = twoOperands ? ops::Unordered(left_, right_) : right_ != right_;
  if (tests && nan && poisonOrigin_ < 0) poisonOrigin_ = twoOperands && left_ != left_ ? leftOrigin_ : rightOrigin_;
}

void Tracer::After(const Instruction& ins, const double* r) {
  switch (GetOpInfo(ins.op).shape) {
    case OpShape::kMove: origin_[ins.d] = rightOrigin_; return;
    case OpShape::kBranch:  // and/or set d to 0 or 1 (or kBool will); kJumpIfFalse has no d
      if (ins.op != OpCode::kJumpIfFalse) origin_[ins.d] = -1;
      return;
    case OpShape::kJump:
    case OpShape::kCompare:
    case OpShape::kReturn: return;
    default: break;
  }
  double value = r[ins.d];
  if (std::isfinite(value)) {
    origin_[ins.d] = -1;
  } else {
    origin_[ins.d] = leftOrigin_ >= 0 ? leftOrigin_ : rightOrigin_ >= 0 ? rightOrigin_ : NewRecord(value);
  }
}

int Tracer::NewRecord(double value, int input, bool inputIsB) {
  NonFiniteOrigin record;
  record.instruction = pc_;
  record.input = input;
  record.inputIsB = inputIsB;
  record.left = left_;
  record.right = right_;
  record.value = value;
  records_.push_back(record);
  return static_cast<int>(records_.size()) - 1;
}

void Tracer::Finish(double result, bool poisoned, NonFiniteOrigin* out) const {
  *out = NonFiniteOrigin{};
  if (std::isfinite(result) && !poisoned) return;
  int origin = std::isfinite(result) ? poisonOrigin_ : rightOrigin_;  // rightOrigin_: the return's operand
  if (origin < 0) {  // not expected; point at the return rather than nowhere
    out->instruction = pc_;
    out->value = poisoned ? ops::kNaN : result;
    return;
  }
  *out = records_[static_cast<std::size_t>(origin)];
  out->viaCondition = std::isfinite(result);
}

// Params and constants are copied into the frame with one 8-byte store per register: the
// compiler would otherwise turn the loop into a memcpy call, whose wide stores the first
// 8-byte reads cannot forward from (a measured 30% of wall_following's time). The
// compiler-only fence keeps the loop as written, on every target.
inline void Copy(double* to, const double* from, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    to[i] = from[i];
    std::atomic_signal_fence(std::memory_order_seq_cst);
  }
}

// One loop for both modes; with kTraced false the tracer calls compile away.
template <bool kTraced>
double Execute(const detail::Chunk& chunk, const double* params, const FitnessInputs& in, Tracer* tracer,
               NonFiniteOrigin* origin) {
  double r[kFrameCapacity];
  std::memcpy(r, &in, sizeof in);  // the frame starts with the inputs, in the same order
  Copy(r + kFirstParamRegister, params, static_cast<std::size_t>(chunk.paramCount));
  Copy(r + chunk.FirstConstantRegister(), chunk.constants.data(), chunk.constants.size());
  const Instruction* const code = chunk.code.data();
  bool poisoned = false;
  static_assert(kOpCount == 37, "ORDER OP: the switch below handles every opcode");
  for (const Instruction* ip = code;;) {
    const Instruction& ins = *ip++;
    if constexpr (kTraced) tracer->Before(static_cast<int>(ip - 1 - code), ins, r);
    switch (ins.op) {  // ORDER OP
      case OpCode::kMove: r[ins.d] = r[ins.a]; break;
      case OpCode::kSum: r[ins.d] = SumOf(r + ins.a); break;
      case OpCode::kMean: r[ins.d] = SumOf(r + ins.a) / kArrayLength; break;
      case OpCode::kMinOf: r[ins.d] = Reduce<ops::Min>(r + ins.a); break;
      case OpCode::kMaxOf: r[ins.d] = Reduce<ops::Max>(r + ins.a); break;
      case OpCode::kIndex: r[ins.d] = LoadIndexed(r + ins.b, r[ins.a]); break;
      case OpCode::kNeg: r[ins.d] = -r[ins.a]; break;
      case OpCode::kNot: r[ins.d] = TruthValue(r[ins.a], &poisoned) == 0 ? 1.0 : 0.0; break;
      case OpCode::kBool: r[ins.d] = TruthValue(r[ins.a], &poisoned); break;
      case OpCode::kAbs: r[ins.d] = std::fabs(r[ins.a]); break;
      case OpCode::kSqrt: r[ins.d] = std::sqrt(r[ins.a]); break;
      case OpCode::kExp: r[ins.d] = base::Exp(r[ins.a]); break;
      case OpCode::kLog: r[ins.d] = base::Log(r[ins.a]); break;
      case OpCode::kAdd: r[ins.d] = r[ins.a] + r[ins.b]; break;
      case OpCode::kSub: r[ins.d] = r[ins.a] - r[ins.b]; break;
      case OpCode::kMul: r[ins.d] = r[ins.a] * r[ins.b]; break;
      case OpCode::kDiv: r[ins.d] = r[ins.a] / r[ins.b]; break;
      case OpCode::kMod: r[ins.d] = ops::Mod(r[ins.a], r[ins.b]); break;
      case OpCode::kLess: r[ins.d] = ops::Less(r[ins.a], r[ins.b]); break;
      case OpCode::kLessEqual: r[ins.d] = ops::LessEqual(r[ins.a], r[ins.b]); break;
      case OpCode::kGreater: r[ins.d] = ops::Less(r[ins.b], r[ins.a]); break;
      case OpCode::kGreaterEqual: r[ins.d] = ops::LessEqual(r[ins.b], r[ins.a]); break;
      case OpCode::kEqual: r[ins.d] = ops::Equal(r[ins.a], r[ins.b]); break;
      case OpCode::kNotEqual: r[ins.d] = ops::NotEqual(r[ins.a], r[ins.b]); break;
      case OpCode::kMin: r[ins.d] = ops::Min(r[ins.a], r[ins.b]); break;
      case OpCode::kMax: r[ins.d] = ops::Max(r[ins.a], r[ins.b]); break;
      case OpCode::kJump: ip = code + ins.b; break;
      case OpCode::kJumpIfFalse:
        if (!Truth(r[ins.a], &poisoned)) ip = code + ins.b;
        break;
      case OpCode::kAndJump:
        if (!Truth(r[ins.a], &poisoned)) {
          r[ins.d] = 0;
          ip = code + ins.b;
        }
        break;
      case OpCode::kOrJump:
        if (Truth(r[ins.a], &poisoned)) {
          r[ins.d] = 1;
          ip = code + ins.b;
        }
        break;
      case OpCode::kUnlessLess:
        if (Fails(r[ins.a] < r[ins.b], r[ins.a], r[ins.b], &poisoned)) ip = code + ins.d;
        break;
      case OpCode::kUnlessLessEqual:
        if (Fails(r[ins.a] <= r[ins.b], r[ins.a], r[ins.b], &poisoned)) ip = code + ins.d;
        break;
      case OpCode::kUnlessGreater:
        if (Fails(r[ins.a] > r[ins.b], r[ins.a], r[ins.b], &poisoned)) ip = code + ins.d;
        break;
      case OpCode::kUnlessGreaterEqual:
        if (Fails(r[ins.a] >= r[ins.b], r[ins.a], r[ins.b], &poisoned)) ip = code + ins.d;
        break;
      case OpCode::kUnlessEqual:
        if (Fails(r[ins.a] == r[ins.b], r[ins.a], r[ins.b], &poisoned)) ip = code + ins.d;
        break;
      case OpCode::kUnlessNotEqual:  // not `!=`, which holds for NaN
        if (Fails(r[ins.a] < r[ins.b] || r[ins.a] > r[ins.b], r[ins.a], r[ins.b], &poisoned)) ip = code + ins.d;
        break;
      case OpCode::kReturn:
        if constexpr (kTraced) tracer->Finish(r[ins.a], poisoned, origin);
        return poisoned ? ops::kNaN : r[ins.a];
    }
    if constexpr (kTraced) tracer->After(ins, r);
  }
}

}  // namespace

double Run(const detail::Chunk& chunk, const double* params, const FitnessInputs& in) {
  return Execute<false>(chunk, params, in, nullptr, nullptr);
}

double RunTraced(const detail::Chunk& chunk, const double* params, const FitnessInputs& in, NonFiniteOrigin* origin) {
  Tracer tracer;
  return Execute<true>(chunk, params, in, &tracer, origin);
}

}  // namespace kgp::expr
