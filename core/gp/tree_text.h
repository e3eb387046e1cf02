// Tree programs as text: S-expressions with both result trees labelled (docs/gp-methods.md).
//
//   (m1 (Add s0 (Div l3 120)))
//   (m2 (IFLTE s2 s3 (Sub s0 l1) 8192))
//
// Canonical text is one line per result tree, m1 first, single spaces, ending in a newline;
// the parser also accepts any layout, either order and ';' comments. Formatting is exact:
// ParseTreeProgram(FormatTreeProgram(p)) == p, and FormatTreeProgram of canonical text's
// parse gives the text back. Calls print as (NAME arg...) and arguments as ARG0, ARG1..., so
// methods with function definitions can put "(defun ADF0 (ARG0 ARG1) body)" forms before the
// result trees, reusing FormatTree and ParseTree with their TreeSymbols.
#ifndef KGP_GP_TREE_TEXT_H
#define KGP_GP_TREE_TEXT_H

#include <string>
#include <string_view>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/gp/detail/text_scanner.h"
#include "core/gp/tree.h"

namespace kgp::gp {

/// One tree as an expression: "s0", "120", "(Add s0 (Div l3 120))". Calls are named by
/// `symbols`.
std::string FormatTree(const Tree& tree, const TreeSymbols& symbols = {});
/// The whole program: "(m1 <tree>)\n(m2 <tree>)\n".
std::string FormatTreeProgram(const TreeProgram& program, const TreeSymbols& symbols = {});

/// A named function printed before the result trees as "(defun NAME (ARG0 ARG1) body)".
struct FunctionDefinition {
  std::string name;
  int arity = 0;  ///< the body uses ARG0..ARG<arity−1>
  Tree body;
  /// Where ParseDefinedProgram found the name (1-based; 0 when not parsed), so that methods
  /// can locate problems they find after parsing. Not part of what == compares.
  int nameLine = 0, nameColumn = 0;

  friend bool operator==(const FunctionDefinition& a, const FunctionDefinition& b) {
    return a.name == b.name && a.arity == b.arity && a.body == b.body;
  }
};

/// A program with function definitions (ADF, Module Acquisition, ARL): call node value i in a
/// body or result tree names functions[i]. A body calls only functions defined before it, so
/// definitions are never recursive.
struct DefinedProgram {
  std::vector<FunctionDefinition> functions;
  TreeProgram program;
};

/// An error at the name of parsed definition `function`.
base::Diagnostic ErrorAtName(const FunctionDefinition& function, std::string message);
/// Most "(defun ...)" forms one program text may hold: more than any method keeps (MA's
/// max_modules and ARL's max_functions are at most 256), and a bound on the parser's work.
inline constexpr int kMaxDefinitions = 256;

/// The call names and arities of `functions`, for FormatTree and ParseTree.
TreeSymbols SymbolsOf(const std::vector<FunctionDefinition>& functions);
/// One "(defun ...)" line per function, in order, then FormatTreeProgram.
std::string FormatDefinedProgram(const DefinedProgram& program);
/// Parses "(defun NAME (ARG0 ... ARGk) body)" forms, then the two result trees. A function
/// name is a symbol that is not a primitive, an input, an ARG, m1, m2, defun or an earlier
/// definition; the parameters are ARG0, ARG1, ... in order; a body may call only earlier
/// definitions. Bodies are checked against `bodyLimits`, result trees against `limits`; at most
/// kMaxDefinitions definitions. On failure returns false with one located error and leaves
/// *out unchanged.
bool ParseDefinedProgram(std::string_view text, const TreeLimits& limits, const TreeLimits& bodyLimits,
                         DefinedProgram* out, base::Diagnostics* errors);

/// Parses one expression from `scanner` into *out (replacing it).
///   expr := terminal | "(" function expr* ")"
/// Terminals: s0..s7, l0..l7, constants 0..8192, ARG0..ARG<argCount−1>; functions: the tree
/// function set and `symbols`' functions, each with its exact arity. Nesting deeper than
/// kMaxTreeDepth or more than kMaxTreeNodes nodes is an error. False with one located error.
bool ParseTree(TextScanner* scanner, const TreeSymbols& symbols, Tree* out, base::Diagnostics* errors);
/// Parses program text (both result trees, each exactly once) and checks `limits`; on failure
/// returns false with one located error and leaves *out unchanged.
bool ParseTreeProgram(std::string_view text, const TreeLimits& limits, TreeProgram* out, base::Diagnostics* errors,
                      const TreeSymbols& symbols = {});

}  // namespace kgp::gp

#endif
