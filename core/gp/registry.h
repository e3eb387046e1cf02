// The GP methods by name: what an experiment file's "method" selects.
//
//   auto method = gp::CreateMethod("tree", params, "/method/params", &errors);
//   if (!method) ...                        // errors located under /method/params
//   base::Json resolved = method->Params(); // every default filled in, for the saved experiment
#ifndef KGP_GP_REGISTRY_H
#define KGP_GP_REGISTRY_H

#include <memory>
#include <string>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/gp/method.h"

namespace kgp::gp {

/// The registered method names, in registration order ("tree", "linear", ...).
std::vector<std::string> MethodNames();

/// A new method `name` configured by `params` (its parameter object, without the name; null
/// means all defaults). `jsonPath` is the JSON pointer of `params`, used to locate errors; an
/// unknown name is reported there too, with the closest registered name. Returns nullptr
/// with errors appended on failure.
std::unique_ptr<Method> CreateMethod(const std::string& name, const base::Json& params, const std::string& jsonPath,
                                     base::Diagnostics* errors);

}  // namespace kgp::gp

#endif
