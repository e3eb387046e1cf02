// ARL's function-set machinery (gp/arl_method.h): building blocks found in an individual and
// generalised into function bodies, the rules a body meets to join the global set, and the two
// other ways functions enter a set: program text and saved state.
//
// Every function of a set uses each of its parameters, is more than a lone parameter and,
// with every call expanded, stays within the result-tree limits (max_depth, max_size).
// Expanding a call therefore never makes a tree smaller or shallower, and a body whose full
// expansion fits stays within the limits whichever of its calls are inlined: a removed
// function can always be inlined into the later functions that call it.
#ifndef KGP_GP_DETAIL_ARL_FUNCTIONS_H
#define KGP_GP_DETAIL_ARL_FUNCTIONS_H

#include <string>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/base/rng.h"
#include "core/gp/arl_method.h"
#include "core/gp/tree.h"
#include "core/gp/tree_text.h"

namespace kgp::gp {

/// "F<id>": how function `id` is named in text.
std::string FunctionName(int id);
/// The call names (F<id>) and arities of the set's functions, in the set's order.
TreeSymbols SymbolsOf(const ArlFunctionSet& set);
/// How many more functions the set can number (ids stay below INT_MAX).
int IdsLeft(const ArlFunctionSet& set);

/// A subtree of an individual generalised into a function body: the k-th terminal occurrence
/// (in postfix order) became ARGk, and `args` holds the terminals it replaced, in order.
struct Block {
  int tree = 0;  ///< result tree of the source individual
  int root = 0;  ///< the block's root index in that tree
  Tree body;
  Tree args;
};

/// Up to `count` distinct blocks of `params.blockHeight` node levels (depth blockHeight − 1)
/// of `program` whose generalisation could join `functions`, drawn uniformly without
/// replacement from m1's then m2's, each in postfix order; in the order drawn.
std::vector<Block> ChooseBlocks(base::Rng& rng, const TreeProgram& program, const FunctionTable& functions,
                                const ArlParams& params, int count);
/// The call that computes what `block` computed: its terminals, then a call of `function`.
Tree CallOf(const Block& block, int function);

/// Adds definition `d` of a program text (its calls numbered as in the text; `global` maps the
/// text's earlier definitions into *set) unless an identical body is there already. Returns
/// its index in *set, or −1 with *problem set. A new function keeps the text's F<id> name when
/// that id is free, so a program's own text reads back unchanged.
int MergeDefinition(const FunctionDefinition& d, const std::vector<int>& global, const ArlParams& params,
                    ArlFunctionSet* set, std::string* problem);

/// Appends the saved function `item` ({id, arity, body, utility, used} at JSON path `path`) to
/// *set; its body may call only the functions already there. False with located errors.
bool ReadSavedFunction(const base::Json& item, const std::string& path, const ArlParams& params, ArlFunctionSet* set,
                       base::Diagnostics* errors);

}  // namespace kgp::gp

#endif
