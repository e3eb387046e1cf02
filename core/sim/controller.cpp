#include "core/sim/controller.h"

#include <cstdio>

namespace kgp::sim {
namespace {

class Braitenberg final : public Controller {
 public:
  explicit Braitenberg(const BraitenbergDef& def) : def_(def) {}

  MotorCommand Step(const SensorReadings& s) override {
    // Activation of each sensor in [0, 1]. What the left side (s0, s1, s2) sees turns the
    // robot right and vice versa; s2 weighs a little more than s3 so that a wall met head-on
    // still produces a turn. When hemmed in (ahead, or on both sides: a corner, another robot)
    // it backs off and keeps turning the way it last turned, so it cannot dither in place.
    double a[kSensorCount];
    for (int i = 0; i < kSensorCount; ++i) a[i] = s.ir[i] / static_cast<double>(kIrMax);
    const double left = 0.5 * a[0] + 1.0 * a[1] + 1.4 * a[2];
    const double right = 0.5 * a[5] + 1.0 * a[4] + 1.2 * a[3];
    const double diff = left - right;
    const double front = a[2] > a[3] ? a[2] : a[3];
    const double sides = (left < right ? left : right) / 2.9;  // both sides blocked
    const double crowd = front > sides ? front : sides;
    if (crowd < 0.3 && (diff > 0.1 || diff < -0.1)) lastTurn_ = diff > 0 ? 1 : -1;
    const double forward = def_.cruise * (1.0 - 2.0 * crowd);
    const double turn = def_.gain * (crowd < 0.3 ? diff : lastTurn_ * crowd);
    return {forward + turn, forward - turn};
  }

  std::string Name() const override { return "braitenberg"; }
  std::vector<double> SaveState() const override { return {lastTurn_}; }
  bool RestoreState(const std::vector<double>& state) override {
    if (state.size() != 1 || (state[0] != 1 && state[0] != -1)) return false;
    lastTurn_ = state[0];
    return true;
  }

 private:
  BraitenbergDef def_;
  double lastTurn_ = 1;  // +1 right, -1 left
};

class Constant final : public Controller {
 public:
  explicit Constant(MotorCommand c) : command_(c) {}
  MotorCommand Step(const SensorReadings&) override { return command_; }
  std::string Name() const override {
    char buf[64];
    std::snprintf(buf, sizeof buf, "constant %g %g", command_.left, command_.right);
    return buf;
  }

 private:
  MotorCommand command_;
};

}  // namespace

std::unique_ptr<Controller> MakeBraitenberg(const BraitenbergDef& def) { return std::make_unique<Braitenberg>(def); }

std::unique_ptr<Controller> MakeConstant(MotorCommand command) { return std::make_unique<Constant>(command); }

std::unique_ptr<Controller> MakeBuiltinController(const std::string& spec, std::string* error) {
  if (spec == "braitenberg") return MakeBraitenberg();
  const std::string prefix = "constant:";
  if (spec.compare(0, prefix.size(), prefix) == 0) {
    MotorCommand c;
    char tail = 0;
    if (std::sscanf(spec.c_str() + prefix.size(), "%lf,%lf%c", &c.left, &c.right, &tail) == 2)
      return MakeConstant(c);
    *error = "expected constant:LEFT,RIGHT (motor units), found '" + spec + "'";
    return nullptr;
  }
  *error = "unknown controller '" + spec + "' (expected braitenberg or constant:LEFT,RIGHT)";
  return nullptr;
}

}  // namespace kgp::sim
