#include "core/gp/linear_text.h"

#include "core/gp/detail/text_scanner.h"

namespace kgp::gp {
namespace {

bool IsLineEnd(TokenKind k) { return k == TokenKind::kNewline || k == TokenKind::kEnd; }

int IndexOf(std::string_view name, int count, std::string_view (*nameOf)(int)) {
  for (int i = 0; i < count; ++i)
    if (nameOf(i) == name) return i;
  return -1;
}

std::vector<std::string> Names(int count, std::string_view (*nameOf)(int)) {
  std::vector<std::string> names;
  for (int i = 0; i < count; ++i) names.emplace_back(nameOf(i));
  return names;
}

std::string_view OpNameAt(int i) { return LinearOpName(static_cast<LinearOp>(i)); }

// The operator a token spells, or kCount.
LinearOp OperatorOf(const Token& t) {
  switch (t.kind) {
    case TokenKind::kPlus: return LinearOp::kAdd;
    case TokenKind::kMinus: return LinearOp::kSub;
    case TokenKind::kStar: return LinearOp::kMul;
    case TokenKind::kSymbol: {
      int i = IndexOf(t.text, kLinearOpCount, OpNameAt);
      return i < 0 ? LinearOp::kCount : static_cast<LinearOp>(i);
    }
    default: return LinearOp::kCount;
  }
}

constexpr std::string_view kRegister = "a register (s0..s7, l0..l7, a..f)";
constexpr std::string_view kOperand = "a register (s0..s7, l0..l7, a..f) or a constant 0..8191";

class LinearParser {
 public:
  LinearParser(std::string_view text, base::Diagnostics* errors) : scanner_(text, true), errors_(errors) {}

  // program := line*   line := [instruction] ("\n" | end)
  bool Parse(int maxInstructions, LinearProgram* out) {
    while (scanner_.Peek().kind != TokenKind::kEnd) {
      if (scanner_.Peek().kind == TokenKind::kNewline) {
        scanner_.Next();
        continue;
      }
      if (static_cast<int>(out->size()) == maxInstructions)
        return Fail(scanner_.Peek(), "more than " + std::to_string(maxInstructions) + " instructions (the maximum)");
      Instruction ins;
      if (!ParseInstruction(&ins)) return false;
      out->push_back(ins);
    }
    if (out->empty()) return Fail(scanner_.Peek(), "the program has no instructions");
    return true;
  }

 private:
  bool Fail(const Token& at, std::string message) {
    errors_->push_back(ErrorAt(at, std::move(message)));
    return false;
  }

  // instruction := dest "=" source op (source | constant)
  bool ParseInstruction(Instruction* ins) {
    Token dest = scanner_.Next();
    int d = dest.kind == TokenKind::kSymbol ? IndexOf(dest.text, kLinearDestCount, DestName) : -1;
    if (d < 0) {
      if (IndexOf(dest.text, kLinearSourceCount, SourceName) >= 0)
        return Fail(dest, Describe(dest) + " is an input and cannot be assigned (destinations: m1, m2, a..f)");
      return Fail(dest, "expected a destination (m1, m2, a..f), found " + Describe(dest) +
                            Hint(dest, Names(kLinearDestCount, DestName)));
    }
    Token eq = scanner_.Next();
    if (eq.kind != TokenKind::kEquals)
      return Fail(eq, "expected '=' after " + Describe(dest) + ", found " + Describe(eq));
    int source = 0;
    if (!ParseRegister(scanner_.Next(), &source)) return false;
    Token op = scanner_.Next();
    LinearOp o = OperatorOf(op);
    if (o == LinearOp::kCount)
      return Fail(op, "expected an operator (+ - * SHL SHR XOR OR AND), found " + Describe(op) +
                          Hint(op, Names(kLinearOpCount, OpNameAt)));
    ins->dest = static_cast<std::uint8_t>(d);
    ins->op = o;
    ins->source = static_cast<std::uint8_t>(source);
    if (!ParseOperand(ins)) return false;
    Token end = scanner_.Next();
    if (!IsLineEnd(end.kind))
      return Fail(end, "expected the end of the line after the instruction, found " + Describe(end));
    return true;
  }

  // `expected` names what may stand here, for the message.
  bool ParseRegister(const Token& t, int* out, std::string_view expected = kRegister) {
    *out = t.kind == TokenKind::kSymbol ? IndexOf(t.text, kLinearSourceCount, SourceName) : -1;
    if (*out >= 0) return true;
    if (t.text == "m1" || t.text == "m2") return Fail(t, Describe(t) + " is an output and cannot be read");
    return Fail(t, "expected " + std::string(expected) + ", found " + Describe(t) +
                       Hint(t, Names(kLinearSourceCount, SourceName)));
  }

  bool ParseOperand(Instruction* ins) {
    const Token& t = scanner_.Peek();
    if (t.kind != TokenKind::kNumber) {
      int r = 0;
      if (!ParseRegister(scanner_.Next(), &r, kOperand)) return false;
      ins->immediate = false;
      ins->operand = static_cast<std::uint16_t>(r);
      return true;
    }
    Token number = scanner_.Next();
    std::int32_t v = 0;
    if (!NumberValue(number, kMaxLinearConstant, &v))
      return Fail(number,
                  "expected a constant in 0.." + std::to_string(kMaxLinearConstant) + ", found " + Describe(number));
    ins->immediate = true;
    ins->operand = static_cast<std::uint16_t>(v);
    return true;
  }

  static std::string Hint(const Token& t, const std::vector<std::string>& candidates) {
    if (t.kind != TokenKind::kSymbol) return "";
    std::string guess = SuggestName(t.text, candidates);
    return guess.empty() ? "" : " (did you mean '" + guess + "'?)";
  }

  TextScanner scanner_;
  base::Diagnostics* errors_;
};

}  // namespace

std::string FormatInstruction(const Instruction& ins) {
  std::string out(DestName(ins.dest));
  out += " = ";
  out += SourceName(ins.source);
  out += ' ';
  out += LinearOpName(ins.op);
  out += ' ';
  out += ins.immediate ? std::to_string(ins.operand) : std::string(SourceName(ins.operand));
  return out;
}

std::string FormatLinearProgram(const LinearProgram& program) {
  std::string out;
  for (const Instruction& ins : program) {
    out += FormatInstruction(ins);
    out += '\n';
  }
  return out;
}

bool ParseLinearProgram(std::string_view text, int maxInstructions, LinearProgram* out, base::Diagnostics* errors) {
  LinearProgram program;
  if (!LinearParser(text, errors).Parse(maxInstructions, &program)) return false;
  *out = std::move(program);
  return true;
}

}  // namespace kgp::gp
