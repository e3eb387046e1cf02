// Population entropy (docs/evolution.md): the diversity of a population's standardised fitness,
// which the statistics record every generation and ARL's epochs watch.
#ifndef KGP_GP_ENTROPY_H
#define KGP_GP_ENTROPY_H

#include <vector>

namespace kgp::gp {

inline constexpr int kEntropyBins = 20;

/// Shannon entropy (natural log) of `values` partitioned into `bins` equal-width bins over
/// their [min, max]; 0 when all values are equal (or there are none). At most ln(bins).
double Entropy(const std::vector<double>& values, int bins = kEntropyBins);

}  // namespace kgp::gp

#endif
