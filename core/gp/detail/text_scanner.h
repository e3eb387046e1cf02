// The scanner shared by the program-text parsers (tree S-expressions, linear instructions).
//
// Tokens: ( ) = + - * , symbols [A-Za-z_][A-Za-z0-9_]*, unsigned decimal numbers, and (when
// asked for) line ends. Spaces, tabs, carriage returns and comments from ';' to the end of
// the line are skipped. Positions are 1-based line and byte column.
#ifndef KGP_GP_DETAIL_TEXT_SCANNER_H
#define KGP_GP_DETAIL_TEXT_SCANNER_H

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/diagnostic.h"

namespace kgp::gp {

enum class TokenKind {
  kLeftParen, kRightParen, kEquals, kPlus, kMinus, kStar, kSymbol, kNumber, kNewline, kEnd, kError
};

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string_view text;  ///< the token's characters (empty for kEnd)
  int line = 1, column = 1;
};

class TextScanner {
 public:
  /// Scans `text` (which must outlive the scanner); newlines are tokens when `newlines`.
  TextScanner(std::string_view text, bool newlines);
  /// The next token (kEnd forever after the end; kError for a character no token starts with).
  Token Next();
  /// The next token without consuming it.
  const Token& Peek();

 private:
  Token Scan();
  void SkipBlanks();

  std::string_view text_;
  bool newlines_;
  std::size_t pos_ = 0;
  int line_ = 1, column_ = 1;
  Token peeked_;
  bool hasPeeked_ = false;
};

/// How a token is quoted in messages: "'Add'", "')'", "the end of the line", "the end of the text".
std::string Describe(const Token& token);
/// An error diagnostic at the token's position.
base::Diagnostic ErrorAt(const Token& token, std::string message);
/// The value of a kNumber token if it is ≤ max; false when larger (or too long for int32), and
/// for an empty token text.
bool NumberValue(const Token& token, std::int32_t max, std::int32_t* out);
/// Reads a name "<prefix><digits>" ("s3", "ARG0", "F12") whose number is in [0, count), written
/// without leading zeros; false if `text` is not of that form.
bool IndexedName(std::string_view text, std::string_view prefix, int count, std::int32_t* index);
/// `name` if it matches a candidate ignoring case, else the closest by edit distance, else "".
std::string SuggestName(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace kgp::gp

#endif
