// Box2D's b2Timer without a clock. b2World::Step times every phase into b2Profile with it, and
// those clock reads were a fifth of a simulated step; KheperaGP never reads b2Profile, so
// this replaces third_party's b2_timer.cpp (see Dependencies.cmake) and every reading is 0.
#include "box2d/b2_timer.h"

b2Timer::b2Timer() {}

void b2Timer::Reset() {}

float b2Timer::GetMilliseconds() const { return 0.0f; }
