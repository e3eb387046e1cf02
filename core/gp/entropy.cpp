#include "core/gp/entropy.h"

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
  std::vector<int> counts(static_cast<std::size_t>(bins), 0);
  for (double v : values) {
    int b = static_cast<int>((v - lo) / (hi - lo) * bins);
    if (b >= bins) b = bins - 1;  // the maximum falls in the last bin
    if (b < 0) b = 0;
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
