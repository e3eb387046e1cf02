#include "core/viewer/stats_columns.h"

namespace kgp::viewer {

void StatsSeries::Sync(const std::vector<exp::Stats>& history) {
  const std::vector<exp::StatsColumn>& c = exp::StatsColumns();
  if (columns_.size() != c.size() || history.size() < rows_) {
    columns_.assign(c.size(), {});
    rows_ = 0;
  }
  for (; rows_ < history.size(); ++rows_)
    for (std::size_t i = 0; i < c.size(); ++i) columns_[i].push_back(c[i].field.get(history[rows_]));
}

void StatsSeries::Assign(const std::vector<std::string>& names, const std::vector<std::vector<double>>& values,
                         std::size_t rows) {
  columns_.assign(exp::StatsColumns().size(), std::vector<double>(rows, 0.0));
  rows_ = rows;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
    const int index = exp::StatsColumnIndex(names[i]);
    if (index >= 0 && values[i].size() == rows) columns_[static_cast<std::size_t>(index)] = values[i];
  }
}

bool StatsSeries::Used(int index) const {
  for (double v : Column(index))
    if (v != 0) return true;
  return false;
}

}  // namespace kgp::viewer
