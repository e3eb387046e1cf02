// libFuzzer target over the fitness language: compile any bytes, then evaluate, explain and
// disassemble what compiles. Besides crashes, hangs and sanitizer reports it catches broken
// invariants (each traps):
//   - a failed compile always says why (an error diagnostic);
//   - the optimisations change no result: the program compiled without constant folding and
//     without selects agrees bit for bit;
//   - the tracing VM (ExplainNonFinite) agrees with the fast one about finiteness;
//   - evaluation is deterministic.
// Built by the optional fitness_fuzz target (clang, -DKGP_BUILD_FUZZERS=ON); the normal build
// replays the seed corpus through the same function (fitness_fuzz_replay, a ctest test).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <string_view>

#include "core/fitness/detail/compiler.h"
#include "core/fitness/fitness.h"
#include "tests/fuzz/fuzz_common.h"

namespace {

using kgp::fitness::FitnessInputs;
using kgp::fitness::Program;
using kgp::fuzz::Require;

bool Same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

FitnessInputs Sample(int which) {
  FitnessInputs in;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const double fill[] = {0, 1023, -1, 0.5, 7, 1e308, nan, inf};
  double v = fill[which];
  in.m1 = which == 3 ? -10 : v;
  in.m2 = which == 3 ? 10 : -v;
  for (int i = 0; i < 8; ++i) {
    in.s[i] = which == 4 ? i : v;
    in.l[i] = which == 4 ? 500 - 50 * i : v;
  }
  in.collided = which % 2;
  in.speed = in.x = in.y = in.heading = v;
  return in;
}

void Exercise(const Program& program, const Program& plain) {
  kgp::fitness::NonFiniteReport report;
  for (int which = 0; which < 8; ++which) {
    FitnessInputs in = Sample(which);
    double value = program.Evaluate(in);
    Require(Same(value, program.Evaluate(in)));
    Require(Same(value, plain.Evaluate(in)));
    Require(program.ExplainNonFinite(in).message.empty() == std::isfinite(value));
    double fitness = kgp::fitness::EvaluateFitness(program, in, &report);
    Require(std::isfinite(fitness));
  }
  Require(!program.Disassemble().empty());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view source(reinterpret_cast<const char*>(data), size);
  Program program, plain;
  kgp::base::Diagnostics diags, plainDiags;
  bool ok = kgp::fitness::Compile(source, {}, &program, &diags);
  kgp::fitness::CompileOptions none;
  none.foldConstants = none.selects = false;
  bool plainOk = kgp::fitness::CompileSource(source, {}, none, &plain, &plainDiags);
  Require(ok == plainOk);
  Require(ok != kgp::base::HasErrors(diags));
  if (!ok) return 0;
  Exercise(program, plain);
  // Params changed at run time, and the same through compile-time overrides.
  std::map<std::string, double> overrides;
  for (const kgp::fitness::ParamInfo& p : program.Params()) {
    double value = p.defaultValue * -3 + 0.25;
    Require(program.SetParam(p.name, value) == std::isfinite(value));
    Require(plain.SetParam(p.name, value) == std::isfinite(value));
    if (std::isfinite(value)) overrides[p.name] = value;
  }
  Exercise(program, plain);
  Program overridden;
  kgp::base::Diagnostics more;
  Require(kgp::fitness::Compile(source, overrides, &overridden, &more));
  Exercise(overridden, plain);
  return 0;
}
