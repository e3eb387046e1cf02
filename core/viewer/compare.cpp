// Compare mode and "watch the best".
#include <cmath>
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

void DrawCompare(App& app, App::Impl& m) {
  if (!BeginPanel(m, "Compare", nullptr, ImGuiWindowFlags_NoScrollbar)) return ImGui::End();
  const int n = static_cast<int>(m.compareRuns.size());
  if (n == 0) {
    ImGui::TextDisabled("No method could start on this experiment.");
    return ImGui::End();
  }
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
    const exp::Run& run = c.session.Run();
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(MethodColor(run.Experiment().method, i)), "%s  gen %d  best %.4g",
                       run.Experiment().method.c_str(),
                       run.Generation(), run.History().empty() ? 0.0 : run.History().back().bestFitness);
    ImGui::PushID(i);
    c.view.Draw("##cmp", c.session.World(), &c.session, cell, style);
    ImGui::PopID();
    ImGui::EndGroup();
  }
  ImGui::End();
}

namespace {

void OverlayPlot(App::Impl& m, const char* title, const char* column) {
  const int c = exp::StatsColumnIndex(column);
  std::vector<PlotSeries> lines;
  std::vector<std::string> labels;
  labels.reserve(m.compareRuns.size());
  for (std::size_t i = 0; i < m.compareRuns.size(); ++i) {
    CompareRun& run = *m.compareRuns[i];
    labels.push_back(run.session.Run().Experiment().method);
    const std::vector<double>& v = run.series.Column(c);
    lines.push_back({labels.back().c_str(), v.data(), v.size(), MethodColor(labels.back(), static_cast<int>(i))});
  }
  Plot(title, title, lines.data(), static_cast<int>(lines.size()), ImVec2(-1, ImGui::GetFontSize() * 10));
}

}  // namespace

void DrawComparePlots(App& app, App::Impl& m) {
  for (auto& c : m.compareRuns) c->series.Sync(c->session.Run().History());
  OverlayPlot(m, "Best fitness", "best_fitness");
  OverlayPlot(m, "Average fitness", "avg_fitness");
  OverlayPlot(m, "Entropy", "entropy");
  OverlayPlot(m, "Program size", "avg_size");
  OverlayPlot(m, "Collisions", "collisions");
}

// [SECTION] Watch the best ------------------------------------------------------------------------

void StartWatch(App& app, App::Impl& m) {
  const exp::Run& run = app.Main().Run();
  if (run.History().empty()) return;
  exp::ControllerDef c;
  c.method = run.Experiment().method;
  c.params = run.Experiment().methodParams;
  c.motorDivisor = run.Experiment().evolution.motorDivisor;
  c.program = run.History().back().bestProgram;
  sim::WorldDef def = app.Main().World().ToDef();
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
