// libFuzzer target over program text, as controller files hold it and the viewer's program
// editor sets it (gp::Method::SetProgramText): the first byte picks the method (tree, linear,
// adf, ma, arl: its value modulo 5), the rest is the text, given to individual 0 of a method
// with default parameters. Besides crashes, hangs and sanitizer reports it catches broken
// invariants (each traps):
//   - a rejected text says where and why and leaves the individual as it was;
//   - an accepted program prints (ProgramText) a text that parses to a program printing the
//     same and computing the same, and the population saves and loads (Save, Load) unchanged;
//   - it runs deterministically, and bred (Breed, EndGeneration) it gives children whose text
//     parses again.
// Built by the optional program_fuzz target (clang, -DKGP_BUILD_FUZZERS=ON); the normal build
// replays the seed corpus through the same function (program_fuzz_replay, a ctest test).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/exp/evolution.h"
#include "core/gp/registry.h"
#include "tests/fuzz/fuzz_common.h"

namespace {

using kgp::base::Diagnostics;
using kgp::fuzz::Require;
using kgp::gp::Method;

constexpr int kPopulation = 4;
constexpr int kBreedings = 3;

std::unique_ptr<Method> NewMethod(const std::string& name) {
  Diagnostics ds;
  std::unique_ptr<Method> method = kgp::gp::CreateMethod(name, nullptr, "/method", &ds);
  Require(method != nullptr);
  kgp::base::Rng rng(3);
  method->Initialize(rng, kPopulation);
  return method;
}

// Individual `index`'s outputs on every sample reading (each computed twice: they must agree).
std::vector<std::int32_t> Outputs(Method& method, int index) {
  std::vector<std::int32_t> out;
  for (int which = 0; which < kgp::fuzz::kSampleCount; ++which) {
    const kgp::gp::ProgramInputs in = kgp::exp::ProgramInputsFor(kgp::fuzz::SampleReadings(which));
    method.ResetState(index);
    const kgp::gp::ProgramOutputs a = method.Run(index, in);
    method.ResetState(index);
    const kgp::gp::ProgramOutputs b = method.Run(index, in);
    Require(a.m1 == b.m1 && a.m2 == b.m2);
    out.push_back(a.m1);
    out.push_back(a.m2);
  }
  return out;
}

void CheckMeasure(const Method& method, int index) {
  const kgp::gp::Complexity c = method.Measure(index);
  Require(std::isfinite(c.size) && std::isfinite(c.structural) && std::isfinite(c.evaluational));
  Require(c.size >= 0 && c.structural >= c.size && c.evaluational >= c.size);
}

// Individual `index`'s text parses, in a fresh method, to a program printing and computing the same.
void CheckReparses(const std::string& name, Method& method, int index) {
  const std::string text = method.ProgramText(index);
  std::unique_ptr<Method> fresh = NewMethod(name);
  Diagnostics ds;
  Require(fresh->SetProgramText(0, text, &ds));
  Require(fresh->ProgramText(0) == text);
  Require(Outputs(*fresh, 0) == Outputs(method, index));
  CheckMeasure(method, index);
}

void CheckSaved(const std::string& name, const Method& method) {
  std::unique_ptr<Method> fresh = NewMethod(name);
  Diagnostics ds;
  Require(fresh->Load(method.Save(), &ds));
  Require(fresh->Save() == method.Save());
}

void CheckBred(const std::string& name, Method& method) {
  kgp::base::Rng rng(11);
  std::vector<int> replaced;
  for (int i = 0; i < kBreedings; ++i) {
    method.Breed(rng, 0, 1, 2, 3, {});
    method.EndGeneration(rng, {1, 2, 3, 4}, 0, &replaced);
  }
  for (int index = 0; index < kPopulation; ++index) CheckReparses(name, method, index);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::vector<std::string> names = kgp::gp::MethodNames();
  const std::string& name = names[data[0] % names.size()];
  const std::string text(kgp::fuzz::InputText(data + 1, size - 1));
  std::unique_ptr<Method> method = NewMethod(name);
  const std::string before = method->ProgramText(0);
  Diagnostics ds;
  if (!method->SetProgramText(0, text, &ds)) {
    Require(kgp::fuzz::Located(ds));
    Require(method->ProgramText(0) == before);
    return 0;
  }
  Require(method->SetProgramText(1, text, &ds));
  CheckReparses(name, *method, 0);
  CheckSaved(name, *method);
  CheckBred(name, *method);
  return 0;
}
