#include "core/viewer/results.h"

#include <cmath>

#include "core/base/json.h"
#include "core/viewer/detail/panels.h"
#include "core/viewer/plot.h"
#include "imgui.h"

namespace kgp::viewer {
namespace {

// The metrics a summary's task page plots, in order: entropy and the complexity measures first
// (the paper's Figs 3.9-3.13), then fitness.
constexpr exp::Metric kSummaryPlots[] = {exp::Metric::kEntropy, exp::Metric::kAvgSize, exp::Metric::kAvgSc,
                                         exp::Metric::kAvgEc,   exp::Metric::kBestFitness, exp::Metric::kAvgFitness};

std::string_view FirstLine(std::string_view text) {
  std::size_t nl = text.find('\n');
  std::string_view line = text.substr(0, nl);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

bool HasField(std::string_view line, std::string_view name) {
  for (std::size_t start = 0; start <= line.size();) {
    std::size_t comma = line.find(',', start);
    std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    if (line.substr(start, end - start) == name) return true;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return false;
}

ImVec4 RatingColour(exp::Rating r) {
  switch (r) {
    case exp::Rating::kExcellent: return ImVec4(0.45f, 0.85f, 0.45f, 1);
    case exp::Rating::kPoor: return ImVec4(0.95f, 0.45f, 0.40f, 1);
    case exp::Rating::kAverage: return ImVec4(0.85f, 0.85f, 0.85f, 1);
    default: return ImVec4(0.55f, 0.55f, 0.55f, 1);
  }
}

void RatingText(exp::Rating r, double ratio) {
  if (std::isfinite(ratio)) ImGui::TextColored(RatingColour(r), "%s (%.2f)", exp::RatingName(r), ratio);
  else ImGui::TextColored(RatingColour(r), "%s", exp::RatingName(r));
}

// "min / mean / max" of a first occurrence, "never" when no seed got there, "unknown" when no
// seed's behaviour was recorded.
void OccurrenceText(const exp::FirstOccurrence& o) {
  if (o.reached == 0 && o.never == 0) ImGui::TextDisabled("unknown (not classified)");
  else if (o.reached == 0) ImGui::TextDisabled("never (%d)", o.never);
  else if (o.never == 0) ImGui::Text("%.0f / %.1f / %.0f", o.min, o.mean, o.max);
  else ImGui::Text("%.0f / %.1f / %.0f, %d never", o.min, o.mean, o.max, o.never);
}

base::Json OccurrenceJson(const exp::FirstOccurrence& o) {
  return {{"reached", o.reached}, {"never", o.never}, {"mean", std::isfinite(o.mean) ? base::Json(o.mean) : base::Json()}};
}

}  // namespace

ResultsKind SniffResults(std::string_view text, base::Json* parsed) {
  std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return ResultsKind::kNone;
  if (text[first] != '{') return HasField(FirstLine(text.substr(first)), "generation") ? ResultsKind::kRunStats
                                                                                     : ResultsKind::kNone;
  base::Json local;
  base::Json& doc = parsed ? *parsed : local;
  base::Diagnostics ignored;
  if (!base::ParseJson(text, &doc, &ignored) || !doc.is_object()) return ResultsKind::kNone;
  auto kind = doc.find("kgp");
  return kind != doc.end() && *kind == exp::kReportKind ? ResultsKind::kSummary : ResultsKind::kNone;
}

bool Results::Load(std::string_view text, const std::string& file, base::Diagnostics* errors) {
  base::Json parsed;
  const ResultsKind kind = SniffResults(text, &parsed);
  return Load(kind, text, parsed, file, errors);
}

bool Results::Load(ResultsKind kind, std::string_view text, const base::Json& parsed, const std::string& file,
                   base::Diagnostics* errors) {
  if (kind == ResultsKind::kNone) {
    errors->push_back(base::TextError(1, 1, "neither a stats.csv nor a report's summary.json"));
    return false;
  }
  if (kind == ResultsKind::kRunStats) {
    exp::RunStats stats;
    if (!exp::ParseStatsCsv(text, &stats, errors)) return false;
    stats_.Assign(stats.columnNames, stats.columns, stats.rows.size());
  } else {
    exp::Report report;
    std::string version;
    if (!exp::ReadReportSummary(parsed, &report, &version, errors)) return false;
    summary_ = std::move(report);
    version_ = std::move(version);
  }
  kind_ = kind;
  file_ = file;
  return true;
}

void Results::Draw() {
  if (kind_ == ResultsKind::kRunStats) {
    ImGui::Text("%s: %zu generations", file_.c_str(), stats_.Rows());
    DrawStatsPlots(stats_);
  } else if (kind_ == ResultsKind::kSummary) {
    DrawSummary();
  }
}

void Results::DrawSummary() {
  ImGui::Text("%s: %zu run(s), %zu task(s) x %zu method(s)%s%s", file_.c_str(), summary_.runs.size(),
              summary_.tasks.size(), summary_.methods.size(), version_.empty() ? "" : ", KheperaGP ",
              version_.c_str());
  if (summary_.missingRuns > 0)
    ImGui::TextColored(ImVec4(0.95f, 0.7f, 0.3f, 1), "%d listed run(s) missing or unfinished", summary_.missingRuns);
  for (const std::string& note : summary_.notes) Caption(note);
  if (!ImGui::BeginTabBar("##results")) return;
  for (const std::string& task : summary_.tasks) {
    if (!ImGui::BeginTabItem(task.c_str())) continue;
    ImGui::BeginChild("##task");
    DrawTask(task);
    ImGui::EndChild();
    ImGui::EndTabItem();
  }
  if (ImGui::BeginTabItem("Table 3.3")) {
    DrawTable33();
    ImGui::EndTabItem();
  }
  ImGui::EndTabBar();
}

void Results::DrawTask(const std::string& task) {
  std::vector<const exp::GroupSummary*> groups;
  for (const exp::GroupSummary& g : summary_.groups)
    if (g.task == task) groups.push_back(&g);
  ImGui::TextUnformatted("First generation with a Type 2 / Type 3 champion (min / mean / max over seeds)");
  if (!groups.empty())
    ImGui::TextDisabled("champions classified %s",
                        exp::ClassificationInterval(exp::CommonClassifyEvery(groups)).c_str());
  if (ImGui::BeginTable("##behaviour", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchProp)) {
    for (const char* h : {"method", "runs", "Type 2", "Type 3"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const exp::GroupSummary* g : groups) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(g->method.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%d", g->runs);
      ImGui::TableNextColumn();
      OccurrenceText(g->type2);
      ImGui::TableNextColumn();
      OccurrenceText(g->type3);
    }
    ImGui::EndTable();
  }
  if (ImGui::BeginTable("##scores", 1 + exp::kScoreCount, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("method");
    for (int k = 0; k < exp::kScoreCount; ++k) ImGui::TableSetupColumn(exp::ScoreLabel(exp::Score(k)));
    ImGui::TableHeadersRow();
    for (const exp::GroupSummary* g : groups) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(g->method.c_str());
      for (const exp::RatedScore& s : g->scores) {
        ImGui::TableNextColumn();
        RatingText(s.rating, s.ratio);
      }
    }
    ImGui::EndTable();
  }
  for (exp::Metric metric : kSummaryPlots) {
    const int m = static_cast<int>(metric);
    std::vector<PlotSeries> lines;
    for (const exp::GroupSummary* g : groups) {
      int colour = 0;
      while (colour < static_cast<int>(summary_.methods.size()) && summary_.methods[colour] != g->method) ++colour;
      const exp::Band& b = g->bands[m];
      lines.push_back({g->method.c_str(), b.median.data(), b.median.size(), MethodColor(g->method, colour), b.q1.data(),
                       b.q3.data()});
    }
    const exp::StatsColumn& column = exp::MetricColumn(metric);
    const std::string title = std::string(column.title) + " (median, interquartile band)";
    Plot(column.name, title.c_str(), lines.data(), static_cast<int>(lines.size()),
         ImVec2(-1, ImGui::GetFontSize() * 11));
  }
}

void Results::DrawTable33() {
  ImGui::TextWrapped("Each score is the method's value over tree GP's on the same task, the median over tasks; "
                     "at most %.2f is excellent, at least %.2f poor (lower is better). Next to it, the paper's rating.",
                     exp::kExcellentRatio, exp::kPoorRatio);
  if (!ImGui::BeginTable("##table33", 1 + 2 * exp::kScoreCount, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchProp))
    return;
  ImGui::TableSetupColumn("method");
  for (int k = 0; k < exp::kScoreCount; ++k) {
    ImGui::TableSetupColumn(exp::ScoreLabel(exp::Score(k)));
    ImGui::TableSetupColumn("paper");
  }
  ImGui::TableHeadersRow();
  for (const exp::OverallRow& row : summary_.overall) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(row.method.c_str());
    for (int k = 0; k < exp::kScoreCount; ++k) {
      ImGui::TableNextColumn();
      RatingText(row.rating[k], row.ratio[k]);
      ImGui::TableNextColumn();
      const exp::Rating paper = exp::PaperRating(row.method, exp::Score(k));
      ImGui::TextColored(RatingColour(paper), "%s%s", exp::RatingName(paper), paper == row.rating[k] ? " =" : "");
    }
  }
  ImGui::EndTable();
}

std::string Results::StateJson() const {
  const char* kinds[] = {"none", "stats", "summary"};
  base::Json j = {{"kind", kinds[static_cast<int>(kind_)]}, {"file", file_}};
  if (kind_ == ResultsKind::kRunStats) {
    base::Json columns = base::Json::array();
    for (std::size_t c = 0; c < exp::StatsColumns().size(); ++c)
      if (stats_.Used(static_cast<int>(c))) columns.push_back(exp::StatsColumns()[c].name);
    j["generations"] = stats_.Rows();
    j["columns"] = columns;
  } else if (kind_ == ResultsKind::kSummary) {
    base::Json groups = base::Json::array(), table = base::Json::array();
    for (const exp::GroupSummary& g : summary_.groups)
      groups.push_back({{"task", g.task}, {"method", g.method}, {"runs", g.runs},
                        {"type2", OccurrenceJson(g.type2)}, {"type3", OccurrenceJson(g.type3)}});
    for (const exp::OverallRow& row : summary_.overall) {
      base::Json ours = base::Json::array(), paper = base::Json::array();
      for (int k = 0; k < exp::kScoreCount; ++k) {
        ours.push_back(exp::RatingName(row.rating[k]));
        paper.push_back(exp::RatingName(exp::PaperRating(row.method, exp::Score(k))));
      }
      table.push_back({{"method", row.method}, {"ours", ours}, {"paper", paper}});
    }
    j["runs"] = summary_.runs.size();
    j["tasks"] = summary_.tasks;
    j["methods"] = summary_.methods;
    j["groups"] = groups;
    j["table"] = table;
  }
  return base::DumpJson(j);
}

}  // namespace kgp::viewer
