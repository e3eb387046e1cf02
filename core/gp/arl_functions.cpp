// ARL's function-set machinery; the method itself is in arl_method.cpp.
#include "core/gp/detail/arl_functions.h"

#include <algorithm>
#include <limits>

#include "core/gp/detail/population_io.h"
#include "core/gp/detail/text_scanner.h"
#include "core/gp/tree_calls.h"

namespace kgp::gp {
namespace {

// Height of the subtree rooted at every node (0 for a terminal).
std::vector<int> SubtreeHeights(const Tree& tree) {
  std::vector<int> heights(tree.size()), pending;
  for (std::size_t i = 0; i < tree.size(); ++i) {
    int h = 0;
    for (int c = 0; c < tree[i].arity; ++c) {
      h = std::max(h, pending.back() + 1);
      pending.pop_back();
    }
    heights[i] = h;
    pending.push_back(h);
  }
  return heights;
}

Block Generalise(const Tree& tree, int treeIndex, int root) {
  Block b;
  b.tree = treeIndex;
  b.root = root;
  b.body.assign(tree.begin() + SubtreeStart(tree, root), tree.begin() + root + 1);
  for (Node& n : b.body) {
    if (n.arity > 0) continue;  // calls always have arguments: every leaf is a terminal
    b.args.push_back(n);
    n = Terminal(Op::kArg, static_cast<std::int32_t>(b.args.size() - 1));
  }
  return b;
}

// Index of the function with body `body`, or −1.
int FindBody(const FunctionTable& functions, const Tree& body) {
  auto it = std::find(functions.begin(), functions.end(), body);
  return it == functions.end() ? -1 : static_cast<int>(it - functions.begin());
}

// Whether `body`, with every call expanded recursively, stays within `limits` (see the
// header for why that is the rule).
bool ExpandsWithin(const Tree& body, const FunctionTable& functions, const TreeLimits& limits) {
  Tree work = body;
  for (;;) {
    auto last = std::find_if(work.rbegin(), work.rend(), [](const Node& n) { return n.op == Op::kCall; });
    if (last == work.rend()) return true;
    int index = static_cast<int>(work.rend() - last) - 1;
    const Tree& callee = functions[static_cast<std::size_t>(work[static_cast<std::size_t>(index)].value)];
    if (!ExpandCall(&work, index, callee, limits)) return false;
  }
}

// Why `body` (with `arity` parameters, calling only functions in `functions`) cannot join the
// function set, or "" if it can. `name` is how messages call it.
std::string BodyProblem(const std::string& name, const Tree& body, int arity, const FunctionTable& functions,
                        const ArlParams& params) {
  if (arity < 1 || arity > params.maxArity)
    return name + " has " + std::to_string(arity) + " parameters; ARL functions take 1 to " +
           std::to_string(params.maxArity) + " (max_arity)";
  if (body.size() == 1) return name + " is a lone parameter";
  std::vector<bool> usedArgs(static_cast<std::size_t>(arity), false);
  for (const Node& n : body)
    if (n.op == Op::kArg) usedArgs[static_cast<std::size_t>(n.value)] = true;
  for (int a = 0; a < arity; ++a)
    if (!usedArgs[static_cast<std::size_t>(a)]) return name + " does not use its parameter ARG" + std::to_string(a);
  const TreeLimits limits = params.tree.Limits();
  if (!ExpandsWithin(body, functions, limits))
    return "the body of " + name + " with every call expanded exceeds max_depth " + std::to_string(limits.maxDepth) +
           " or max_size " + std::to_string(limits.maxSize);
  return "";
}

// The distinct blocks ChooseBlocks draws from, m1's first, each in postfix order.
std::vector<Block> CandidateBlocks(const TreeProgram& program, const FunctionTable& functions,
                                   const ArlParams& params) {
  std::vector<Block> blocks;
  for (int k = 0; k < 2; ++k) {
    const Tree& tree = program.results[static_cast<std::size_t>(k)];
    std::vector<int> heights = SubtreeHeights(tree);
    for (int i = 0; i < static_cast<int>(tree.size()); ++i) {
      if (heights[static_cast<std::size_t>(i)] != params.blockHeight - 1) continue;
      Block b = Generalise(tree, k, i);
      bool seen = std::any_of(blocks.begin(), blocks.end(), [&](const Block& o) { return o.body == b.body; });
      if (seen || FindBody(functions, b.body) >= 0) continue;
      if (!BodyProblem("", b.body, static_cast<int>(b.args.size()), functions, params).empty()) continue;
      blocks.push_back(std::move(b));
    }
  }
  return blocks;
}

// `count` of `items` drawn uniformly without replacement, in the order drawn.
template <typename T>
std::vector<T> DrawWithoutReplacement(base::Rng& rng, std::vector<T> items, int count) {
  count = std::min(count, static_cast<int>(items.size()));
  for (int k = 0; k < count; ++k) {
    auto pick = static_cast<std::size_t>(k) + base::UniformInt(rng, static_cast<std::uint32_t>(items.size()) - k);
    std::swap(items[static_cast<std::size_t>(k)], items[pick]);
  }
  items.resize(static_cast<std::size_t>(count));
  return items;
}

// The id a name of the form F<id> asks for, or −1.
int IdFromName(const std::string& name) {
  std::int32_t id = -1;
  return IndexedName(name, "F", std::numeric_limits<std::int32_t>::max(), &id) ? id : -1;
}

}  // namespace

std::string FunctionName(int id) { return "F" + std::to_string(id); }

TreeSymbols SymbolsOf(const ArlFunctionSet& set) {
  TreeSymbols symbols;
  for (const ArlFunction& f : set.info) symbols.functions.push_back({FunctionName(f.id), f.arity});
  return symbols;
}

int IdsLeft(const ArlFunctionSet& set) { return std::numeric_limits<int>::max() - set.nextId; }

std::vector<Block> ChooseBlocks(base::Rng& rng, const TreeProgram& program, const FunctionTable& functions,
                                const ArlParams& params, int count) {
  return DrawWithoutReplacement(rng, CandidateBlocks(program, functions, params), count);
}

Tree CallOf(const Block& b, int function) {
  Tree call = b.args;
  AppendFunction(&call, Op::kCall, static_cast<int>(b.args.size()), function);
  return call;
}

int MergeDefinition(const FunctionDefinition& d, const std::vector<int>& global, const ArlParams& params,
                    ArlFunctionSet* set, std::string* problem) {
  Tree body = d.body;
  RenumberCalls(&body, global);
  int existing = FindBody(set->functions, body);
  if (existing >= 0 && set->info[static_cast<std::size_t>(existing)].arity == d.arity) return existing;
  *problem = BodyProblem(d.name, body, d.arity, set->functions, params);
  if (problem->empty() && static_cast<int>(set->functions.size()) >= params.maxFunctions)
    *problem = "the function set is full (" + std::to_string(params.maxFunctions) + " functions, max_functions)";
  if (!problem->empty()) return -1;
  int id = IdFromName(d.name);
  bool taken = std::any_of(set->info.begin(), set->info.end(), [id](const ArlFunction& f) { return f.id == id; });
  if ((id < 0 || taken) && IdsLeft(*set) == 0) {
    *problem = "no function id is left for " + d.name + " (next_id is at its limit)";
    return -1;
  }
  if (id < 0 || taken) id = set->nextId;
  set->nextId = std::max(set->nextId, id + 1);
  set->functions.push_back(std::move(body));
  set->info.push_back({id, d.arity, params.utility, false});
  return static_cast<int>(set->functions.size()) - 1;
}

bool ReadSavedFunction(const base::Json& item, const std::string& path, const ArlParams& params, ArlFunctionSet* set,
                       base::Diagnostics* errors) {
  const std::size_t before = errors->size();
  ArlFunction info;
  std::string text;
  {
    base::ObjectReader r(item, path, errors);
    if (!r.Ok()) return false;
    for (const char* key : {"id", "arity", "body", "utility", "used"}) r.Require(key);
    r.Int("id", &info.id, 0, std::numeric_limits<int>::max() - 1);
    r.Int("arity", &info.arity, 1, params.maxArity);
    r.Int("utility", &info.utility, 1, params.utility);
    r.Bool("used", &info.used);
    r.String("body", &text);
    for (const ArlFunction& f : set->info)
      if (f.id == info.id) r.Error("id", "function id " + std::to_string(info.id) + " appears twice");
  }
  if (base::HasErrorsSince(*errors, before)) return false;
  TreeSymbols symbols = SymbolsOf(*set);
  symbols.argCount = info.arity;
  TextScanner scanner(text, false);
  Tree body;
  base::Diagnostics textErrors;
  std::string problem;
  if (ParseTree(&scanner, symbols, &body, &textErrors)) {
    if (scanner.Peek().kind != TokenKind::kEnd)
      textErrors.push_back(ErrorAt(scanner.Peek(), "expected the end of the body, found " + Describe(scanner.Peek())));
    else if (!(problem = ValidateTree(body, params.tree.Limits(), symbols)).empty())
      problem = "the body has " + problem;
    else
      problem = BodyProblem(FunctionName(info.id), body, info.arity, set->functions, params);
  }
  if (!problem.empty()) errors->push_back(base::PathError(base::JoinPath(path, "body"), problem));
  base::AddressTextErrors(textErrors, base::JoinPath(path, "body"), errors);
  if (base::HasErrorsSince(*errors, before)) return false;
  set->functions.push_back(std::move(body));
  set->info.push_back(info);
  return true;
}

}  // namespace kgp::gp
