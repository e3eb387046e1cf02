#include "core/gp/registry.h"

#include "core/gp/adf_method.h"
#include "core/gp/arl_method.h"
#include "core/gp/linear_method.h"
#include "core/gp/ma_method.h"
#include "core/gp/detail/text_scanner.h"
#include "core/gp/tree_method.h"

namespace kgp::gp {
namespace {

using Factory = std::unique_ptr<Method> (*)(const base::Json& params, const std::string& path,
                                            base::Diagnostics* errors);

struct Entry {
  const char* name;
  Factory create;
};

// One row per method, in the paper's order.
constexpr Entry kMethods[] = {
    {"tree", CreateTreeMethod}, {"linear", CreateLinearMethod}, {"adf", CreateAdfMethod},
    {"ma", CreateMaMethod},     {"arl", CreateArlMethod},
};

}  // namespace

std::vector<std::string> MethodNames() {
  std::vector<std::string> names;
  for (const Entry& e : kMethods) names.emplace_back(e.name);
  return names;
}

std::unique_ptr<Method> CreateMethod(const std::string& name, const base::Json& params, const std::string& jsonPath,
                                     base::Diagnostics* errors) {
  for (const Entry& e : kMethods)
    if (name == e.name) return e.create(params, jsonPath, errors);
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
