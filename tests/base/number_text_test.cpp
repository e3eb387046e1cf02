#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "core/base/number_text.h"
#include "core/base/rng.h"

namespace kgp::base {

TEST_CASE("FormatNumber gives the shortest exact text", "[base]") {
  CHECK(FormatNumber(14) == "14");
  CHECK(FormatNumber(-3.5) == "-3.5");
  CHECK(FormatNumber(0.1) == "0.1");
  CHECK(FormatNumber(0.1 + 0.2) == "0.30000000000000004");
  CHECK(FormatNumber(1e21) == "1e+21");
  CHECK(FormatNumber(1e20) == "100000000000000000000");
  CHECK(FormatNumber(1.5e-7) == "1.5e-7");
  CHECK(FormatNumber(0.000001) == "0.000001");
  CHECK(FormatNumber(5e-324) == "5e-324");
  CHECK(FormatNumber(-1.7976931348623157e308) == "-1.7976931348623157e+308");
  CHECK(FormatNumber(0.0) == "0");
  CHECK(FormatNumber(-0.0) == "-0");
  CHECK(FormatNumber(NAN) == "nan");
  CHECK(FormatNumber(-NAN) == "nan");
  CHECK(FormatNumber(INFINITY) == "inf");
  CHECK(FormatNumber(-INFINITY) == "-inf");
  Rng rng(3, 3);
  for (int i = 0; i < 2000; ++i) {  // always reads back exactly
    double v = (Uniform01(rng) - 0.5) * std::pow(10.0, UniformIntRange(rng, -30, 30));
    CHECK(std::strtod(FormatNumber(v).c_str(), nullptr) == v);
  }
}

}  // namespace kgp::base
