#include "core/gp/registry.h"

#include "core/gp/adf_method.h"
#include "core/gp/arl_method.h"
#include "core/gp/detail/text_scanner.h"
#include "core/gp/linear_method.h"
#include "core/gp/ma_method.h"
#include "core/gp/tree_method.h"

namespace kgp::gp {
namespace {

constexpr Rating kPoor = Rating::kPoor, kAverage = Rating::kAverage, kExcellent = Rating::kExcellent;

}  // namespace

const std::vector<MethodInfo>& Methods() {
  // In the paper's order. The paper's Table 3.3 columns: entropy stability, size stability,
  // behavioural performance.
  static const std::vector<MethodInfo> kMethods = {
      {"tree", "tree GP", "Koza-style tree GP: two result trees, subtree crossover.", "#3b6fb6",
       CreateMethodOf<TreeMethod>, DefaultParamsJson<TreeParams>, {kAverage, kAverage, kAverage}},
      {"linear", "linear GP", "Linear-genome GP: register programs, two-point crossover, bit-wise mutation.",
       "#e8871e", CreateMethodOf<LinearMethod>, DefaultParamsJson<LinearParams>, {kExcellent, kExcellent, kPoor}},
      {"adf", "ADF HGP", "Trees with automatically defined functions: function-defining and result branches.",
       "#2f9e44", CreateMethodOf<AdfMethod>, DefaultParamsJson<AdfParams>, {kPoor, kAverage, kAverage}},
      {"ma", "MA HGP", "Module acquisition: subtrees compressed into modules the individual owns.", "#9c5fb5",
       CreateMethodOf<MaMethod>, DefaultParamsJson<MaParams>, {kAverage, kPoor, kAverage}},
      {"arl", "ARL HGP", "Adaptive representation through learning: a shared function set grown from building blocks.",
       "#d6333b", CreateMethodOf<ArlMethod>, DefaultParamsJson<ArlParams>, {kExcellent, kExcellent, kExcellent}},
  };
  return kMethods;
}

const MethodInfo* FindMethod(std::string_view name) {
  for (const MethodInfo& m : Methods())
    if (name == m.name) return &m;
  return nullptr;
}

int MethodRank(std::string_view name) {
  const std::vector<MethodInfo>& methods = Methods();
  for (std::size_t i = 0; i < methods.size(); ++i)
    if (name == methods[i].name) return static_cast<int>(i);
  return static_cast<int>(methods.size());
}

std::vector<std::string> MethodNames() {
  std::vector<std::string> names;
  for (const MethodInfo& m : Methods()) names.emplace_back(m.name);
  return names;
}

std::string MethodTitle(std::string_view name) {
  const MethodInfo* m = FindMethod(name);
  return m ? m->title : std::string(name);
}

std::unique_ptr<Method> CreateMethod(const std::string& name, const base::Json& params, const std::string& jsonPath,
                                     base::Diagnostics* errors) {
  if (const MethodInfo* m = FindMethod(name)) return m->create(params, jsonPath, errors);
  std::vector<std::string> names = MethodNames();
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  std::string guess = SuggestName(name, names);
  base::Diagnostic d;
  d.path = jsonPath;
  d.message = "unknown method '" + name + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
              "; the methods are " + list;
  errors->push_back(d);
  return nullptr;
}

}  // namespace kgp::gp
