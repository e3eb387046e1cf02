// Deterministic trigonometry for Box2D (installed into third_party/ by scripts/setup).
// libm's sinf/cosf/atan2f/expf differ by an ulp between glibc and musl (WebAssembly), which
// would make native and browser runs diverge; these are implemented with + - * / only.
#ifndef B2_DET_TRIG_H
#define B2_DET_TRIG_H

float b2DetSin(float x);
float b2DetCos(float x);
float b2DetAtan2(float y, float x);
float b2DetExp(float x);

#endif
