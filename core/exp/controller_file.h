// Controller files ("controller/1"): an evolved program with what it takes to run it anywhere
// — the method and its parameters, the motor scaling, the program text — plus where it came
// from. `kgp run` writes the best one as best.json; `kgp eval` runs one.
#ifndef KGP_EXP_CONTROLLER_FILE_H
#define KGP_EXP_CONTROLLER_FILE_H

#include <memory>
#include <string>
#include <string_view>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/gp/method.h"
#include "core/sim/controller.h"

namespace kgp::exp {

inline constexpr const char* kControllerKind = "controller/1";

struct ControllerDef {
  std::string method = "tree";
  base::Json params = base::Json::object();  ///< the method's parameters
  int motorDivisor = 1;
  std::string program;                       ///< the method's program text
  // Provenance (informative).
  std::string experiment;
  int generation = 0;
  double fitness = 0;
};

base::Json ControllerToJson(const ControllerDef& def);
/// Parses controller/1 text; validates the method, its parameters and the program.
bool ParseController(std::string_view text, ControllerDef* out, base::Diagnostics* errors);

/// A sim::Controller running the program (a population of one); nullptr with errors if the
/// method or program is invalid.
std::unique_ptr<sim::Controller> MakeProgramController(const ControllerDef& def, double maxCommand,
                                                       base::Diagnostics* errors);

/// The controller of the robots an experiment does not evolve (evolution.others): "still"
/// stands, anything else is the Braitenberg avoider.
std::unique_ptr<sim::Controller> MakeOtherController(const std::string& others);

}  // namespace kgp::exp

#endif
