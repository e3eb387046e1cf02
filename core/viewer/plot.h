// A small line-plot widget on ImGui draw lists: frame, axes with "nice" ticks, one or more
// series over a shared x axis (generations), a legend beside the title (never over the
// curves), a moving average over noisy series, and a hover read-out of every series at the
// generation under the mouse. No plotting library: this is all the viewer needs.
//
//   viewer::PlotSeries s[] = {{"best", best.data(), best.size(), IM_COL32(255, 200, 0, 255)}};
//   viewer::Plot("##fitness", "Fitness", s, 1, ImVec2(-1, 160));
#ifndef KGP_VIEWER_PLOT_H
#define KGP_VIEWER_PLOT_H

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "imgui.h"

namespace kgp::viewer {

/// Axis ticks: values at a "nice" step (1, 2 or 5 × 10^k) covering [lo, hi].
struct Ticks {
  double step = 1;
  std::vector<double> values;  ///< ascending, all within [lo, hi]
};

/// The nice step for at most `maxTicks` ticks over [lo, hi] (lo < hi, maxTicks >= 2).
double NiceStep(double lo, double hi, int maxTicks);
/// The ticks of [lo, hi] at NiceStep; a degenerate range (lo >= hi) gives the single tick lo.
Ticks MakeTicks(double lo, double hi, int maxTicks);
/// A tick label with no more decimals than `step` needs ("0.25", "1500", "2e+06").
std::string FormatTick(double value, double step);

/// The [lo, hi] the y axis shows for data in [lo, hi]: a little padding, and a visible range
/// when all values are equal.
void PadRange(double* lo, double* hi);

/// One plotted line: `count` values at x = 0, 1, ... (the same x for every series of a plot),
/// optionally with a shaded band from bandLow to bandHigh (`count` values each, e.g. quartiles).
struct PlotSeries {
  const char* label;
  const double* values;
  std::size_t count;
  ImU32 color;
  const double* bandLow = nullptr;
  const double* bandHigh = nullptr;
  /// Noisy values: drawn faint, with their moving average (SmoothedValue) over them.
  bool smooth = false;
};

/// The mean of the finite values among values[i - k .. i + k] (k = kSmoothRadius, cut at the
/// ends); NaN if there is none.
double SmoothedValue(const double* values, std::size_t count, std::size_t i);
inline constexpr std::size_t kSmoothRadius = 4;

/// A y range of Plot taken from the data.
inline constexpr double kAutoRange = std::numeric_limits<double>::quiet_NaN();

/// Draws the plot as one item of `size` (-1 width: the available width), its y axis over
/// [yMin, yMax] if both are given, else over the data; returns true while the mouse hovers it.
bool Plot(const char* id, const char* title, const PlotSeries* series, int seriesCount, ImVec2 size,
          double yMin = kAutoRange, double yMax = kAutoRange);

/// Distinct, colour-blind-friendly line colours (Okabe-Ito), cycled by index.
ImU32 SeriesColor(int index);

}  // namespace kgp::viewer

#endif
