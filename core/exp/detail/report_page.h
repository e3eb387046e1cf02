// What the report page (report_html.cpp) takes from its charts (report_svg.cpp): method colours,
// a task's groups, and the two kinds of SVG chart.
#ifndef KGP_EXP_DETAIL_REPORT_PAGE_H
#define KGP_EXP_DETAIL_REPORT_PAGE_H

#include <string>
#include <vector>

#include "core/exp/report.h"

namespace kgp::exp::detail {

/// A registered method's own colour ("#3b6fb6"); unregistered methods take a fixed sequence of
/// others in the report's method order.
std::string MethodColour(const Report& report, const std::string& method);
/// The report's groups of `task`, in method order.
std::vector<const GroupSummary*> GroupsOf(const Report& report, const std::string& task);

/// One <svg>: per method of `task` a Type 2 and a Type 3 row, a min–max bar and a mean diamond.
std::string FirstOccurrenceChart(const Report& report, const std::string& task);
/// One <svg>: per method of `task` the median of `metric` over a lighter interquartile band.
std::string BandChart(const Report& report, const std::string& task, Metric metric);

}  // namespace kgp::exp::detail

#endif
