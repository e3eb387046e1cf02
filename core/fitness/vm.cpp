#include "core/fitness/detail/vm.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/fitness/detail/builtins.h"
#include "core/fitness/detail/ops.h"

namespace kgp::fitness {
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

// `condition ? then : otherwise` computed with bit masks, so an unpredictable condition costs
// no mispredicted branch.
inline double Pick(bool condition, double then, double otherwise) {
  std::uint64_t a, b;
  std::memcpy(&a, &then, sizeof a);
  std::memcpy(&b, &otherwise, sizeof b);
  std::uint64_t mask = 0 - static_cast<std::uint64_t>(condition);
  std::uint64_t bits = (a & mask) | (b & ~mask);
  double out;
  std::memcpy(&out, &bits, sizeof out);
  return out;
}

// 1 if x is nonzero, 0 if it is zero, NaN if it is NaN.
inline double Truth(double x) { return Pick(x == x, x != 0 ? 1.0 : 0.0, x); }

// A conditional jump's three ways out: to `target` when the condition fails, into the next
// instruction (its kNanExit) when it is NaN, past that instruction when it holds.
inline const Instruction* Branch(bool holds, bool nan, const Instruction* ip, const Instruction* target) {
  if (holds) return ip + 1;
  return nan ? ip : target;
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
  void Finish(double result, NonFiniteOrigin* out) const;

 private:
  int Operand(std::uint16_t reg, bool isB, const double* r);
  int NewRecord(double value, int input = -1, bool inputIsB = false);

  std::vector<NonFiniteOrigin> records_;
  int origin_[kFrameCapacity];
  // The instruction being executed: its index, operand values and their origins.
  int pc_ = 0;
  double left_ = 0, right_ = 0;
  int leftOrigin_ = -1, rightOrigin_ = -1;
  int nanConditionOrigin_ = -1;  // of the NaN a conditional jump sent to its kNanExit
};

// The origin of operand `reg`; a non-finite input gets one the first time it is read.
int Tracer::Operand(std::uint16_t reg, bool isB, const double* r) {
  if (reg < kInputCount && origin_[reg] < 0 && !std::isfinite(r[reg])) origin_[reg] = NewRecord(r[reg], reg, isB);
  return origin_[reg];
}

void Tracer::Before(int pc, const Instruction& ins, const double* r) {
  pc_ = pc;
  leftOrigin_ = rightOrigin_ = -1;
  switch (GetOpInfo(ins.op).shape) {
    case OpShape::kBinary:
    case OpShape::kCompare:
      left_ = r[ins.a];
      right_ = r[ins.b];
      leftOrigin_ = Operand(ins.a, false, r);
      rightOrigin_ = Operand(ins.b, true, r);
      break;
    case OpShape::kSelect: {  // the operand that decides the result: the NaN condition, or the value kept
      double condition = r[ins.a];
      bool kept = condition != condition || condition != 0;
      int conditionOrigin = Operand(ins.a, false, r);
      right_ = condition != condition ? condition : kept ? r[ins.d] : r[ins.b];
      rightOrigin_ = condition != condition ? conditionOrigin : kept ? origin_[ins.d] : Operand(ins.b, true, r);
      break;
    }
    case OpShape::kReduce:
    case OpShape::kJump:
    case OpShape::kNanExit: break;
    default:  // one operand, in a
      right_ = r[ins.a];
      rightOrigin_ = Operand(ins.a, false, r);
      break;
  }
  OpShape shape = GetOpInfo(ins.op).shape;
  if (shape == OpShape::kCompare || ins.op == OpCode::kJumpIfFalse) {
    bool leftNaN = shape == OpShape::kCompare && left_ != left_;
    nanConditionOrigin_ = leftNaN ? leftOrigin_ : rightOrigin_;
  }
}

void Tracer::After(const Instruction& ins, const double* r) {
  switch (GetOpInfo(ins.op).shape) {
    case OpShape::kMove:
    case OpShape::kSelect: origin_[ins.d] = rightOrigin_; return;
    case OpShape::kNanExit: origin_[ins.d] = nanConditionOrigin_; return;
    case OpShape::kBranch:  // and/or set d to 0, 1 or NaN when they jump (else kBool will)
      if (ins.op != OpCode::kJumpIfFalse) origin_[ins.d] = right_ != right_ ? rightOrigin_ : -1;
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

void Tracer::Finish(double result, NonFiniteOrigin* out) const {
  *out = NonFiniteOrigin{};
  if (std::isfinite(result)) return;
  if (rightOrigin_ < 0) {  // not expected; point at the return rather than nowhere
    out->instruction = pc_;
    out->value = result;
    return;
  }
  *out = records_[static_cast<std::size_t>(rightOrigin_)];  // rightOrigin_: the return's operand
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
  static_assert(kOpCount == 39, "ORDER OP: the switch below handles every opcode");
  for (const Instruction* ip = code;;) {
    const Instruction& ins = *ip++;
    if constexpr (kTraced) tracer->Before(static_cast<int>(ip - 1 - code), ins, r);
    const double a = r[ins.a];  // every instruction's a names a register (0 when unused)
    auto unless = [&](bool holds) { return Branch(holds, ops::Unordered(a, r[ins.b]), ip, code + ins.d); };
    switch (ins.op) {  // ORDER OP
      case OpCode::kMove: r[ins.d] = a; break;
      case OpCode::kSum: r[ins.d] = SumOf(r + ins.a); break;
      case OpCode::kMean: r[ins.d] = SumOf(r + ins.a) / kArrayLength; break;
      case OpCode::kMinOf: r[ins.d] = Reduce<ops::Min>(r + ins.a); break;
      case OpCode::kMaxOf: r[ins.d] = Reduce<ops::Max>(r + ins.a); break;
      case OpCode::kIndex: r[ins.d] = LoadIndexed(r + ins.b, a); break;
      case OpCode::kNeg: r[ins.d] = -a; break;
      case OpCode::kNot: r[ins.d] = Pick(a == a, a == 0 ? 1.0 : 0.0, a); break;
      case OpCode::kBool: r[ins.d] = Truth(a); break;
      case OpCode::kAbs: r[ins.d] = std::fabs(a); break;
      case OpCode::kSqrt: r[ins.d] = std::sqrt(a); break;
      case OpCode::kExp: r[ins.d] = base::Exp(a); break;
      case OpCode::kLog: r[ins.d] = base::Log(a); break;
      case OpCode::kAdd: r[ins.d] = a + r[ins.b]; break;
      case OpCode::kSub: r[ins.d] = a - r[ins.b]; break;
      case OpCode::kMul: r[ins.d] = a * r[ins.b]; break;
      case OpCode::kDiv: r[ins.d] = a / r[ins.b]; break;
      case OpCode::kMod: r[ins.d] = ops::Mod(a, r[ins.b]); break;
      case OpCode::kLess: r[ins.d] = ops::Less(a, r[ins.b]); break;
      case OpCode::kLessEqual: r[ins.d] = ops::LessEqual(a, r[ins.b]); break;
      case OpCode::kGreater: r[ins.d] = ops::Less(r[ins.b], a); break;
      case OpCode::kGreaterEqual: r[ins.d] = ops::LessEqual(r[ins.b], a); break;
      case OpCode::kEqual: r[ins.d] = ops::Equal(a, r[ins.b]); break;
      case OpCode::kNotEqual: r[ins.d] = ops::NotEqual(a, r[ins.b]); break;
      case OpCode::kMin: r[ins.d] = ops::Min(a, r[ins.b]); break;
      case OpCode::kMax: r[ins.d] = ops::Max(a, r[ins.b]); break;
      case OpCode::kSelect: r[ins.d] = Pick(a == a, Pick(a != 0, r[ins.d], r[ins.b]), a); break;
      case OpCode::kJump: ip = code + ins.b; break;
      case OpCode::kJumpIfFalse: ip = Branch(a != 0 && a == a, a != a, ip, code + ins.b); break;
      case OpCode::kAndJump:
        if (a == 0 || a != a) {
          r[ins.d] = a + 0.0;  // 0 (never -0) or NaN
          ip = code + ins.b;
        }
        break;
      case OpCode::kOrJump:
        if (a != 0) {
          r[ins.d] = Truth(a);
          ip = code + ins.b;
        }
        break;
      case OpCode::kUnlessLess: ip = unless(a < r[ins.b]); break;
      case OpCode::kUnlessLessEqual: ip = unless(a <= r[ins.b]); break;
      case OpCode::kUnlessGreater: ip = unless(a > r[ins.b]); break;
      case OpCode::kUnlessGreaterEqual: ip = unless(a >= r[ins.b]); break;
      case OpCode::kUnlessEqual: ip = unless(a == r[ins.b]); break;
      case OpCode::kUnlessNotEqual: ip = unless(a < r[ins.b] || a > r[ins.b]); break;  // not `!=`: NaN != NaN
      case OpCode::kNanExit:
        r[ins.d] = ops::kNaN;
        ip = code + ins.b;
        break;
      case OpCode::kReturn:
        if constexpr (kTraced) tracer->Finish(a, origin);
        return a;
      case OpCode::kCount: break;  // not an opcode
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

}  // namespace kgp::fitness
