// Scanner: script text -> tokens. Columns count bytes; tokens end with one kEnd placed just
// after the last real token (so "expected ..." at the end points next to it, not past a
// trailing comment). Mistakes become diagnostics, and the scanner recovers by emitting the
// token the author most likely meant ('&&' -> 'and'), so one slip gives one message.
#ifndef KGP_FITNESS_DETAIL_SCANNER_H
#define KGP_FITNESS_DETAIL_SCANNER_H

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/fitness/detail/reporter.h"

namespace kgp::fitness {

// ORDER TOKEN: the parser's rule table (parser.cpp) is indexed by these.
enum class TokenKind : std::uint8_t {
  kNumber,
  kName,
  kPlus,
  kMinus,
  kStar,
  kSlash,
  kPercent,
  kLess,
  kLessEqual,
  kGreater,
  kGreaterEqual,
  kEqualEqual,
  kNotEqual,
  kAssign,  // '=' (only in let and param)
  kLeftParen,
  kRightParen,
  kLeftBracket,
  kRightBracket,
  kComma,
  kSemicolon,
  kAnd,
  kOr,
  kNot,
  kIf,
  kThen,
  kElse,
  kLet,
  kParam,
  kError,  // a character already reported; the parser stays silent about it
  kEnd,
  kCount,  // not a token: the number of token kinds
};
inline constexpr int kTokenKindCount = static_cast<int>(TokenKind::kCount);

struct Token {
  TokenKind kind = TokenKind::kEnd;
  int line = 1, column = 1;
  std::uint32_t offset = 0, length = 0;  ///< bytes in the source
  double number = 0;                     ///< a kNumber's value
};

/// Tokens of `source`, ending with kEnd; problems go to `reporter`.
std::vector<Token> Scan(std::string_view source, Reporter* reporter);

/// The reserved words: and or not if then else let param.
const std::vector<std::string>& Keywords();

/// How messages name a token: "')'", "'let'", "'3.5'", "the end of the script".
std::string DescribeToken(std::string_view source, const Token& token);

}  // namespace kgp::fitness

#endif
