// Reading a method's JSON all or nothing: the parameters CreateMethod reads and the state
// Method::Load reads go into temporaries, which the caller commits only when nothing was wrong.
#ifndef KGP_GP_DETAIL_METHOD_JSON_H
#define KGP_GP_DETAIL_METHOD_JSON_H

#include <functional>
#include <string>
#include <utility>

#include "core/base/diagnostic.h"
#include "core/base/json.h"

namespace kgp::gp {

/// Reads the object `json` (at JSON path `path`) with `read`, called only if `json` is an
/// object, then reports the keys `read` did not ask for. Appends every diagnostic to *errors;
/// true if none of them is an error.
bool ReadWholeObject(const base::Json& json, const std::string& path,
                     const std::function<void(base::ObjectReader* reader)>& read, base::Diagnostics* errors);

/// Reads the parameter object `json` (null: nothing to read) over a copy of *out with
/// `readKeys(reader, &copy)` and commits the copy if nothing was wrong; otherwise returns false
/// and leaves *out unchanged. Every method's Read...Params is this over its own keys.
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

}  // namespace kgp::gp

#endif
