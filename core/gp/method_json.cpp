#include "core/gp/detail/method_json.h"

namespace kgp::gp {
namespace {

// An enum parameter by name; *value receives the index of the name.
bool ReadEnumValue(base::ObjectReader* reader, const ParamSpec& spec, double* value) {
  std::string name;
  if (!reader->Get(spec.key)) return true;
  if (!reader->String(spec.key, &name)) return false;
  std::string list;
  for (std::size_t i = 0; i < spec.nameCount; ++i) {
    if (spec.names[i] == name) {
      *value = static_cast<double>(i);
      return true;
    }
    list += (i ? ", " : "") + std::string(spec.names[i]);
  }
  reader->Error(spec.key, "unknown value '" + name + "' (expected one of: " + list + ")");
  return false;
}

}  // namespace

bool ReadWholeObject(const base::Json& json, const std::string& path,
                     const std::function<void(base::ObjectReader* reader)>& read, base::Diagnostics* errors) {
  const std::size_t before = errors->size();
  {
    base::ObjectReader reader(json, path, errors);
    if (reader.Ok()) read(&reader);
  }  // the reader reports unknown keys here
  return !base::HasErrorsSince(*errors, before);
}

bool ReadParamValue(base::ObjectReader* reader, const ParamSpec& spec, double* value) {
  switch (spec.kind) {
    case ParamKind::kInt: {
      int v = static_cast<int>(*value);
      if (!reader->Int(spec.key, &v, static_cast<int>(spec.min), static_cast<int>(spec.max))) return false;
      *value = v;
      return true;
    }
    case ParamKind::kReal: return reader->Number(spec.key, value, spec.min, spec.max);
    case ParamKind::kBool: {
      bool v = *value != 0;
      if (!reader->Bool(spec.key, &v)) return false;
      *value = v ? 1 : 0;
      return true;
    }
    case ParamKind::kEnum: return ReadEnumValue(reader, spec, value);
  }
  return false;
}

base::Json ParamValueJson(const ParamSpec& spec, double value) {
  switch (spec.kind) {
    case ParamKind::kInt: return static_cast<int>(value);
    case ParamKind::kReal: return value;
    case ParamKind::kBool: return value != 0;
    case ParamKind::kEnum: return std::string(spec.names[static_cast<std::size_t>(value)]);
  }
  return nullptr;
}

}  // namespace kgp::gp
