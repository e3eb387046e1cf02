#include "core/gp/tree_calls.h"

#include <cstdio>

#include <algorithm>

#include "core/base/assert.h"

namespace kgp::gp {
namespace {

// Appends the subtree of `tree` rooted at `index` to *out.
void AppendSubtree(const Tree& tree, int index, Tree* out) {
  out->insert(out->end(), tree.begin() + SubtreeStart(tree, index), tree.begin() + index + 1);
}

// Work of one evaluation of function f's body, memoised in *work (−1 = not yet known).
double BodyWork(int f, const FunctionTable& functions, std::vector<double>* work) {
  double& w = (*work)[static_cast<std::size_t>(f)];
  if (w >= 0) return w;
  w = 0;
  for (const Node& n : functions[static_cast<std::size_t>(f)])
    w += n.op == Op::kCall ? BodyWork(n.value, functions, work) : 1;
  return w;
}

}  // namespace

void RecomputeLengths(Tree* tree) {
  std::vector<int> sizes;  // subtree sizes of the pending roots
  for (Node& n : *tree) {
    int size = 1;
    for (int c = 0; c < n.arity; ++c) {
      KGP_ASSERT(!sizes.empty());
      size += sizes.back();
      sizes.pop_back();
    }
    n.length = static_cast<std::uint16_t>(size - 1);
    sizes.push_back(size);
  }
}

std::vector<int> ChildIndices(const Tree& tree, int index) {
  const Node& n = tree[static_cast<std::size_t>(index)];
  std::vector<int> children(n.arity);
  int child = index - 1;
  for (int c = n.arity - 1; c >= 0; --c) {
    children[static_cast<std::size_t>(c)] = child;
    child = SubtreeStart(tree, child) - 1;
  }
  return children;
}

bool ExpandCall(Tree* tree, int callIndex, const Tree& body, const TreeLimits& limits) {
  const Tree& host = *tree;
  KGP_ASSERT(host[static_cast<std::size_t>(callIndex)].op == Op::kCall);
  std::vector<int> args = ChildIndices(host, callIndex);
  std::size_t size = host.size() - (host[static_cast<std::size_t>(callIndex)].length + 1);
  for (const Node& n : body)
    size += n.op == Op::kArg ? host[static_cast<std::size_t>(args[static_cast<std::size_t>(n.value)])].length + 1 : 1;
  if (static_cast<int>(size) > std::min(limits.maxSize, kMaxTreeNodes)) return false;

  Tree out;
  out.reserve(size);
  out.insert(out.end(), host.begin(), host.begin() + SubtreeStart(host, callIndex));
  for (const Node& n : body) {
    if (n.op == Op::kArg) AppendSubtree(host, args[static_cast<std::size_t>(n.value)], &out);
    else out.push_back(n);
  }
  out.insert(out.end(), host.begin() + callIndex + 1, host.end());
  RecomputeLengths(&out);
  if (TreeDepth(out) > std::min(limits.maxDepth, kMaxTreeDepth)) return false;
  *tree = std::move(out);
  return true;
}

bool InlineFunction(Tree* tree, int function, const Tree& body, const TreeLimits& limits) {
  KGP_ASSERT(!Calls(body, function));  // no recursion
  Tree work = *tree;
  // An expansion may copy further calls (from the arguments) anywhere after the call's start,
  // so search again after each one.
  for (;;) {
    auto last = std::find_if(work.rbegin(), work.rend(),
                             [function](const Node& n) { return n.op == Op::kCall && n.value == function; });
    if (last == work.rend()) break;
    if (!ExpandCall(&work, static_cast<int>(work.rend() - last) - 1, body, limits)) return false;
  }
  *tree = std::move(work);
  return true;
}

void RenumberCalls(Tree* tree, const std::vector<int>& newIndex) {
  for (Node& n : *tree) {
    if (n.op != Op::kCall) continue;
    int to = newIndex[static_cast<std::size_t>(n.value)];
    KGP_ASSERT(to >= 0);
    n.value = to;
  }
}

bool Calls(const Tree& tree, int function) {
  return std::any_of(tree.begin(), tree.end(),
                     [function](const Node& n) { return n.op == Op::kCall && n.value == function; });
}

void MarkReachable(const Tree& tree, const FunctionTable& functions, std::vector<bool>* reached) {
  for (const Node& n : tree) {
    if (n.op != Op::kCall || (*reached)[static_cast<std::size_t>(n.value)]) continue;
    (*reached)[static_cast<std::size_t>(n.value)] = true;
    MarkReachable(functions[static_cast<std::size_t>(n.value)], functions, reached);
  }
}

Complexity MeasureWithCalls(const std::vector<const Tree*>& trees, const FunctionTable& functions) {
  Complexity c;
  std::vector<bool> reached(functions.size(), false);
  std::vector<double> work(functions.size(), -1);
  for (const Tree* tree : trees) {
    c.size += static_cast<double>(tree->size());
    for (const Node& n : *tree) c.evaluational += n.op == Op::kCall ? BodyWork(n.value, functions, &work) : 1;
    MarkReachable(*tree, functions, &reached);
  }
  c.structural = c.size;
  for (std::size_t f = 0; f < functions.size(); ++f)
    if (reached[f]) c.structural += static_cast<double>(functions[f].size());
  return c;
}

std::string EvaluationalComplexityProblem(const Complexity& c) {
  if (c.evaluational <= kMaxEvaluationalComplexity) return "";
  char work[32];
  std::snprintf(work, sizeof work, "%.3g", c.evaluational);
  return std::string("one run of the program evaluates ") + work + " nodes (its EC), more than the limit of " +
         std::to_string(static_cast<long long>(kMaxEvaluationalComplexity)) +
         ": its functions call each other too often";
}

}  // namespace kgp::gp
