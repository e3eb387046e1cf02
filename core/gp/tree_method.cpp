#include "core/gp/tree_method.h"

#include "core/base/assert.h"
#include "core/gp/detail/method_json.h"
#include "core/gp/detail/population_io.h"
#include "core/gp/tree_text.h"

namespace kgp::gp {
namespace {

constexpr TreeInit kInits[] = {TreeInit::kFull, TreeInit::kGrow, TreeInit::kRamped};
constexpr PointSelection kSelections[] = {PointSelection::kKoza, PointSelection::kUniform};

// Reads the enum-valued key `key` by name.
template <typename Enum, std::size_t N, typename NameOf>
void ReadEnum(base::ObjectReader* r, std::string_view key, const Enum (&values)[N], NameOf nameOf, Enum* out) {
  std::string name(nameOf(*out));
  const base::Json* v = r->Get(key);
  if (!v) return;
  std::string list;
  for (Enum e : values) list += (list.empty() ? "" : ", ") + std::string(nameOf(e));
  if (!r->String(key, &name)) return;
  for (Enum e : values) {
    if (nameOf(e) != name) continue;
    *out = e;
    return;
  }
  r->Error(key, "unknown value '" + name + "' (expected one of: " + list + ")");
}

}  // namespace

void ReadTreeParamKeys(base::ObjectReader* r, TreeParams* p) {
  ReadEnum(r, "init", kInits, TreeInitName, &p->init);
  r->Int("max_depth", &p->maxDepth, 0, kMaxTreeDepth);
  r->Int("init_depth", &p->initDepth, 0, kMaxTreeDepth);
  r->Int("max_size", &p->maxSize, 1, kMaxTreeNodes);
  r->Number("crossover_probability", &p->crossoverProbability, 0, 1);
  ReadEnum(r, "crossover_points", kSelections, PointSelectionName, &p->crossoverPoints);
  r->Number("subtree_mutation_probability", &p->subtreeMutationProbability, 0, 1);
  r->Int("mutation_depth", &p->mutationDepth, 0, kMaxTreeDepth);
  if (p->initDepth > p->maxDepth)
    r->Error("init_depth",
             "init_depth " + std::to_string(p->initDepth) + " exceeds max_depth " + std::to_string(p->maxDepth));
  if (p->mutationDepth > p->maxDepth)
    r->Error("mutation_depth", "mutation_depth " + std::to_string(p->mutationDepth) + " exceeds max_depth " +
                                   std::to_string(p->maxDepth));
}

void WriteTreeParamKeys(const TreeParams& p, base::Json* j) {
  (*j)["init"] = std::string(TreeInitName(p.init));
  (*j)["init_depth"] = p.initDepth;
  (*j)["max_depth"] = p.maxDepth;
  (*j)["max_size"] = p.maxSize;
  (*j)["crossover_probability"] = p.crossoverProbability;
  (*j)["crossover_points"] = std::string(PointSelectionName(p.crossoverPoints));
  (*j)["subtree_mutation_probability"] = p.subtreeMutationProbability;
  (*j)["mutation_depth"] = p.mutationDepth;
}

bool ReadTreeParams(const base::Json& json, const std::string& path, TreeParams* out, base::Diagnostics* errors) {
  return ReadParamsOver(json, path, ReadTreeParamKeys, out, errors);
}

base::Json TreeParamsJson(const TreeParams& p) {
  base::Json j = base::Json::object();
  WriteTreeParamKeys(p, &j);
  return j;
}

TreeMethod::TreeMethod(const TreeParams& params) : params_(params) {
  KGP_ASSERT(params.initDepth <= params.maxDepth && params.mutationDepth <= params.maxDepth);
  KGP_ASSERT(params.maxSize >= 1 && params.maxSize <= kMaxTreeNodes && params.maxDepth <= kMaxTreeDepth);
}

void TreeMethod::Initialize(base::Rng& rng, int size) {
  KGP_ASSERT(size >= 0);
  population_.clear();
  population_.reserve(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i)
    population_.push_back(RandomProgram(rng, params_.init, params_.initDepth, params_.Limits()));
}

ProgramOutputs TreeMethod::Run(int index, const ProgramInputs& in) { return EvaluateProgram(Individual(index), in); }

void TreeMethod::Breed(base::Rng& rng, int winnerA, int winnerB, int loserA, int loserB, const BreedingContext&) {
  TreeProgram a = Individual(winnerA);
  TreeProgram b = Individual(winnerB);
  TreeLimits limits = params_.Limits();
  if (base::Bernoulli(rng, params_.crossoverProbability))
    CrossoverPrograms(rng, &a, &b, limits, params_.crossoverPoints);
  if (params_.subtreeMutationProbability > 0) {
    for (TreeProgram* child : {&a, &b})
      if (base::Bernoulli(rng, params_.subtreeMutationProbability))
        MutateProgram(rng, child, params_.mutationDepth, limits, params_.crossoverPoints);
  }
  population_[static_cast<std::size_t>(loserA)] = std::move(a);
  population_[static_cast<std::size_t>(loserB)] = std::move(b);
}

Complexity TreeMethod::Measure(int index) const {
  double size = ProgramSize(Individual(index));
  return {size, size, size};
}

std::string TreeMethod::ProgramText(int index) const { return FormatTreeProgram(Individual(index)); }

bool TreeMethod::SetProgramText(int index, const std::string& text, base::Diagnostics* errors) {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  return ParseTreeProgram(text, params_.Limits(), &population_[static_cast<std::size_t>(index)], errors);
}

base::Json TreeMethod::Save() const {
  std::vector<std::string> texts;
  for (const TreeProgram& p : population_) texts.push_back(FormatTreeProgram(p));
  return PopulationJson(Name(), texts);
}

bool TreeMethod::Load(const base::Json& json, base::Diagnostics* errors) {
  auto parse = [&](const std::string& text, TreeProgram* out, base::Diagnostics* textErrors) {
    return ParseTreeProgram(text, params_.Limits(), out, textErrors);
  };
  return LoadPopulation(json, Name(), parse, &population_, errors);
}

const TreeProgram& TreeMethod::Individual(int index) const {
  KGP_ASSERT(index >= 0 && index < PopulationSize());
  return population_[static_cast<std::size_t>(index)];
}

std::unique_ptr<Method> CreateTreeMethod(const base::Json& params, const std::string& path, base::Diagnostics* errors) {
  TreeParams p;
  if (!ReadTreeParams(params, path, &p, errors)) return nullptr;
  return std::make_unique<TreeMethod>(p);
}

}  // namespace kgp::gp
