#include "core/gp/detail/method_json.h"

namespace kgp::gp {

bool ReadWholeObject(const base::Json& json, const std::string& path,
                     const std::function<void(base::ObjectReader* reader)>& read, base::Diagnostics* errors) {
  const std::size_t before = errors->size();
  {
    base::ObjectReader reader(json, path, errors);
    if (reader.Ok()) read(&reader);
  }  // the reader reports unknown keys here
  return !base::HasErrorsSince(*errors, before);
}

}  // namespace kgp::gp
