#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/fitness/fitness.h"
#include "core/gp/registry.h"
#include "core/viewer/detail/panels.h"
#include "core/viewer/plot.h"
#include "imgui.h"
#include "misc/cpp/imgui_stdlib.h"

namespace kgp::viewer {

bool BeginPanel(App::Impl& m, const char* name, bool* open, ImGuiWindowFlags flags) {
  auto it = m.layout.find(name);
  if (it != m.layout.end()) {
    const ImGuiCond cond = m.applyLayout ? ImGuiCond_Always : ImGuiCond_Appearing;
    ImGui::SetNextWindowPos(ImVec2(it->second.x, it->second.y), cond);
    ImGui::SetNextWindowSize(ImVec2(it->second.z, it->second.w), cond);
  }
  return ImGui::Begin(name, open, flags);
}

ImU32 MethodColor(const std::string& method, int index) {
  const gp::MethodInfo* info = gp::FindMethod(method);
  unsigned rgb = 0;
  if (!info || std::sscanf(info->colour, "#%6x", &rgb) != 1) return SeriesColor(index);
  return IM_COL32((rgb >> 16) & 0xff, (rgb >> 8) & 0xff, rgb & 0xff, 255);
}

void HelpMarker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

namespace {

const ImVec4 kErrorColour(1, 0.45f, 0.4f, 1), kWarningColour(1, 0.8f, 0.3f, 1);

void Tooltip(const char* text) {
  if (ImGui::IsItemHovered() && text) ImGui::SetTooltip("%s", text);
}

const char* const kSpeedNames[] = {"real time x 1", "x 10", "x 100", "x 1000", "turbo"};
static_assert(sizeof kSpeedNames / sizeof kSpeedNames[0] == kSpeedCount, "ORDER: Speed");

void DrawRunButtons(App& app) {
  if (ImGui::Button(app.Running() ? "Pause" : "Play", ImVec2(ImGui::GetFontSize() * 4, 0)))
    app.Running() ? app.Pause() : app.Play();
  Tooltip("Evolve on-line while the robot drives (shortcut: space).");
  ImGui::SameLine();
  if (ImGui::Button("Step")) app.Step(1);
  Tooltip("Pause and advance by one control step (shortcut: '.').");
  ImGui::SameLine();
  if (ImGui::Button("Reset")) app.Reset();
  Tooltip("Start the experiment again from generation 0, with the edited world and script (shortcut: 'r').");
  ImGui::SameLine();
  if (ImGui::Button("+10 gen")) app.RunGenerations(10);
  Tooltip("Evolve ten more generations as fast as possible, then pause.");
  int speed = static_cast<int>(app.GetSpeed());
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
  if (ImGui::Combo("speed", &speed, kSpeedNames, kSpeedCount)) app.SetSpeed(static_cast<Speed>(speed));
  Tooltip("Simulated time per wall-clock second; turbo evolves as fast as the frame budget allows.");
}

void DrawProgress(App& app) {
  const exp::Run& run = app.Main().Run();
  AppState s = app.State();
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "generation %d / %d", s.generation, run.Experiment().generations);
  ImGui::ProgressBar(static_cast<float>(run.GenerationProgress()), ImVec2(-1, 0), overlay);
  Tooltip("A generation is population/2 tournaments; the bar shows the current one.");
  ImGui::Text("best %.4g   avg %.4g   entropy %.3f", s.bestFitness, s.avgFitness, s.entropy);
  const double stepsPerGeneration = static_cast<double>(run.Experiment().evolution.population) / 2 *
                                    run.Experiment().evolution.tournament * run.Experiment().evolution.stepsPerEval;
  ImGui::TextDisabled("%.0f fps   %.0f steps/s   %.2f gen/s", s.fps, s.stepsPerSecond,
                      s.stepsPerSecond / stepsPerGeneration);
}

void DrawTools(App::Impl& m) {
  ImGui::TextUnformatted("Click in the world:");
  HelpMarker("Select to drag robots and objects (the run goes on in the edited world); the add tools "
             "place a new object where you click; Delete removes the object clicked. Right-drag pans, "
             "the wheel zooms.");
  for (int t = 0; t < kToolCount; ++t) {
    if (t % 3 != 0) ImGui::SameLine();
    if (ImGui::RadioButton(ToolName(static_cast<Tool>(t)), m.view.tool == static_cast<Tool>(t)))
      m.view.tool = static_cast<Tool>(t);
  }
  ImGui::Checkbox("IR rays", &m.style.sensorRays);
  ImGui::SameLine();
  ImGui::Checkbox("trace", &m.style.trace);
  ImGui::SameLine();
  ImGui::Checkbox("light", &m.style.lightFalloff);
}

}  // namespace

void DrawControls(App& app, App::Impl& m) {
  if (!BeginPanel(m, "Controls")) return ImGui::End();
  DrawRunButtons(app);
  DrawProgress(app);
  DrawTools(m);
  bool compare = app.Comparing();
  if (ImGui::Checkbox("Compare all methods", &compare)) app.SetCompare(compare);
  Tooltip("Run every GP method on the same task and seed, each with its own world and population.");
  if (m.status.empty()) return ImGui::End();
  if (!m.statusError) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.6f, 0.9f, 0.6f, 1));
    ImGui::TextWrapped("%s", m.status.c_str());
  } else {  // one line: the whole text is in the message window (DrawMessage)
    std::string headline = m.status.substr(0, m.status.find('\n'));
    if (!headline.empty() && headline.back() == ':') headline.pop_back();
    if (!m.messageOpen && ImGui::SmallButton("Show")) m.messageOpen = true;
    if (!m.messageOpen) ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::TextUnformatted(headline.c_str());
  }
  ImGui::PopStyleColor();
  ImGui::End();
}

// [SECTION] Messages ------------------------------------------------------------------------------

void DrawMessage(App::Impl& m) {
  if (!m.statusError || !m.messageOpen || m.status.empty()) return;
  const float em = ImGui::GetFontSize();
  const ImGuiIO& io = ImGui::GetIO();
  auto world = m.layout.find("World");
  const ImVec4 area = world != m.layout.end() ? world->second : ImVec4(0, 0, io.DisplaySize.x, io.DisplaySize.y);
  // Over the world, as wide as a few lines of diagnostics need (on a small screen, as the
  // screen allows, even if that covers the panels beside the world).
  const float wrap = std::max(em * 10, std::min(em * 46, io.DisplaySize.x - em * 3));
  const float half = wrap * 0.5f + em;
  const float centre = std::clamp(area.x + area.z * 0.5f, half, std::max(half, io.DisplaySize.x - half));
  ImGui::SetNextWindowPos(ImVec2(centre, area.y + em * 2.5f), ImGuiCond_Always, ImVec2(0.5f, 0));
  ImGui::SetNextWindowSizeConstraints(ImVec2(em * 12, 0), ImVec2(wrap + em * 2, io.DisplaySize.y * 0.6f));
  if (m.messageFocus) ImGui::SetNextWindowFocus();
  m.messageFocus = false;
  ImGui::SetNextWindowBgAlpha(1.0f);
  ImGui::PushStyleColor(ImGuiCol_TitleBg, ImVec4(0.45f, 0.12f, 0.1f, 1));
  ImGui::PushStyleColor(ImGuiCol_TitleBgActive, ImVec4(0.6f, 0.15f, 0.12f, 1));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("Message", &m.messageOpen, flags)) {
    ImGui::PushTextWrapPos(wrap);
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::TextUnformatted(m.status.c_str(), m.status.c_str() + m.status.size());
    ImGui::PopStyleColor();
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK")) m.messageOpen = false;
  }
  ImGui::End();
  ImGui::PopStyleColor(2);
}

// [SECTION] Experiment panel ----------------------------------------------------------------------

const char* ExperimentKeyTooltip(const std::string& key) {
  static const std::map<std::string, const char*> kTips = {
      {"population", "Individuals (programs) in the population."},
      {"tournament", "Individuals drawn per tournament; the two best breed, their children replace the two worst."},
      {"steps_per_eval", "Control steps each contestant drives the robot; its fitness is the mean over them."},
      {"generations", "Generations to run; a generation is population/2 tournaments."},
      {"motor_divisor", "A program's output is divided by this, then clamped to the motor range."},
      {"elitism", "The champion never loses a tournament (an improvement the paper proposes)."},
      {"measured_motors", "The script's m1, m2 are the wheel speeds the body really achieved, not the commands."},
      {"enabled", "Relocate a robot that has made no progress for a while."},
      {"seed", "Seeds every random choice: the same experiment and seed give the same run everywhere."},
  };  // a method's own keys are described by its parameter table (gp::FindParameter)
  auto it = kTips.find(key);
  return it == kTips.end() ? nullptr : it->second;
}

namespace {

// The tooltip of a key of the experiment panel's object: a method parameter's from its table.
using KeyTooltip = std::function<std::string(const std::string& key)>;

// One editable field per scalar of a JSON object; nested objects become tree nodes.
bool EditJsonObject(base::Json* object, const KeyTooltip& tooltipOf) {
  bool changed = false;
  for (auto it = object->begin(); it != object->end(); ++it) {
    const std::string& key = it.key();
    base::Json& v = it.value();
    const std::string tip = tooltipOf(key);
    ImGui::PushID(key.c_str());
    if (v.is_boolean()) {
      bool b = v.get<bool>();
      if (ImGui::Checkbox(key.c_str(), &b)) v = b, changed = true;
    } else if (v.is_number_integer()) {
      long long n = v.get<long long>();
      if (ImGui::InputScalar(key.c_str(), ImGuiDataType_S64, &n)) v = n, changed = true;
    } else if (v.is_number()) {
      double d = v.get<double>();
      if (ImGui::InputDouble(key.c_str(), &d, 0, 0, "%.6g")) v = d, changed = true;
    } else if (v.is_string()) {
      std::string s = v.get<std::string>();
      if (ImGui::InputText(key.c_str(), &s)) v = s, changed = true;
    } else if (v.is_object()) {
      if (ImGui::TreeNode(key.c_str())) {
        changed = EditJsonObject(&v, tooltipOf) || changed;
        ImGui::TreePop();
      }
    } else {
      ImGui::TextDisabled("%s: (%s)", key.c_str(), base::JsonTypeName(v).data());
    }
    Tooltip(tip.c_str());
    ImGui::PopID();
  }
  return changed;
}

// ExperimentKeyTooltip, else `fallback`.
KeyTooltip Tooltips(const char* fallback) {
  return [fallback](const std::string& key) {
    const char* tip = ExperimentKeyTooltip(key);
    return std::string(tip ? tip : fallback);
  };
}

// The method's parameter table says what each of its keys is.
KeyTooltip MethodTooltips(std::string method) {
  return [method](const std::string& key) {
    if (key == "name") return std::string("The GP method (choose it above).");
    const gp::ParamSpec* spec = gp::FindParameter(method, key);
    return spec ? gp::DescribeParameter(*spec) : std::string("A parameter of the method (docs/gp-methods.md).");
  };
}

void DrawPresets(App& app, App::Impl& m) {
  const std::vector<Preset>& presets = m.host.presets;
  std::string current = "(" + app.Main().Document().name + ")";  // loaded from elsewhere
  for (const Preset& p : presets)
    if (p.file == m.presetFile) current = exp::FileName(p.file);
  if (ImGui::BeginCombo("preset", current.c_str())) {
    for (const Preset& p : presets) {
      std::string label = exp::FileName(p.file);
      if (ImGui::Selectable(label.c_str(), p.file == m.presetFile)) app.LoadPreset(p.file);
    }
    ImGui::EndCombo();
  }
  Tooltip("Every experiment shipped in assets/experiments: a world, a task and a method.");
}

void DrawMethodChoice(App::Impl& m) {
  base::Json& method = m.draft["method"];
  std::string name = method.value("name", "tree");
  if (ImGui::BeginCombo("method", name.c_str())) {
    for (const gp::MethodInfo& info : gp::Methods()) {
      const bool selected = name == info.name;
      if (ImGui::Selectable(info.name, selected) && !selected) {
        method = info.defaults();
        method["name"] = info.name;
        m.draftDirty = true;
      }
      Tooltip(info.summary);
    }
    ImGui::EndCombo();
  }
  if (const gp::MethodInfo* info = gp::FindMethod(name)) Tooltip((std::string(info->title) + ": " + info->summary).c_str());
}

void ApplyDraft(App& app, App::Impl& m) {
  base::Diagnostics ds;
  app.LoadExperimentText(base::DumpJson(m.draft), m.presetFile, &ds);  // a refusal says why itself
}

void DrawFileButtons(App& app, App::Impl& m) {
  if (m.host.openFile && ImGui::Button("Open...")) m.host.openFile();
  Tooltip("Open an experiment (.json) to run it, or browse results: a run folder's stats.csv or the "
          "summary.json of `kgp report`.");
  if (m.host.saveFile) {
    if (m.host.openFile) ImGui::SameLine();
    if (ImGui::Button("Save experiment")) m.host.saveFile("experiment.json", app.ExperimentJson());
    Tooltip("The self-contained experiment (edited world and script included) as JSON.");
    ImGui::SameLine();
    if (ImGui::Button("Stats CSV")) m.host.saveFile("stats.csv", app.StatsCsv());
    Tooltip("One row per generation, the same columns and bytes as `kgp run` writes.");
    ImGui::SameLine();
    if (ImGui::Button("Best controller")) m.host.saveFile("best.json", app.BestControllerJson());
    Tooltip("The last generation's best program as a controller/1 file (see `kgp eval`).");
  }
  if (m.host.shareLink && ImGui::Button("Share link")) m.host.shareLink(app.ExperimentJson());
  Tooltip("A link that opens this exact experiment (world edits and script included) and seed.");
}

}  // namespace

void DrawExperimentPanel(App& app, App::Impl& m) {
  if (!BeginPanel(m, "Experiment")) return ImGui::End();
  DrawPresets(app, m);
  DrawFileButtons(app, m);
  ImGui::Separator();
  ImGui::TextDisabled("Changes apply when the run restarts.");
  ImGui::PushItemWidth(ImGui::GetFontSize() * 9);
  long long seed = m.draft.value("seed", 1LL);
  if (ImGui::InputScalar("seed", ImGuiDataType_S64, &seed)) m.draft["seed"] = seed, m.draftDirty = true;
  Tooltip(ExperimentKeyTooltip("seed"));
  DrawMethodChoice(m);
  if (ImGui::CollapsingHeader("Method parameters", ImGuiTreeNodeFlags_DefaultOpen))
    m.draftDirty = EditJsonObject(&m.draft["method"], MethodTooltips(m.draft["method"].value("name", ""))) || m.draftDirty;
  if (ImGui::CollapsingHeader("Evolution", ImGuiTreeNodeFlags_DefaultOpen))
    m.draftDirty = EditJsonObject(&m.draft["evolution"], Tooltips("An evolution parameter (docs/evolution.md).")) || m.draftDirty;
  if (ImGui::CollapsingHeader("Task parameters") && m.draft["task"].contains("params"))
    m.draftDirty = EditJsonObject(&m.draft["task"]["params"], Tooltips("A param of the fitness script.")) || m.draftDirty;
  ImGui::PopItemWidth();
  ImGui::BeginDisabled(!m.draftDirty);
  if (ImGui::Button("Apply and restart")) ApplyDraft(app, m);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Discard")) m.draft = exp::ResolvedExperimentJson(app.Main().Document()), m.draftDirty = false;
  constexpr std::size_t kShown = 50;  // a document can hold thousands of mistakes
  ImGui::PushTextWrapPos(0);
  for (std::size_t i = 0; i < std::min(kShown, m.loadDiagnostics.size()); ++i) {
    const base::Diagnostic& d = m.loadDiagnostics[i];
    ImGui::TextColored(d.severity == base::Severity::kError ? kErrorColour : kWarningColour,
                       "%s", base::FormatDiagnostic("experiment", d).c_str());
  }
  ImGui::PopTextWrapPos();
  if (m.loadDiagnostics.size() > kShown) ImGui::TextDisabled("... and %zu more", m.loadDiagnostics.size() - kShown);
  ImGui::End();
}

// [SECTION] Fitness editor ------------------------------------------------------------------------

void DrawFitnessEditor(App& app, App::Impl& m) {
  if (!BeginPanel(m, "Fitness function")) return ImGui::End();
  const float diagH = ImGui::GetTextLineHeightWithSpacing() * (2.5f + std::min<std::size_t>(4, m.fitnessDiagnostics.size()));
  if (ImGui::InputTextMultiline("##script", &m.fitnessText, ImVec2(-1, std::max(60.0f, ImGui::GetContentRegionAvail().y - diagH)),
                                ImGuiInputTextFlags_AllowTabInput)) {
    fitness::Program probe;
    m.fitnessDiagnostics.clear();
    m.fitnessCompiles = CheckText(m.fitnessText, &m.fitnessDiagnostics) &&
                        fitness::Compile(m.fitnessText, app.Main().Document().task.params, &probe, &m.fitnessDiagnostics);
  }
  const bool modified = m.fitnessText != m.appliedFitness;
  ImGui::BeginDisabled(!modified || !m.fitnessCompiles);
  if (ImGui::Button("Apply")) {
    base::Diagnostics ds;
    if (!app.ApplyFitness(m.fitnessText, &ds)) m.fitnessDiagnostics = ds;
  }
  ImGui::EndDisabled();
  Tooltip("The running evolution uses the new fitness from the next step (the paper: fitness functions "
          "can be modified at run time).");
  ImGui::SameLine();
  ImGui::BeginDisabled(!modified);
  if (ImGui::Button("Revert")) m.fitnessText = m.appliedFitness, m.fitnessDiagnostics.clear(), m.fitnessCompiles = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextDisabled(!modified ? "in force" : m.fitnessCompiles ? "compiles; not applied" : "does not compile");
  HelpMarker("Inputs: m1 m2 (motors), s0..s7 (IR), l0..l7 (light), collided, speed, x, y, heading. "
             "See docs/fitness-language.md.");
  ImGui::PushTextWrapPos(0);
  for (const base::Diagnostic& d : m.fitnessDiagnostics)
    ImGui::TextColored(d.severity == base::Severity::kError ? kErrorColour : kWarningColour,
                       "%d:%d: %s", d.line, d.column, d.message.c_str());
  ImGui::PopTextWrapPos();
  ImGui::End();
}

// [SECTION] World and inspector -------------------------------------------------------------------

void DrawWorldWindow(App& app, App::Impl& m) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(2, 2));
  const bool open = BeginPanel(m, "World", nullptr, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PopStyleVar();
  if (open) {
    WorldViewStyle style = m.style;
    if (app.GetSpeed() == Speed::kTurbo && app.Running()) style.sensorRays = style.trace = false;  // lighter
    m.view.Draw("##world", app.Main().World(), &app.Main(), ImVec2(-1, -1), style);
    if (!m.view.notice.empty()) app.Notify(m.view.notice, true), m.view.notice.clear();
  }
  ImGui::End();
}

namespace {

void DrawRobotInspector(const sim::RobotState& r, int index) {
  ImGui::Text("Robot %d%s at (%.0f, %.0f) mm, heading %.0f deg", index, index == 0 ? " (evolved)" : "", r.pose.pos.x,
              r.pose.pos.y, r.pose.heading * 57.29577951308232);
  ImGui::Text("motors  m1 %.1f  m2 %.1f   distance %.0f mm   collisions %lld", r.command.left, r.command.right,
              r.distance, static_cast<long long>(r.collisions));
  if (!ImGui::BeginTable("sensors", 9, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) return;
  ImGui::TableNextColumn();
  ImGui::TextDisabled("sensor");
  for (int i = 0; i < 8; ++i) ImGui::TableNextColumn(), ImGui::TextDisabled("%d", i);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("IR s");
  for (int i = 0; i < 8; ++i) ImGui::TableNextColumn(), ImGui::Text("%4d", r.sensors.ir[i]);
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("light l");
  for (int i = 0; i < 8; ++i) ImGui::TableNextColumn(), ImGui::Text("%4d", r.sensors.light[i]);
  ImGui::EndTable();
}

void DrawObjectInspector(App& app, App::Impl& m, const sim::ObjectDef& o) {
  ImGui::Text("%s at (%.0f, %.0f) mm", sim::ObjectTypeName(o.type), o.pos.x, o.pos.y);
  float angle = static_cast<float>(o.angle);
  if (sim::IsRectangle(o.type) && ImGui::SliderFloat("angle", &angle, -180, 180, "%.0f deg"))
    app.Main().MoveObject(m.view.selection.object, o.pos, angle);
  if (ImGui::Button("Delete object")) {
    app.Main().RemoveObject(m.view.selection.object);
    m.view.selection = {};
  }
}

}  // namespace

void DrawInspector(App& app, App::Impl& m) {
  if (m.compare) return;
  if (!BeginPanel(m, "Inspector")) return ImGui::End();
  const sim::World& world = app.Main().World();
  Selection& sel = m.view.selection;
  if (sel.robot >= 0 && static_cast<std::size_t>(sel.robot) < world.RobotCount()) {
    DrawRobotInspector(world.Robot(world.RobotAt(static_cast<std::size_t>(sel.robot))), sel.robot);
  } else if (sel.HasObject() && world.FindObject(sel.object)) {
    DrawObjectInspector(app, m, *world.FindObject(sel.object));
  } else {
    sel = {};
    ImGui::TextDisabled("Click a robot to see its 16 sensor values and motor commands live, or an object to edit it.");
  }
  ImGui::End();
}

// [SECTION] Plots ---------------------------------------------------------------------------------

namespace {

// One plot of the columns `names` (exp::StatsColumns() names), legends from the table.
void PlotColumns(const StatsSeries& series, const char* title, const std::vector<const char*>& names) {
  std::vector<PlotSeries> lines;
  int colour = 0;
  for (const char* name : names) {
    const int c = exp::StatsColumnIndex(name);
    const std::vector<double>& v = series.Column(c);
    lines.push_back({exp::StatsColumns()[static_cast<std::size_t>(c)].label, v.data(), v.size(), SeriesColor(colour++)});
  }
  Plot(title, title, lines.data(), static_cast<int>(lines.size()), ImVec2(-1, ImGui::GetFontSize() * 10));
}

// Columns drawn together, always; every other column gets a plot of its own once it is used.
struct PlotGroup {
  const char* title;
  std::vector<const char*> names;
};
const std::vector<PlotGroup>& PlotGroups() {
  static const std::vector<PlotGroup> kGroups = {{"Fitness", {"best_fitness", "avg_fitness"}},
                                                 {"Entropy", {"entropy"}},
                                                 {"Program size", {"avg_size", "avg_sc", "avg_ec"}},
                                                 {"Collisions", {"collisions"}}};
  return kGroups;
}

}  // namespace

void DrawPlots(App& app, App::Impl& m) {
  if (!BeginPanel(m, "Plots")) return ImGui::End();
  if (m.compare) {
    DrawComparePlots(app, m);
    return ImGui::End();
  }
  m.series.Sync(app.Main().Run().History());
  if (m.series.Rows() == 0) ImGui::TextDisabled("Plots grow as generations finish.");
  DrawStatsPlots(m.series);
  ImGui::End();
}

void DrawStatsPlots(const StatsSeries& series) {
  const std::vector<exp::StatsColumn>& columns = exp::StatsColumns();
  std::vector<bool> grouped(columns.size(), false);
  for (const PlotGroup& g : PlotGroups()) {
    PlotColumns(series, g.title, g.names);
    for (const char* name : g.names) grouped[static_cast<std::size_t>(exp::StatsColumnIndex(name))] = true;
  }
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (!grouped[c] && series.Used(static_cast<int>(c))) PlotColumns(series, columns[c].label, {columns[c].name});
  if (ImGui::CollapsingHeader("What the columns mean"))
    for (const exp::StatsColumn& c : columns) ImGui::BulletText("%s: %s", c.label, c.tooltip);
}

// [SECTION] Results -------------------------------------------------------------------------------

void DrawResultsWindow(App::Impl& m) {
  if (m.resultsFocus) ImGui::SetNextWindowFocus();
  m.resultsFocus = false;
  ImGui::SetNextWindowBgAlpha(1.0f);  // it covers the run's windows: nothing should show through
  if (BeginPanel(m, "Results", &m.resultsOpen)) m.results->Draw();
  ImGui::End();
}

// [SECTION] Program -------------------------------------------------------------------------------

void DrawProgram(App& app, App::Impl& m) {
  if (!BeginPanel(m, "Program")) return ImGui::End();
  const exp::Run& run = app.Main().Run();
  if (run.History().empty()) {
    ImGui::TextDisabled("The best program appears after the first generation.");
    return ImGui::End();
  }
  const exp::Stats& last = run.History().back();
  ImGui::Text("Champion of generation %d (%s)", last.generation, run.Experiment().method.c_str());
  HelpMarker("The individual with the best mean fitness over its own evaluations, with the functions, "
             "modules or ADFs it uses.");
  if (ImGui::Button("Watch the best")) app.WatchBest();
  Tooltip("Run this program alone in a copy of the current world.");
  ImGui::SameLine();
  if (ImGui::Button("Copy")) ImGui::SetClipboardText(last.bestProgram.c_str());
  ImGui::BeginChild("##program", ImVec2(-1, -1), true);
  ImGui::TextWrapped("%s", last.bestProgram.c_str());
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace kgp::viewer
