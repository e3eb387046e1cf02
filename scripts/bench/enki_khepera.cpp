// The same scene as `kgp sim --world scripts/bench/arena.json` in Enki (Debian's libenki-dev):
// one Khepera in an empty walled 1 m arena, 100 ms steps, driven by a Braitenberg avoider on
// its eight IR sensors. Enki measures in centimetres. Used by scripts/bench/vs-enki.
#include <cstdio>
#include <cstdlib>

#include <enki/PhysicalEngine.h>
#include <enki/robots/khepera/Khepera.h>

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 1000000;
  Enki::World world(100, 100);
  auto* robot = new Enki::Khepera;  // the world owns and deletes it
  robot->pos = Enki::Point(50, 50);
  robot->angle = 0.5;
  world.addObject(robot);
  for (long i = 0; i < steps; ++i) {
    const double left = robot->infraredSensor0.getValue() + robot->infraredSensor1.getValue() +
                        robot->infraredSensor2.getValue();
    const double right = robot->infraredSensor3.getValue() + robot->infraredSensor4.getValue() +
                         robot->infraredSensor5.getValue();
    const double turn = (left - right) / 3000.0;  // something on the left turns it right
    robot->leftSpeed = 4.0 + 4.0 * turn;
    robot->rightSpeed = 4.0 - 4.0 * turn;
    world.step(0.1);
  }
  std::printf("%ld steps, final position (%.1f, %.1f) cm\n", steps, robot->pos.x, robot->pos.y);
  return 0;
}
