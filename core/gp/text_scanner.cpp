#include "core/gp/detail/text_scanner.h"

#include "core/base/names.h"

namespace kgp::gp {
namespace {

bool IsSymbolStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsSymbolChar(char c) { return IsSymbolStart(c) || IsDigit(c); }

}  // namespace

TextScanner::TextScanner(std::string_view text, bool newlines) : text_(text), newlines_(newlines) {}

const Token& TextScanner::Peek() {
  if (!hasPeeked_) {
    peeked_ = Scan();
    hasPeeked_ = true;
  }
  return peeked_;
}

Token TextScanner::Next() {
  if (hasPeeked_) {
    hasPeeked_ = false;
    return peeked_;
  }
  return Scan();
}

void TextScanner::SkipBlanks() {
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == ';') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_, ++column_;
    } else if (c == ' ' || c == '\t' || c == '\r' || (c == '\n' && !newlines_)) {
      ++pos_;
      if (c == '\n') {
        ++line_;
        column_ = 1;
      } else {
        ++column_;
      }
    } else {
      return;
    }
  }
}

Token TextScanner::Scan() {
  SkipBlanks();
  Token t;
  t.line = line_;
  t.column = column_;
  if (pos_ >= text_.size()) return t;
  std::size_t start = pos_;
  char c = text_[pos_++];
  switch (c) {
    case '(': t.kind = TokenKind::kLeftParen; break;
    case ')': t.kind = TokenKind::kRightParen; break;
    case '=': t.kind = TokenKind::kEquals; break;
    case '+': t.kind = TokenKind::kPlus; break;
    case '-': t.kind = TokenKind::kMinus; break;
    case '*': t.kind = TokenKind::kStar; break;
    case '\n': t.kind = TokenKind::kNewline; break;
    default:
      if (IsSymbolStart(c)) {
        t.kind = TokenKind::kSymbol;
        while (pos_ < text_.size() && IsSymbolChar(text_[pos_])) ++pos_;
      } else if (IsDigit(c)) {
        t.kind = TokenKind::kNumber;
        while (pos_ < text_.size() && IsSymbolChar(text_[pos_])) ++pos_;  // "12ab" is one bad number
      } else {
        t.kind = TokenKind::kError;
      }
  }
  t.text = text_.substr(start, pos_ - start);
  if (c == '\n') {
    ++line_;
    column_ = 1;
  } else {
    column_ += static_cast<int>(pos_ - start);
  }
  return t;
}

std::string Describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::kEnd: return "the end of the text";
    case TokenKind::kNewline: return "the end of the line";
    default: return "'" + std::string(token.text) + "'";
  }
}

base::Diagnostic ErrorAt(const Token& token, std::string message) {
  base::Diagnostic d;
  d.line = token.line;
  d.column = token.column;
  d.message = std::move(message);
  return d;
}

bool NumberValue(const Token& token, std::int32_t max, std::int32_t* out) {
  if (token.text.empty()) return false;
  std::int64_t v = 0;
  for (char c : token.text) {
    if (!IsDigit(c) || v > max) return false;
    v = v * 10 + (c - '0');
  }
  if (v > max) return false;
  *out = static_cast<std::int32_t>(v);
  return true;
}

bool IndexedName(std::string_view text, std::string_view prefix, int count, std::int32_t* index) {
  if (text.substr(0, prefix.size()) != prefix) return false;
  std::string_view digits = text.substr(prefix.size());
  if (digits.size() > 1 && digits[0] == '0') return false;  // one spelling per index
  Token t;
  t.text = digits;
  return count > 0 && NumberValue(t, count - 1, index);
}

std::string SuggestName(std::string_view name, const std::vector<std::string>& candidates) {
  auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  for (const std::string& c : candidates) {
    if (c.size() != name.size()) continue;
    bool same = true;
    for (std::size_t i = 0; i < c.size() && same; ++i) same = lower(c[i]) == lower(name[i]);
    if (same) return c;
  }
  return base::ClosestName(name, candidates);
}

}  // namespace kgp::gp
