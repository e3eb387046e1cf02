// Compare mode and "watch the best".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/exp/controller_file.h"
#include "core/gp/registry.h"
#include "core/sim/sim_run.h"
#include "core/viewer/detail/panels.h"
#include "core/viewer/plot.h"
#include "imgui.h"

namespace kgp::viewer {

void StartCompare(App& app, App::Impl& m) {
  m.compareRuns.clear();
  for (const std::string& name : gp::MethodNames()) {
    exp::ExperimentDef def = app.Main().Document();
    if (def.method != name) def.methodParams = base::Json::object();  // that method's defaults
    def.method = name;
    auto run = std::make_unique<CompareRun>();
    base::Diagnostics ds;
    if (!run->session.Load(def, &ds)) {
      app.Notify("Compare: method " + name + " did not start:\n" + (ds.empty() ? "" : ds.front().message), true);
      continue;
    }
    m.compareRuns.push_back(std::move(run));
  }
}

Session& ShownSession(App& app, App::Impl& m) {
  if (!m.compare || m.compareRuns.empty()) return app.Main();
  return m.compareRuns[std::min(m.compareSelected, m.compareRuns.size() - 1)]->session;
}

namespace {

// A run's header, as much of "Tree GP: generation 12, best 45.3" as the cell's width holds;
// clicking it selects the run (the Program window shows its champion).
void DrawCompareHeader(App::Impl& m, std::size_t i, float width) {
  const exp::Run& run = m.compareRuns[i]->session.Run();
  const gp::MethodInfo* info = gp::FindMethod(run.Experiment().method);
  const std::string title = info ? info->title : run.Experiment().method;
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, ": generation %d, best %.4g", run.Generation(),
                run.History().empty() ? 0.0 : run.History().back().bestFitness);
  std::string label = title + numbers;
  if (ImGui::CalcTextSize(label.c_str()).x > width) {
    std::snprintf(numbers, sizeof numbers, " %d, %.3g", run.Generation(), run.History().empty() ? 0.0 : run.History().back().bestFitness);
    label = title + numbers;
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(MethodColor(run.Experiment().method, static_cast<int>(i))));
  if (ImGui::Selectable(label.c_str(), m.compareSelected == i, 0, ImVec2(width, 0))) m.compareSelected = i;
  ImGui::PopStyleColor();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s: select to show its champion in the Program window", info ? info->plainName : title.c_str());
}

void DrawCompareButtons(App& app, App::Impl& m) {
  if (m.host.saveFile && ImGui::Button("Export comparison")) ExportComparison(app, m);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("comparison.csv (every method's statistics, one row per method and generation) and experiment.json.\n"
                      "Same task, same seed; each method with its own world and population.");
}

}  // namespace

void ExportComparison(App& app, App::Impl& m) {
  m.host.saveFile("comparison.csv", app.CompareCsv());
  m.host.saveFile("experiment.json", app.ExperimentJson());
}

void DrawCompare(App& app, App::Impl& m) {
  if (!BeginPanel(m, "Compare", nullptr, ImGuiWindowFlags_NoScrollbar)) return ImGui::End();
  const int n = static_cast<int>(m.compareRuns.size());
  if (n == 0) {
    Caption("No method could start on this experiment.");
    return ImGui::End();
  }
  DrawCompareButtons(app, m);
  const int cols = n <= 2 ? n : (n <= 4 ? 2 : 3);
  const int rows = (n + cols - 1) / cols;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float labelH = ImGui::GetTextLineHeightWithSpacing();
  const ImVec2 cell((avail.x - (cols - 1) * 4) / cols, avail.y / rows - labelH - 4);
  WorldViewStyle style = m.style;
  style.editable = false;
  for (int i = 0; i < n; ++i) {
    CompareRun& c = *m.compareRuns[static_cast<std::size_t>(i)];
    if (i % cols != 0) ImGui::SameLine(0, 4);
    ImGui::BeginGroup();
    ImGui::PushID(i);
    DrawCompareHeader(m, static_cast<std::size_t>(i), cell.x);
    c.view.Draw("##cmp", c.session.World(), &c.session, cell, style);
    ImGui::PopID();
    ImGui::EndGroup();
  }
  ImGui::End();
}

// "Leave compare mode?": leaving drops the runs, so it is asked first.
void DrawLeaveCompare(App& app, App::Impl& m) {
  if (m.confirmLeaveCompare) ImGui::OpenPopup("Leave compare mode?");
  m.confirmLeaveCompare = false;
  if (!ImGui::BeginPopupModal("Leave compare mode?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("The methods' runs end when you leave; export them first to keep their statistics.");
  if (m.host.saveFile && ImGui::Button("Export and leave")) ExportComparison(app, m), app.SetCompare(false), ImGui::CloseCurrentPopup();
  ImGui::SameLine();
  if (ImGui::Button("Leave")) app.SetCompare(false), ImGui::CloseCurrentPopup();
  ImGui::SameLine();
  if (ImGui::Button("Stay")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

namespace {

// One statistics column of every method in one plot, legends by the methods' titles.
void OverlayPlot(App::Impl& m, const char* title, const char* caption, const char* column, bool smooth) {
  const int c = exp::StatsColumnIndex(column);
  std::vector<PlotSeries> lines;
  for (std::size_t i = 0; i < m.compareRuns.size(); ++i) {
    CompareRun& run = *m.compareRuns[i];
    const std::string& method = run.session.Run().Experiment().method;
    const gp::MethodInfo* info = gp::FindMethod(method);
    const std::vector<double>& v = run.series.Column(c);
    lines.push_back({info ? info->title : method.c_str(), v.data(), v.size(), MethodColor(method, static_cast<int>(i))});
    lines.back().smooth = smooth;
  }
  Plot(title, title, lines.data(), static_cast<int>(lines.size()), ImVec2(-1, ImGui::GetFontSize() * 10));
  Caption(caption);
}

}  // namespace

void DrawComparePlots(App& app, App::Impl& m) {
  for (auto& c : m.compareRuns) c->series.Sync(c->session.Run().History());
  OverlayPlot(m, "The best program of each method", "Fitness of each generation's champion; higher is better.",
              "best_fitness", true);
  OverlayPlot(m, "Each method's population on average", "Average fitness of the whole population.", "avg_fitness", true);
  OverlayPlot(m, "How often each robot touched something", "Control steps with a collision, per generation.",
              "collisions", true);
  OverlayPlot(m, "How varied each population is (entropy)", "0 when every program scores alike.", "entropy", false);
  OverlayPlot(m, "How big each method's programs are", "Average nodes per program.", "avg_size", false);
}

// [SECTION] Watch the best ------------------------------------------------------------------------

void StartWatch(App& app, App::Impl& m) {
  Session& shown = ShownSession(app, m);
  const exp::Run& run = shown.Run();
  if (run.History().empty()) return;
  exp::ControllerDef c;
  c.method = run.Experiment().method;
  c.params = run.Experiment().methodParams;
  c.motorDivisor = run.Experiment().evolution.motorDivisor;
  c.program = run.History().back().bestProgram;
  sim::WorldDef def = shown.World().ToDef();
  def.robots.resize(1);  // the champion alone
  base::Diagnostics ds;
  auto watch = std::make_unique<Watch>();
  watch->controllers.push_back(exp::MakeProgramController(c, def.khepera.maxCommand, &ds));
  if (!watch->controllers.back()) {
    app.Notify("Cannot run the best program:\n" + (ds.empty() ? std::string() : ds.front().message), true);
    return;
  }
  watch->world = std::make_unique<sim::World>(def, run.Experiment().seed);
  watch->program = c.program;
  watch->generation = run.History().back().generation;
  m.watch = std::move(watch);
}

void DrawWatch(App& app, App::Impl& m, double frameSeconds) {
  Watch& w = *m.watch;
  // Real time x 4: fast enough to see the behaviour, slow enough to follow it.
  w.carry += 4 * frameSeconds / w.world->StepSeconds();
  for (int i = 0; i < 40 && w.carry >= 1; ++i, w.carry -= 1) sim::StepWithControllers(*w.world, w.controllers);
  w.carry = std::fmin(w.carry, 1);
  bool open = true;
  if (BeginPanel(m, "Watch the best", &open)) {
    const sim::RobotState& r = w.world->Robot(w.world->RobotAt(0));
    ImGui::Text("Champion of generation %d: %.0f mm driven, %lld collisions", w.generation, r.distance,
                static_cast<long long>(r.collisions));
    WorldViewStyle style = m.style;
    style.editable = false;
    style.trace = false;
    w.view.Draw("##watch", *w.world, nullptr, ImVec2(-1, -1), style);
  }
  ImGui::End();
  if (!open) m.watch.reset();
}

}  // namespace kgp::viewer
