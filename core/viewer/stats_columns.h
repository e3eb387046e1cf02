// One series per statistics column (exp::StatsColumns(), indexed alike) kept in step with a
// run's history (rows are appended as generations finish; a shorter history starts again) or
// read from a stats.csv. The columns' names, labels and tooltips are exp's table.
#ifndef KGP_VIEWER_STATS_COLUMNS_H
#define KGP_VIEWER_STATS_COLUMNS_H

#include <string>
#include <vector>

#include "core/exp/stats.h"

namespace kgp::viewer {

/// One series per column.
class StatsSeries {
 public:
  void Sync(const std::vector<exp::Stats>& history);
  /// Fills the series from columns read from a stats.csv (names[i] heads values[i]; every
  /// values[i] has `rows` entries). Columns the file lacks are zeros, so they count as unused.
  void Assign(const std::vector<std::string>& names, const std::vector<std::vector<double>>& values, std::size_t rows);
  /// Forgets every row (call when the run starts again).
  void Clear() { columns_.clear(), rows_ = 0; }
  /// The series of exp::StatsColumns()[index].
  const std::vector<double>& Column(int index) const { return columns_[static_cast<std::size_t>(index)]; }
  std::size_t Rows() const { return rows_; }
  /// True if the column has a non-zero value (method-specific columns are hidden otherwise).
  bool Used(int index) const;

 private:
  std::vector<std::vector<double>> columns_;
  std::size_t rows_ = 0;
};

}  // namespace kgp::viewer

#endif
