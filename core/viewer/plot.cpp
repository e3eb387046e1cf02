#include "core/viewer/plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>

namespace kgp::viewer {

double NiceStep(double lo, double hi, int maxTicks) {
  const double raw = (hi - lo) / (maxTicks > 1 ? maxTicks - 1 : 1);
  if (!(raw > 0)) return 1;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw * (1 - 1e-9)) return m * magnitude;
  return 10 * magnitude;
}

Ticks MakeTicks(double lo, double hi, int maxTicks) {
  Ticks t;
  if (!(lo < hi)) {
    t.values.push_back(lo);
    return t;
  }
  t.step = NiceStep(lo, hi, maxTicks);
  const double eps = t.step * 1e-9;
  const double first = std::ceil(lo / t.step - 1e-9);
  // Far from 0 a range can be narrower than the spacing of doubles there (first + 1 == first),
  // or not finite: then the ends alone.
  if (!std::isfinite(first) || !std::isfinite(t.step) || first + 1 == first) {
    t.values = {lo, hi};
    return t;
  }
  for (int i = 0; i <= 4 * maxTicks; ++i) {
    double v = (first + i) * t.step;
    if (v > hi + eps) break;
    t.values.push_back(std::fabs(v) < eps ? 0.0 : v);
  }
  return t;
}

std::string FormatTick(double value, double step) {
  char buf[32];
  const double a = std::fabs(value);
  if (a >= 1e6 || (a > 0 && a < 1e-4)) {
    std::snprintf(buf, sizeof buf, "%.3g", value);
  } else {
    int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  return buf;
}

void PadRange(double* lo, double* hi) {
  if (!(*lo < *hi)) {
    const double d = *lo == 0 ? 1 : std::fabs(*lo) * 0.1;
    *lo -= d;
    *hi += d;
    return;
  }
  const double pad = (*hi - *lo) * 0.05;
  *lo -= pad;
  *hi += pad;
}

ImU32 SeriesColor(int index) {
  static const ImU32 kColors[] = {IM_COL32(230, 159, 0, 255),   IM_COL32(86, 180, 233, 255),
                                  IM_COL32(0, 158, 115, 255),   IM_COL32(240, 228, 66, 255),
                                  IM_COL32(204, 121, 167, 255), IM_COL32(213, 94, 0, 255),
                                  IM_COL32(0, 114, 178, 255)};
  return kColors[index % 7];
}

namespace {

// Data extents over all series; false when there is nothing finite to draw.
bool Extents(const PlotSeries* series, int n, std::size_t* count, double* lo, double* hi) {
  bool any = false;
  *count = 0;
  for (int s = 0; s < n; ++s) {
    if (series[s].count > *count) *count = series[s].count;
    for (std::size_t i = 0; i < series[s].count; ++i) {
      for (const double* values : {series[s].values, series[s].bandLow, series[s].bandHigh}) {
        if (!values || !std::isfinite(values[i])) continue;
        const double v = values[i];
        if (!any || v < *lo) *lo = v;
        if (!any || v > *hi) *hi = v;
        any = true;
      }
    }
  }
  return any;
}

struct Frame {
  ImVec2 min, max;  // the data area in screen pixels
  double x0, x1, y0, y1;
  ImVec2 At(double x, double y) const {
    return ImVec2(static_cast<float>(min.x + (x - x0) / (x1 - x0) * (max.x - min.x)),
                  static_cast<float>(max.y - (y - y0) / (y1 - y0) * (max.y - min.y)));
  }
};

void DrawAxes(ImDrawList* dl, const Frame& f) {
  const ImU32 grid = IM_COL32(255, 255, 255, 28), text = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  const float fontH = ImGui::GetFontSize();
  Ticks ty = MakeTicks(f.y0, f.y1, 5);
  for (double v : ty.values) {
    ImVec2 p = f.At(f.x0, v);
    dl->AddLine(ImVec2(f.min.x, p.y), ImVec2(f.max.x, p.y), grid);
    std::string label = FormatTick(v, ty.step);
    float w = ImGui::CalcTextSize(label.c_str()).x;
    dl->AddText(ImVec2(f.min.x - w - 4, p.y - fontH * 0.5f), text, label.c_str());
  }
  Ticks tx = MakeTicks(f.x0, f.x1, 6);
  for (double v : tx.values) {
    if (tx.step < 1 && v != std::floor(v)) continue;  // generations are whole numbers
    ImVec2 p = f.At(v, f.y0);
    dl->AddLine(ImVec2(p.x, f.min.y), ImVec2(p.x, f.max.y), grid);
    std::string label = FormatTick(v, tx.step < 1 ? 1 : tx.step);
    float w = ImGui::CalcTextSize(label.c_str()).x;
    dl->AddText(ImVec2(p.x - w * 0.5f, f.max.y + 2), text, label.c_str());
  }
  dl->AddRect(f.min, f.max, IM_COL32(255, 255, 255, 70));
}

// The band as one translucent trapezoid per pair of generations where both ends are known.
void DrawBand(ImDrawList* dl, const Frame& f, const PlotSeries& s) {
  if (!s.bandLow || !s.bandHigh) return;
  const ImU32 fill = (s.color & ~IM_COL32_A_MASK) | IM_COL32(0, 0, 0, 48);
  auto known = [&](std::size_t i) { return std::isfinite(s.bandLow[i]) && std::isfinite(s.bandHigh[i]); };
  for (std::size_t i = 0; i + 1 < s.count; ++i) {
    if (!known(i) || !known(i + 1)) continue;
    const double x0 = static_cast<double>(i), x1 = x0 + 1;
    dl->AddQuadFilled(f.At(x0, s.bandHigh[i]), f.At(x1, s.bandHigh[i + 1]), f.At(x1, s.bandLow[i + 1]),
                      f.At(x0, s.bandLow[i]), fill);
  }
}

// A polyline through value(i) for i < count, broken where a value is not finite.
template <typename Value>
void DrawPolyline(ImDrawList* dl, const Frame& f, std::size_t count, ImU32 colour, float thickness, Value value) {
  ImVec2 prev;
  bool havePrev = false;
  for (std::size_t i = 0; i < count; ++i) {
    const double v = value(i);
    if (!std::isfinite(v)) {
      havePrev = false;
      continue;
    }
    ImVec2 p = f.At(static_cast<double>(i), v);
    if (havePrev) dl->AddLine(prev, p, colour, thickness);
    else if (count == 1) dl->AddCircleFilled(p, 2.5f, colour);
    prev = p;
    havePrev = true;
  }
}

void DrawLines(ImDrawList* dl, const Frame& f, const PlotSeries& s) {
  auto raw = [&](std::size_t i) { return s.values[i]; };
  if (!s.smooth || s.count <= 2 * kSmoothRadius) return DrawPolyline(dl, f, s.count, s.color, 1.5f, raw);
  const ImU32 faint = (s.color & ~IM_COL32_A_MASK) | IM_COL32(0, 0, 0, 80);
  DrawPolyline(dl, f, s.count, faint, 1.0f, raw);
  DrawPolyline(dl, f, s.count, s.color, 2.0f, [&](std::size_t i) { return SmoothedValue(s.values, s.count, i); });
}

// The legend's height for `width` pixels: one row, or as many as its entries need.
float LegendRows(const PlotSeries* series, int n, float width) {
  float x = 0, rows = n > 0 ? 1 : 0;
  for (int s = 0; s < n; ++s) {
    const float w = 28 + ImGui::CalcTextSize(series[s].label).x;
    if (x > 0 && x + w > width) rows += 1, x = 0;
    x += w;
  }
  return rows;
}

// Beside the title, wrapping to rows of its own if the title's row is too short.
void DrawLegend(ImDrawList* dl, ImVec2 from, float right, const PlotSeries* series, int n) {
  const float h = ImGui::GetFontSize(), left = from.x;
  float x = from.x, y = from.y;
  for (int s = 0; s < n; ++s) {
    const float w = 28 + ImGui::CalcTextSize(series[s].label).x;
    if (x > left && x + w > right) x = left, y += h + 2;
    dl->AddRectFilled(ImVec2(x, y + h * 0.4f), ImVec2(x + 12, y + h * 0.6f), series[s].color);
    dl->AddText(ImVec2(x + 16, y), ImGui::GetColorU32(ImGuiCol_Text), series[s].label);
    x += w;
  }
}

void HoverReadout(ImDrawList* dl, const Frame& f, const PlotSeries* series, int n, std::size_t count) {
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  double gx = f.x0 + (mouse.x - f.min.x) / (f.max.x - f.min.x) * (f.x1 - f.x0);
  long g = std::lround(gx);
  if (g < 0 || static_cast<std::size_t>(g) >= count) return;
  ImVec2 top = f.At(static_cast<double>(g), f.y1), bottom = f.At(static_cast<double>(g), f.y0);
  dl->AddLine(top, bottom, IM_COL32(255, 255, 255, 90));
  ImGui::BeginTooltip();
  ImGui::Text("generation %ld", g);
  for (int s = 0; s < n; ++s) {
    if (static_cast<std::size_t>(g) >= series[s].count) continue;
    const ImVec4 colour = ImGui::ColorConvertU32ToFloat4(series[s].color);
    if (series[s].bandLow && series[s].bandHigh)
      ImGui::TextColored(colour, "%s: %.6g (%.6g to %.6g)", series[s].label, series[s].values[g], series[s].bandLow[g],
                         series[s].bandHigh[g]);
    else
      ImGui::TextColored(colour, "%s: %.6g", series[s].label, series[s].values[g]);
  }
  ImGui::EndTooltip();
}

}  // namespace

double SmoothedValue(const double* values, std::size_t count, std::size_t i) {
  const std::size_t from = i >= kSmoothRadius ? i - kSmoothRadius : 0, to = std::min(count, i + kSmoothRadius + 1);
  double sum = 0;
  int n = 0;
  for (std::size_t j = from; j < to; ++j)
    if (std::isfinite(values[j])) sum += values[j], ++n;
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

bool Plot(const char* id, const char* title, const PlotSeries* series, int seriesCount, ImVec2 size, double yMin,
          double yMax) {
  if (size.x < 0) size.x = ImGui::GetContentRegionAvail().x;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton(id, size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float fontH = ImGui::GetFontSize();
  dl->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), IM_COL32(20, 22, 28, 255), 3);
  dl->AddText(ImVec2(origin.x + 6, origin.y + 2), ImGui::GetColorU32(ImGuiCol_Text), title);
  // The legend goes on the title's row if it fits there, else on rows of its own below it.
  const float titleRight = origin.x + 6 + ImGui::CalcTextSize(title).x + fontH;
  const float right = origin.x + size.x - 6;
  float legendWidth = 0;
  for (int i = 0; i < seriesCount; ++i) legendWidth += 28 + ImGui::CalcTextSize(series[i].label).x;
  const bool besideTitle = titleRight + legendWidth <= right;
  const ImVec2 legendAt = besideTitle ? ImVec2(titleRight, origin.y + 2) : ImVec2(origin.x + 6, origin.y + fontH + 4);
  const float legendRows = besideTitle ? 0 : LegendRows(series, seriesCount, right - legendAt.x);
  Frame f;
  f.min = ImVec2(origin.x + 58, origin.y + fontH + 6 + legendRows * (fontH + 2));
  f.max = ImVec2(origin.x + size.x - 10, origin.y + size.y - fontH - 6);
  std::size_t count = 0;
  double lo = 0, hi = 1;
  if (!Extents(series, seriesCount, &count, &lo, &hi) || f.max.x <= f.min.x || f.max.y <= f.min.y) {
    dl->AddText(ImVec2(origin.x + 6, origin.y + fontH + 8), ImGui::GetColorU32(ImGuiCol_TextDisabled),
                "no generations yet");
    return hovered;
  }
  PadRange(&lo, &hi);
  if (std::isfinite(yMin) && std::isfinite(yMax) && yMin < yMax) lo = yMin, hi = yMax;
  f.x0 = 0;
  f.x1 = count > 1 ? static_cast<double>(count - 1) : 1;
  f.y0 = lo;
  f.y1 = hi;
  dl->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
  DrawAxes(dl, f);
  dl->PushClipRect(f.min, f.max, true);
  for (int s = 0; s < seriesCount; ++s) DrawBand(dl, f, series[s]);
  for (int s = 0; s < seriesCount; ++s) DrawLines(dl, f, series[s]);
  dl->PopClipRect();
  DrawLegend(dl, legendAt, right, series, seriesCount);
  dl->PopClipRect();
  if (hovered) HoverReadout(dl, f, series, seriesCount, count);
  return hovered;
}

}  // namespace kgp::viewer
