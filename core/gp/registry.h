// The GP methods, one table: what an experiment file's "method" selects, and what every page,
// plot and menu says about a method. Adding a method is one row in registry.cpp.
//
//   auto method = gp::CreateMethod("tree", params, "/method/params", &errors);
//   if (!method) ...                         // errors located under /method/params
//   base::Json resolved = method->Params();  // every default filled in, for the saved experiment
//   const gp::MethodInfo* info = gp::FindMethod("adf");  // info->title == "ADF HGP"
#ifndef KGP_GP_REGISTRY_H
#define KGP_GP_REGISTRY_H

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/gp/method.h"
#include "core/gp/param_table.h"

namespace kgp::gp {

/// A rating of the paper's Table 3.3 (and of the study reports that recompute it).
enum class Rating { kUnknown, kPoor, kAverage, kExcellent, kCount };
/// The criteria of Table 3.3, in its column order.
enum class Criterion { kEntropyStability, kSizeStability, kBehaviour, kCount };
inline constexpr int kCriterionCount = static_cast<int>(Criterion::kCount);

/// Builds a method from its parameter object (see CreateMethod); nullptr with errors.
using MethodFactory = std::unique_ptr<Method> (*)(const base::Json& params, const std::string& path,
                                                  base::Diagnostics* errors);

/// One registered method.
struct MethodInfo {
  const char* name;     ///< "tree": the experiment file's method.name
  const char* title;    ///< "tree GP": what reports, plots and menus show
  const char* summary;  ///< one sentence for tooltips and help texts
  const char* colour;   ///< "#3b6fb6": the method's colour in every plot (a colour-blind-safe set)
  MethodFactory create;
  base::Json (*defaults)();                ///< every parameter at its default, as Method::Params()
  std::vector<ParamSpec> (*parameters)();  ///< every parameter key: kind, range, meaning (in table order), from
                                           ///< the parameter tables (no method is built)
  Rating paper[kCriterionCount];           ///< the paper's Table 3.3 row, by Criterion
  const char* plainName;  ///< "Automatically defined functions (ADF)": the viewer's menus and lessons
};

/// Every method, in the paper's order (tree, linear, adf, ma, arl).
const std::vector<MethodInfo>& Methods();
/// The method called `name`, or nullptr.
const MethodInfo* FindMethod(std::string_view name);
/// The position of `name` in Methods() (for ordering), or Methods().size() if unknown.
int MethodRank(std::string_view name);
/// The registered method names, in the paper's order.
std::vector<std::string> MethodNames();
/// `name`'s title ("ADF HGP"), or `name` itself for an unregistered method.
std::string MethodTitle(std::string_view name);
/// The parameter `key` of method `method`, or nullptr if either is unknown.
const ParamSpec* FindParameter(std::string_view method, std::string_view key);
/// A parameter's meaning and what it accepts, for tooltips: "depth limit of each result tree
/// (an integer, 0 to 64)".
std::string DescribeParameter(const ParamSpec& spec);

/// A new method `name` configured by `params` (its parameter object, without the name; null
/// means all defaults). `jsonPath` is the JSON pointer of `params`, used to locate errors; an
/// unknown name is reported there too, with the closest registered name. Returns nullptr
/// with errors appended on failure.
std::unique_ptr<Method> CreateMethod(const std::string& name, const base::Json& params, const std::string& jsonPath,
                                     base::Diagnostics* errors);

}  // namespace kgp::gp

#endif
