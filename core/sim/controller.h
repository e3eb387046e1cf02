// Controllers: sensors in, two motor commands out, once per control step.
//
// Built-in controllers exercise the simulator before (and beside) any evolved program: the
// Braitenberg obstacle avoider drives other robots as moving obstacles during evolution.
#ifndef KGP_SIM_CONTROLLER_H
#define KGP_SIM_CONTROLLER_H

#include <memory>
#include <string>
#include <vector>

#include "core/sim/khepera.h"

namespace kgp::sim {

class Controller {
 public:
  virtual ~Controller() = default;
  /// The motor command (units) for the next step given the current readings.
  virtual MotorCommand Step(const SensorReadings& sensors) = 0;
  /// A short name for summaries ("braitenberg", "constant 5 5", ...).
  virtual std::string Name() const = 0;
  /// State kept between steps (for snapshots); empty for stateless controllers.
  virtual std::vector<double> SaveState() const { return {}; }
  /// Restores SaveState() output; false if it does not fit.
  virtual bool RestoreState(const std::vector<double>& state) { return state.empty(); }
};

/// Braitenberg-style avoider: cruises forward and turns away from what its front and side
/// IR sensors see, backing off when blocked head-on.
struct BraitenbergDef {
  double cruise = 5;   ///< units when nothing is sensed
  double gain = 10;    ///< units of turn per unit of normalised activation
};

std::unique_ptr<Controller> MakeBraitenberg(const BraitenbergDef& def = {});
/// Fixed motor commands whatever the sensors say (blind motion: tests, demonstrations).
std::unique_ptr<Controller> MakeConstant(MotorCommand command);

/// A built-in controller named on a command line: "braitenberg" or "constant:LEFT,RIGHT"
/// (units). Returns nullptr with `error` set for anything else.
std::unique_ptr<Controller> MakeBuiltinController(const std::string& spec, std::string* error);

}  // namespace kgp::sim

#endif
