#include "core/gp/detail/population_io.h"

#include "core/gp/detail/method_json.h"

namespace kgp::gp {
namespace {

bool CheckMethod(base::ObjectReader* reader, std::string_view method) {
  std::string name;
  if (!reader->Require("method") || !reader->String("method", &name)) return false;
  if (name == method) return true;
  reader->Error("method", "the population is for method '" + name + "', not '" + std::string(method) + "'");
  return false;
}

// Marks `keys` as known to *reader without reading them.
void MarkKnown(base::ObjectReader* reader, const std::vector<std::string_view>& keys) {
  for (std::string_view key : keys) reader->Get(key);
}

}  // namespace

base::Json PopulationJson(std::string_view method, const std::vector<std::string>& texts) {
  base::Json j = base::Json::object();
  j["method"] = std::string(method);
  j["population"] = texts;
  return j;
}

bool ReadPopulation(base::ObjectReader* reader, std::string_view method, const ParseIndividual& parse,
                    base::Diagnostics* errors) {
  if (!reader->Ok()) return false;
  bool ok = CheckMethod(reader, method);
  if (!reader->Require("population")) return false;
  const base::Json& population = *reader->Get("population");
  std::string path = reader->PathOf("population");
  bool sized = population.is_array() && !population.empty() &&
               population.size() <= static_cast<std::size_t>(kMaxSavedPopulation);
  if (!sized) {
    reader->Error("population", "expected an array of 1 to " + std::to_string(kMaxSavedPopulation) +
                                    " program texts, found " + std::string(base::JsonTypeName(population)) +
                                    (population.is_array() ? " of " + std::to_string(population.size()) : ""));
    return false;
  }
  for (std::size_t i = 0; i < population.size(); ++i) {
    const base::Json& item = population[i];
    base::Diagnostics textErrors;
    if (!item.is_string()) {
      base::Diagnostic d;
      d.message = "expected a program text (a string), found " + std::string(base::JsonTypeName(item));
      textErrors.push_back(d);
    } else if (parse(item.get<std::string>(), &textErrors)) {
      continue;
    }
    base::AddressTextErrors(textErrors, base::JoinPath(path, i), errors);
    ok = false;
  }
  return ok;
}

bool detail::ReadSavedPopulation(const base::Json& json, std::string_view method, const ParseIndividual& parse,
                                 const SavedKeys& extra, base::Diagnostics* errors) {
  // When reading stops early, the keys not read are not also reported as unknown.
  return ReadWholeObject(json, "", [&](base::ObjectReader* reader) {
    if (extra.before && !extra.before(reader)) {
      MarkKnown(reader, {"method", "population"});
      MarkKnown(reader, extra.keys);
      return;
    }
    if (!ReadPopulation(reader, method, parse, reader->Errors())) {
      MarkKnown(reader, extra.keys);
      return;
    }
    if (extra.after) extra.after(reader, reader->Get("population")->size());
  }, errors);
}

}  // namespace kgp::gp
