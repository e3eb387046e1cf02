#include "core/fitness/detail/scanner.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/base/utf8.h"

namespace kgp::fitness {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsNameStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool IsNameChar(char c) { return IsNameStart(c) || IsDigit(c); }

struct Keyword {
  const char* text;
  TokenKind kind;
};
const Keyword kKeywords[] = {
    {"and", TokenKind::kAnd},   {"or", TokenKind::kOr},     {"not", TokenKind::kNot}, {"if", TokenKind::kIf},
    {"then", TokenKind::kThen}, {"else", TokenKind::kElse}, {"let", TokenKind::kLet}, {"param", TokenKind::kParam},
};

class Scanner {
 public:
  Scanner(std::string_view source, Reporter* reporter) : source_(source), reporter_(reporter) {}

  std::vector<Token> Run() {
    while (!reporter_->Full()) {
      SkipSpaceAndComments();
      if (AtEnd()) break;
      ScanToken();
    }
    Token end;
    end.kind = TokenKind::kEnd;
    if (!tokens_.empty()) {
      const Token& last = tokens_.back();
      end.offset = last.offset + last.length;
      end.line = last.line;
      end.column = last.column + static_cast<int>(last.length);
    }
    tokens_.push_back(end);
    return std::move(tokens_);
  }

 private:
  bool AtEnd() const { return pos_ >= source_.size(); }
  char Peek(std::size_t ahead = 0) const { return pos_ + ahead < source_.size() ? source_[pos_ + ahead] : '\0'; }
  int Column(std::size_t offset) const { return static_cast<int>(offset - lineStart_) + 1; }

  void SkipSpaceAndComments() {
    while (!AtEnd()) {
      char c = Peek();
      if (c == '\n') {
        ++line_;
        lineStart_ = ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++pos_;
      } else if (c == '#') {
        SkipComment();
      } else {
        return;
      }
    }
  }

  // Comments may hold any text, but it must be UTF-8: the script is written into JSON files
  // (a run's experiment.json), which cannot hold other bytes.
  void SkipComment() {
    std::size_t start = pos_;
    while (!AtEnd() && Peek() != '\n') ++pos_;
    std::size_t bad = base::FindNonUtf8(source_.substr(start, pos_ - start));
    if (bad != std::string_view::npos)
      ErrorAt(start + bad, base::NonUtf8Byte(static_cast<unsigned char>(source_[start + bad])) + " in a comment");
  }

  void Add(TokenKind kind, std::size_t start, double number = 0) {
    Token t;
    t.kind = kind;
    t.line = line_;
    t.column = Column(start);
    t.offset = static_cast<std::uint32_t>(start);
    t.length = static_cast<std::uint32_t>(pos_ - start);
    t.number = number;
    tokens_.push_back(t);
  }

  void ErrorAt(std::size_t offset, std::string message) { reporter_->Error(line_, Column(offset), std::move(message)); }

  void ScanToken() {
    std::size_t start = pos_;
    char c = Peek();
    if (IsDigit(c) || (c == '.' && IsDigit(Peek(1)))) return ScanNumber();
    if (IsNameStart(c)) return ScanName();
    ++pos_;
    switch (c) {
      case '+': return Add(TokenKind::kPlus, start);
      case '-': return Add(TokenKind::kMinus, start);
      case '*': return Add(TokenKind::kStar, start);
      case '/': return Add(TokenKind::kSlash, start);
      case '%': return Add(TokenKind::kPercent, start);
      case '(': return Add(TokenKind::kLeftParen, start);
      case ')': return Add(TokenKind::kRightParen, start);
      case '[': return Add(TokenKind::kLeftBracket, start);
      case ']': return Add(TokenKind::kRightBracket, start);
      case ',': return Add(TokenKind::kComma, start);
      case ';': return Add(TokenKind::kSemicolon, start);
      case '<': return Add(Match('=') ? TokenKind::kLessEqual : TokenKind::kLess, start);
      case '>': return Add(Match('=') ? TokenKind::kGreaterEqual : TokenKind::kGreater, start);
      case '=': return Add(Match('=') ? TokenKind::kEqualEqual : TokenKind::kAssign, start);
      default: return ScanMistake(c, start);
    }
  }

  bool Match(char expected) {
    if (Peek() != expected) return false;
    ++pos_;
    return true;
  }

  // Characters that are not part of the language. Where the intent is clear the intended
  // token is emitted too, so the parser carries on as if it had been written.
  void ScanMistake(char c, std::size_t start) {
    if (c == '!') {
      if (Match('=')) return Add(TokenKind::kNotEqual, start);
      ErrorAt(start, "'!' is not an operator: write 'not x' (and '!=' for not equal)");
      return Add(TokenKind::kNot, start);
    }
    if (c == '&' || c == '|') {
      bool doubled = Match(c);
      std::string written = doubled ? std::string(2, c) : std::string(1, c);
      ErrorAt(start, "'" + written + "' is not an operator: write '" + (c == '&' ? "and" : "or") + "'");
      return Add(c == '&' ? TokenKind::kAnd : TokenKind::kOr, start);
    }
    if (c == '^') {
      ErrorAt(start, "'^' is not an operator: there is no power operator (write x * x)");
      return Add(TokenKind::kStar, start);
    }
    if (c == '?' || c == ':') {
      ErrorAt(start, std::string("'") + c + "' is not an operator: write 'if c then a else b'");
    } else if (auto byte = static_cast<unsigned char>(c); byte < 0x20 || byte >= 0x7f) {
      char text[64];
      std::snprintf(text, sizeof text, "unexpected byte 0x%02X (scripts are ASCII outside comments)", byte);
      ErrorAt(start, text);
    } else {
      ErrorAt(start, std::string("unexpected character '") + c + "'");
    }
    Add(TokenKind::kError, start);
  }

  // number := digits ("." digits?)? exponent? | "." digits exponent?
  // exponent := ("e" | "E") ("+" | "-")? digits
  void ScanNumber() {
    std::size_t start = pos_;
    while (IsDigit(Peek())) ++pos_;
    if (Peek() == '.') {
      ++pos_;
      while (IsDigit(Peek())) ++pos_;
    }
    bool badExponent = false;
    if ((Peek() == 'e' || Peek() == 'E') && !IsNameStart(Peek(1))) {  // "2ex" is a number glued to a name
      ++pos_;
      if (Peek() == '+' || Peek() == '-') ++pos_;
      badExponent = !IsDigit(Peek());
      while (IsDigit(Peek())) ++pos_;
    }
    std::size_t numberEnd = pos_;
    while (IsNameChar(Peek()) || Peek() == '.') ++pos_;
    std::string_view lexeme = source_.substr(start, pos_ - start);
    if (badExponent) {
      ErrorAt(start, "malformed number '" + std::string(lexeme) + "': the exponent needs digits");
    } else if (numberEnd != pos_) {
      ReportGluedNumber(start, numberEnd, lexeme);
    }
    Add(TokenKind::kNumber, start, ParseValue(start, source_.substr(start, numberEnd - start)));
  }

  void ReportGluedNumber(std::size_t start, std::size_t numberEnd, std::string_view lexeme) {
    std::string_view number = source_.substr(start, numberEnd - start);
    std::string_view rest = source_.substr(numberEnd, pos_ - numberEnd);
    std::string message = "malformed number '" + std::string(lexeme) + "'";
    if (IsNameStart(rest[0]) && rest.find('.') == std::string_view::npos)
      message += " (for a product write '" + std::string(number) + " * " + std::string(rest) + "')";
    ErrorAt(start, message);
  }

  double ParseValue(std::size_t start, std::string_view digits) {
    std::string text(digits);
    double value = std::strtod(text.c_str(), nullptr);
    if (std::isinf(value)) {
      ErrorAt(start, "number '" + text + "' is too large (the largest is about 1.8e308)");
      return 0;
    }
    return value;
  }

  void ScanName() {
    std::size_t start = pos_;
    while (IsNameChar(Peek())) ++pos_;
    std::string_view text = source_.substr(start, pos_ - start);
    for (const Keyword& k : kKeywords)
      if (text == k.text) return Add(k.kind, start);
    Add(TokenKind::kName, start);
  }

  std::string_view source_;
  Reporter* reporter_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0, lineStart_ = 0;
  int line_ = 1;
};

}  // namespace

std::vector<Token> Scan(std::string_view source, Reporter* reporter) { return Scanner(source, reporter).Run(); }

const std::vector<std::string>& Keywords() {
  static const std::vector<std::string> words = [] {
    std::vector<std::string> v;
    for (const Keyword& k : kKeywords) v.push_back(k.text);
    return v;
  }();
  return words;
}

std::string DescribeToken(std::string_view source, const Token& token) {
  if (token.kind == TokenKind::kEnd) return "the end of the script";
  std::string_view text = source.substr(token.offset, token.length);
  constexpr std::size_t kShown = 24;
  if (text.size() > kShown) return "'" + std::string(text.substr(0, kShown)) + "...'";
  return "'" + std::string(text) + "'";
}

}  // namespace kgp::fitness
