// viewer::Results: statistics the viewer browses without running anything. A run folder's
// stats.csv is plotted column by column as the Plots window plots a live run; a report's
// summary.json (`kgp report`) shows, per task, the methods' median curves with their
// interquartile bands, the first generations of Type 2 and Type 3 behaviour and the scores,
// and Table 3.3 next to the paper's ratings.
//
//   viewer::Results results;
//   if (results.Load(text, "study/summary.json", &errors)) results.Draw();  // inside a window
#ifndef KGP_VIEWER_RESULTS_H
#define KGP_VIEWER_RESULTS_H

#include <string>
#include <string_view>

#include "core/base/diagnostic.h"
#include "core/base/json.h"
#include "core/exp/report.h"
#include "core/viewer/stats_columns.h"

namespace kgp::viewer {

enum class ResultsKind { kNone, kRunStats, kSummary };

/// What `text` holds, judged by its content: a summary.json (`"kgp": "report/1"`), a
/// stats.csv (a header line with a `generation` column), or neither (kNone: an experiment,
/// or something else). JSON text is parsed into `*parsed` when given, for Load to reuse.
ResultsKind SniffResults(std::string_view text, base::Json* parsed = nullptr);

class Results {
 public:
  /// Reads a stats.csv or a summary.json; false with located errors, the loaded results
  /// then unchanged.
  bool Load(std::string_view text, const std::string& file, base::Diagnostics* errors);
  /// The same for text SniffResults has already judged (`parsed`: its JSON, for a summary).
  bool Load(ResultsKind kind, std::string_view text, const base::Json& parsed, const std::string& file,
            base::Diagnostics* errors);
  ResultsKind Kind() const { return kind_; }
  const std::string& File() const { return file_; }

  /// Draws the results into the current ImGui window.
  void Draw();

  /// What is loaded, for the web test API: {kind: "none"|"stats"|"summary", file} plus, for a
  /// stats.csv, {generations, columns: [plotted columns]}, and for a summary {runs, tasks,
  /// methods, groups: [{task, method, runs, type2, type3: {reached, never, mean}}],
  /// table: [{method, ours: [3 ratings], paper: [3 ratings]}]}.
  std::string StateJson() const;

 private:
  void DrawSummary();
  void DrawTask(const std::string& task);
  void DrawTable33();

  ResultsKind kind_ = ResultsKind::kNone;
  std::string file_;
  StatsSeries stats_;
  exp::Report summary_;
  std::string version_;
};

}  // namespace kgp::viewer

#endif
