#include "core/gp/entropy.h"

#include <cmath>

#include "core/base/det_math.h"

namespace kgp::gp {

double Entropy(const std::vector<double>& values, int bins) {
  if (values.empty() || bins < 1) return 0;
  double lo = values[0], hi = values[0];
  for (double v : values) {
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  if (!(hi > lo)) return 0;
  // Halving every value is exact, so a range wider than the largest double is binned the same
  // way as any other instead of giving inf / inf.
  const double scale = std::isfinite(hi - lo) ? 1 : 0.5;
  const double range = hi * scale - lo * scale;
  std::vector<int> counts(static_cast<std::size_t>(bins), 0);
  for (double v : values) {
    const double x = (v * scale - lo * scale) / range * bins;
    const int b = x >= bins ? bins - 1 : (x > 0 ? static_cast<int>(x) : 0);  // the maximum in the last bin
    ++counts[static_cast<std::size_t>(b)];
  }
  double e = 0;
  for (int c : counts) {
    if (c == 0) continue;
    double p = static_cast<double>(c) / values.size();
    e -= p * base::Log(p);
  }
  return e;
}

}  // namespace kgp::gp
