#include "core/gp/tree_method.h"

#include "core/base/assert.h"
#include "core/gp/detail/method_json.h"
#include "core/gp/tree_text.h"

namespace kgp::gp {

void ReadTreeParamKeys(base::ObjectReader* r, TreeParams* p) {
  ReadParamTable(r, kTreeParamTable, p);
  if (p->initDepth > p->maxDepth)
    r->Error("init_depth",
             "init_depth " + std::to_string(p->initDepth) + " exceeds max_depth " + std::to_string(p->maxDepth));
  if (p->mutationDepth > p->maxDepth)
    r->Error("mutation_depth", "mutation_depth " + std::to_string(p->mutationDepth) + " exceeds max_depth " +
                                   std::to_string(p->maxDepth));
}

bool ReadParams(const base::Json& json, const std::string& path, TreeParams* out, base::Diagnostics* errors) {
  return ReadParamsOver(json, path, ReadTreeParamKeys, out, errors);
}

base::Json ParamsJson(const TreeParams& params) { return ParamTableJson(kTreeParamTable, params); }

void VaryTreePrograms(base::Rng& rng, TreeProgram* a, TreeProgram* b, const TreeParams& params,
                      const TreeAlphabet& alphabet) {
  const TreeLimits limits = params.Limits();
  if (base::Bernoulli(rng, params.crossoverProbability)) CrossoverPrograms(rng, a, b, limits, params.crossoverPoints);
  if (params.subtreeMutationProbability <= 0) return;
  for (TreeProgram* child : {a, b})
    if (base::Bernoulli(rng, params.subtreeMutationProbability))
      MutateProgram(rng, child, params.mutationDepth, limits, params.crossoverPoints, alphabet);
}

TreeMethod::TreeMethod(const TreeParams& params) : PopulationMethod("tree", params) {
  KGP_ASSERT(params.initDepth <= params.maxDepth && params.mutationDepth <= params.maxDepth);
  KGP_ASSERT(params.maxSize >= 1 && params.maxSize <= kMaxTreeNodes && params.maxDepth <= kMaxTreeDepth);
}

TreeProgram TreeMethod::RandomIndividual(base::Rng& rng) const {
  return RandomProgram(rng, params_.init, params_.initDepth, params_.Limits());
}

CompiledIndividual TreeMethod::Compile(int index) { return {{}, CompileTreeProgram(Individual(index))}; }

ProgramOutputs TreeMethod::Run(int index, const ProgramInputs& in) { return RunCompiled(index, in); }

ProgramOutputs TreeMethod::RunReference(int index, const ProgramInputs& in) {
  return EvaluateProgram(Individual(index), in);
}

void TreeMethod::Vary(base::Rng& rng, TreeProgram* a, TreeProgram* b) const { VaryTreePrograms(rng, a, b, params_); }

Complexity TreeMethod::Measure(int index) const {
  double size = ProgramSize(Individual(index));
  return {size, size, size};
}

std::string TreeMethod::ProgramText(int index) const { return FormatTreeProgram(Individual(index)); }

bool TreeMethod::Parse(const std::string& text, TreeProgram* out, base::Diagnostics* errors) const {
  return ParseTreeProgram(text, params_.Limits(), out, errors);
}

}  // namespace kgp::gp
