// Parser: tokens -> syntax tree, with every name resolved. A Pratt parser: one rule per token
// kind (prefix handler, infix handler, precedence), the grammar rule written above each
// handler in parser.cpp. Nodes live in one flat vector and a node's children always come
// before it, so later passes can walk the tree bottom-up with a plain loop.
#ifndef KGP_FITNESS_DETAIL_PARSER_H
#define KGP_FITNESS_DETAIL_PARSER_H

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/fitness/detail/bytecode.h"
#include "core/fitness/detail/reporter.h"
#include "core/fitness/detail/scanner.h"

namespace kgp::fitness {

enum class NodeKind : std::uint8_t {
  kNumber,  ///< `number`
  kInput,   ///< input `slot`
  kParam,   ///< params[slot]
  kLocal,   ///< lets[slot]
  kIndex,   ///< array starting at input `slot`, indexed by child a
  kReduce,  ///< `op` (kSum, kMean, kMinOf, kMaxOf) over the array starting at input `slot`
  kUnary,   ///< `op` applied to a
  kBinary,  ///< a `op` b
  kAnd,     ///< a and b (b only evaluated if a is true)
  kOr,      ///< a or b (b only evaluated if a is false)
  kIf,      ///< if a then b else c
};

inline constexpr int kNoNode = -1;  ///< the result of a parse that failed (already reported)

struct Node {
  NodeKind kind = NodeKind::kNumber;
  OpCode op = OpCode::kReturn;  ///< kUnary, kBinary, kReduce: the operation
  int a = kNoNode, b = kNoNode, c = kNoNode;
  int slot = 0;
  double number = 0;
  int line = 0, column = 0;  ///< where errors about this node point
};

/// A `let` or `param`.
struct Binding {
  std::string name;
  int value = kNoNode;  ///< root of its value
  int line = 0, column = 0;
  int uses = 0;  ///< references from later values and the result
};

struct Script {
  std::vector<Node> nodes;
  std::vector<Binding> params;  ///< declaration order
  std::vector<Binding> lets;    ///< declaration order, which is evaluation order
  int result = kNoNode;
};

/// Parses `tokens` (from Scan(source)) into `out`; false if any error was reported.
bool Parse(std::string_view source, const std::vector<Token>& tokens, Reporter* reporter, Script* out);

}  // namespace kgp::fitness

#endif
