#include "core/exp/controller_file.h"

#include "core/exp/evolution.h"
#include "core/gp/registry.h"

namespace kgp::exp {
namespace {

// Drives a robot with individual 0 of a one-individual population.
class ProgramController final : public sim::Controller {
 public:
  ProgramController(std::unique_ptr<gp::Method> method, int divisor, double maxCommand, std::string name)
      : method_(std::move(method)), divisor_(divisor), maxCommand_(maxCommand), name_(std::move(name)) {}

  sim::MotorCommand Step(const sim::SensorReadings& s) override {
    return exp::ScaleOutputs(method_->Run(0, exp::ProgramInputsFor(s)), divisor_, maxCommand_);
  }

  std::string Name() const override { return name_; }

 private:
  std::unique_ptr<gp::Method> method_;
  int divisor_;
  double maxCommand_;
  std::string name_;
};

}  // namespace

base::Json ControllerToJson(const ControllerDef& def) {
  return {{"kgp", kControllerKind},      {"method", def.method},         {"params", def.params},
          {"motor_divisor", def.motorDivisor}, {"program", def.program}, {"experiment", def.experiment},
          {"generation", def.generation}, {"fitness", def.fitness}};
}

bool ParseController(std::string_view text, ControllerDef* out, base::Diagnostics* errors) {
  base::Json j;
  if (!base::ParseJson(text, &j, errors)) return false;
  const std::size_t before = errors->size();
  ControllerDef def;
  {
    base::ObjectReader r(j, "", errors);
    if (!r.Ok()) return false;
    std::string kind;
    if (r.Require("kgp") && r.String("kgp", &kind) && kind != kControllerKind)
      r.Error("kgp", "expected \"" + std::string(kControllerKind) + "\", found \"" + kind + "\"");
    r.Require("method");
    r.String("method", &def.method);
    if (const base::Json* p = r.Get("params")) def.params = *p;
    r.Int("motor_divisor", &def.motorDivisor, 1, 1 << 30);
    r.Require("program");
    r.String("program", &def.program);
    r.String("experiment", &def.experiment);
    r.Int("generation", &def.generation, 0);
    r.Number("fitness", &def.fitness);
  }
  if (base::HasErrorsSince(*errors, before))
    return false;
  base::Diagnostics check;
  if (!MakeProgramController(def, 10, &check)) {
    errors->insert(errors->end(), check.begin(), check.end());
    return false;
  }
  *out = std::move(def);
  return true;
}

std::unique_ptr<sim::Controller> MakeProgramController(const ControllerDef& def, double maxCommand,
                                                       base::Diagnostics* errors) {
  std::unique_ptr<gp::Method> method = gp::CreateMethod(def.method, def.params, "/params", errors);
  if (!method) return nullptr;
  base::Rng rng(1);
  method->Initialize(rng, 1);
  base::Diagnostics programErrors;
  if (!method->SetProgramText(0, def.program, &programErrors)) {
    base::AddressTextErrors(programErrors, "/program", errors);  // places in the text, not the file
    return nullptr;
  }
  return std::make_unique<ProgramController>(std::move(method), def.motorDivisor, maxCommand, def.method + " program");
}

std::unique_ptr<sim::Controller> MakeOtherController(const std::string& others) {
  return others == "still" ? sim::MakeConstant({0, 0}) : sim::MakeBraitenberg();
}

}  // namespace kgp::exp
