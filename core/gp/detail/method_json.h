// Reading a method's JSON all or nothing: the parameters CreateMethod reads and the state
// Method::Load reads go into temporaries, which the caller commits only when nothing was wrong.
// Parameters are read and written through their tables (gp/param_table.h).
#ifndef KGP_GP_DETAIL_METHOD_JSON_H
#define KGP_GP_DETAIL_METHOD_JSON_H

#include <cstddef>
#include <functional>
#include <string>
#include <utility>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/gp/param_table.h"

namespace kgp::gp {

/// Reads the object `json` (at JSON path `path`) with `read`, called only if `json` is an
/// object, then reports the keys `read` did not ask for. Appends every diagnostic to *errors;
/// true if none of them is an error.
bool ReadWholeObject(const base::Json& json, const std::string& path,
                     const std::function<void(base::ObjectReader* reader)>& read, base::Diagnostics* errors);

/// Reads the parameter object `json` (null: nothing to read) over a copy of *out with
/// `readKeys(reader, &copy)` and commits the copy if nothing was wrong; otherwise returns false
/// and leaves *out unchanged. Every method's ReadParams is this over its own keys.
template <typename Params, typename ReadKeys>
bool ReadParamsOver(const base::Json& json, const std::string& path, ReadKeys readKeys, Params* out,
                    base::Diagnostics* errors) {
  if (json.is_null()) return true;
  Params params = *out;
  if (!ReadWholeObject(json, path, [&](base::ObjectReader* reader) { readKeys(reader, &params); }, errors))
    return false;
  *out = std::move(params);
  return true;
}

/// Reads the parameter `spec.key` through `reader` into *value (left as it is when the key is
/// absent); false with a located error when the value is not what `spec` accepts.
bool ReadParamValue(base::ObjectReader* reader, const ParamSpec& spec, double* value);
/// `value` as JSON, as ReadParamValue reads it back: an integer, a number, a boolean or a name.
base::Json ParamValueJson(const ParamSpec& spec, double value);

/// Reads the keys of `table` that the reader's object has into *params, in table order.
template <typename Params, std::size_t N>
void ReadParamTable(base::ObjectReader* reader, const ParamField<Params> (&table)[N], Params* params) {
  for (const ParamField<Params>& field : table) {
    double value = field.get(*params);
    if (ReadParamValue(reader, field.spec, &value)) field.set(params, value);
  }
}

/// The object `json` with every parameter of `table` added (its key and value in *params).
template <typename Params, std::size_t N>
base::Json ParamTableJson(const ParamField<Params> (&table)[N], const Params& params,
                          base::Json json = base::Json::object()) {
  for (const ParamField<Params>& field : table)
    json[std::string(field.spec.key)] = ParamValueJson(field.spec, field.get(params));
  return json;
}

}  // namespace kgp::gp

#endif
