// Helpers shared by the GP tests.
#ifndef KGP_TESTS_GP_GP_TEST_UTIL_H
#define KGP_TESTS_GP_GP_TEST_UTIL_H

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>

#include "core/base/diagnostic.h"
#include "core/base/hash.h"
#include "core/base/json.h"
#include "core/base/rng.h"
#include "core/gp/method.h"
#include "core/gp/registry.h"

namespace kgp::gp::testing {

/// Plausible sensor readings: IR 0..1023, light 50..500.
inline ProgramInputs RandomInputs(base::Rng& rng) {
  ProgramInputs in;
  for (int i = 0; i < 8; ++i) {
    in.s[i] = static_cast<std::int32_t>(base::UniformInt(rng, 1024));
    in.l[i] = base::UniformIntRange(rng, 50, 500);
  }
  return in;
}

/// Inputs s_i = sBase + i, l_i = lBase + i.
inline ProgramInputs CountingInputs(std::int32_t sBase, std::int32_t lBase) {
  ProgramInputs in;
  for (int i = 0; i < 8; ++i) {
    in.s[i] = sBase + i;
    in.l[i] = lBase + i;
  }
  return in;
}

/// The first diagnostic as "line:col: message" (or "path: message" without a line).
inline std::string First(const base::Diagnostics& ds) {
  if (ds.empty()) return "(no diagnostics)";
  const base::Diagnostic& d = ds[0];
  if (d.line > 0) return std::to_string(d.line) + ":" + std::to_string(d.column) + ": " + d.message;
  return d.path + ": " + d.message;
}

/// `text` parsed as JSON; REQUIREs that it parses.
/// What a parse that should fail reported: its one diagnostic, or "(parsed)" if it succeeded.
inline std::string OnlyError(bool parsed, const base::Diagnostics& ds) {
  if (parsed) return "(parsed)";
  CHECK(ds.size() == 1);
  return First(ds);
}

inline base::Json ParseJsonOrFail(const std::string& text) {
  base::Json j;
  base::Diagnostics ds;
  REQUIRE(base::ParseJson(text, &j, &ds));
  return j;
}

/// The parameters method `name` resolves `params` to (every default filled in); REQUIREs that
/// the method is created and CHECKs that the resolved parameters create a method reporting
/// them unchanged.
inline base::Json ResolvedParams(const std::string& name, const base::Json& params) {
  base::Diagnostics ds;
  std::unique_ptr<Method> m = CreateMethod(name, params, "/method", &ds);
  REQUIRE(m);
  CHECK(m->Name() == name);
  std::unique_ptr<Method> again = CreateMethod(name, m->Params(), "/method", &ds);
  REQUIRE(again);
  CHECK(again->Params() == m->Params());
  CHECK(ds.empty());
  return m->Params();
}

/// Saves `from`'s population, loads the saved JSON (through its text) into *to and CHECKs that
/// every individual and the saved JSON come back unchanged. Returns the saved JSON.
template <typename MethodType>
base::Json CheckSaveAndLoad(const MethodType& from, MethodType* to) {
  base::Json saved = from.Save();
  CHECK(saved["method"] == from.Name());
  CHECK(saved["population"].size() == static_cast<std::size_t>(from.PopulationSize()));
  base::Diagnostics ds;
  REQUIRE(to->Load(ParseJsonOrFail(base::DumpJson(saved)), &ds));
  CHECK(ds.empty());
  REQUIRE(to->PopulationSize() == from.PopulationSize());
  for (int i = 0; i < from.PopulationSize(); ++i) CHECK(to->Individual(i) == from.Individual(i));
  CHECK(to->Save() == saved);
  return saved;
}

/// A tournament's worth of indices: 4 distinct individuals of a population of `size`, drawn
/// uniformly in order.
inline void DrawFour(base::Rng& rng, int size, int out[4]) {
  for (int k = 0; k < 4; ++k) {
    bool fresh = false;
    while (!fresh) {
      out[k] = static_cast<int>(base::UniformInt(rng, static_cast<std::uint32_t>(size)));
      fresh = true;
      for (int j = 0; j < k; ++j) fresh = fresh && out[j] != out[k];
    }
  }
}

/// The obstacle-avoidance motor part, in integers: |m1| + |m2| − |m1 − m2|.
inline std::int64_t Score(ProgramOutputs o) {
  std::int64_t a = o.m1, b = o.m2;
  return std::llabs(a) + std::llabs(b) - std::llabs(a - b);
}

/// What TournamentHash hashes of each individual at the end, after its program text.
enum class HashedMeasures {
  kSize,  ///< Complexity::size
  kAll,   ///< size, structural and evaluational complexity
};

/// `tournaments` tournaments like the evolution loop's on the initialised `m`: four distinct
/// random individuals run on the same random inputs, the best two by Score (ties by draw order)
/// bred into the worst two. Hashes every output, then every final program text and measure.
inline std::string TournamentHash(Method* m, base::Rng& rng, int tournaments, HashedMeasures measures) {
  base::Hasher h;
  const int size = m->PopulationSize();
  for (int t = 0; t < tournaments; ++t) {
    int idx[4];
    DrawFour(rng, size, idx);
    ProgramInputs in = RandomInputs(rng);
    std::int64_t score[4];
    for (int k = 0; k < 4; ++k) {
      ProgramOutputs o = m->Run(idx[k], in);
      h.Add(o.m1);
      h.Add(o.m2);
      score[k] = Score(o);
    }
    int order[4] = {0, 1, 2, 3};  // best first; ties by position
    for (int i = 1; i < 4; ++i)
      for (int j = i; j > 0 && score[order[j]] > score[order[j - 1]]; --j) std::swap(order[j], order[j - 1]);
    m->Breed(rng, idx[order[0]], idx[order[1]], idx[order[2]], idx[order[3]], {});
  }
  for (int i = 0; i < size; ++i) {
    h.Add(m->ProgramText(i));
    Complexity c = m->Measure(i);
    h.Add(c.size);
    if (measures == HashedMeasures::kSize) continue;
    h.Add(c.structural);
    h.Add(c.evaluational);
  }
  return h.HexDigest();
}

}  // namespace kgp::gp::testing

#endif
