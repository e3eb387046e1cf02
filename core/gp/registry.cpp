#include "core/gp/registry.h"

#include <cstdio>

#include "core/gp/adf_method.h"
#include "core/gp/arl_method.h"
#include "core/gp/detail/text_scanner.h"
#include "core/gp/linear_method.h"
#include "core/gp/ma_method.h"
#include "core/gp/tree_method.h"

namespace kgp::gp {
namespace {

constexpr Rating kPoor = Rating::kPoor, kAverage = Rating::kAverage, kExcellent = Rating::kExcellent;

// The specs of one or more parameter tables, in order.
template <typename... Tables>
std::vector<ParamSpec> SpecsOf(const Tables&... tables) {
  std::vector<ParamSpec> specs;
  auto add = [&](const auto& table) {
    for (const auto& field : table) specs.push_back(field.spec);
  };
  (add(tables), ...);
  return specs;
}

// The hierarchical methods read the tree method's keys first, then their own.
std::vector<ParamSpec> TreeSpecs() { return SpecsOf(kTreeParamTable); }
std::vector<ParamSpec> LinearSpecs() { return SpecsOf(kLinearParamTable); }
std::vector<ParamSpec> AdfSpecs() { return SpecsOf(kTreeParamTable, kAdfParamTable); }
std::vector<ParamSpec> MaSpecs() { return SpecsOf(kTreeParamTable, kMaParamTable); }
std::vector<ParamSpec> ArlSpecs() { return SpecsOf(kTreeParamTable, kArlParamTable); }

std::string Range(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

const std::vector<MethodInfo>& Methods() {
  // In the paper's order. The paper's Table 3.3 columns: entropy stability, size stability,
  // behavioural performance.
  static const std::vector<MethodInfo> kMethods = {
      {"tree", "tree GP", "Koza-style tree GP: two result trees, subtree crossover.", "#3b6fb6",
       CreateMethodOf<TreeMethod>, DefaultParamsJson<TreeParams>, TreeSpecs, {kAverage, kAverage, kAverage},
       "Tree GP"},
      {"linear", "linear GP", "Linear-genome GP: register programs, two-point crossover, bit-wise mutation.",
       "#e8871e", CreateMethodOf<LinearMethod>, DefaultParamsJson<LinearParams>, LinearSpecs,
       {kExcellent, kExcellent, kPoor}, "Linear GP"},
      {"adf", "ADF HGP", "Trees with automatically defined functions: function-defining and result branches.",
       "#2f9e44", CreateMethodOf<AdfMethod>, DefaultParamsJson<AdfParams>, AdfSpecs, {kPoor, kAverage, kAverage},
       "Automatically defined functions (ADF)"},
      {"ma", "MA HGP", "Module acquisition: subtrees compressed into modules the individual owns.", "#9c5fb5",
       CreateMethodOf<MaMethod>, DefaultParamsJson<MaParams>, MaSpecs, {kAverage, kPoor, kAverage},
       "Module acquisition (MA)"},
      {"arl", "ARL HGP", "Adaptive representation through learning: a shared function set grown from building blocks.",
       "#d6333b", CreateMethodOf<ArlMethod>, DefaultParamsJson<ArlParams>, ArlSpecs,
       {kExcellent, kExcellent, kExcellent}, "Adaptive representation through learning (ARL)"},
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

const ParamSpec* FindParameter(std::string_view method, std::string_view key) {
  const MethodInfo* m = FindMethod(method);
  if (!m) return nullptr;
  static const std::vector<std::vector<ParamSpec>> specs = [] {  // per method, made once
    std::vector<std::vector<ParamSpec>> all;
    for (const MethodInfo& info : Methods()) all.push_back(info.parameters());
    return all;
  }();
  for (const ParamSpec& spec : specs[static_cast<std::size_t>(MethodRank(method))])
    if (spec.key == key) return &spec;
  return nullptr;
}

std::string DescribeParameter(const ParamSpec& spec) {
  std::string accepts;
  switch (spec.kind) {
    case ParamKind::kInt: accepts = "an integer, " + Range(spec.min) + " to " + Range(spec.max); break;
    case ParamKind::kReal: accepts = "a number, " + Range(spec.min) + " to " + Range(spec.max); break;
    case ParamKind::kBool: accepts = "true or false"; break;
    case ParamKind::kEnum:
      for (std::size_t i = 0; i < spec.nameCount; ++i) accepts += (i ? " | " : "") + std::string(spec.names[i]);
      break;
  }
  std::string doc(spec.doc);
  if (!doc.empty()) doc[0] = static_cast<char>(doc[0] >= 'a' && doc[0] <= 'z' ? doc[0] - 'a' + 'A' : doc[0]);
  return doc + " (" + accepts + ").";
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
