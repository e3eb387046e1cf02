#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iterator>
#include <limits>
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
  const char* id = std::strstr(name, "###");  // a title that changes keeps its window's place
  auto it = m.layout.find(id ? id + 3 : name);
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

void WrappedText(const std::string& text) {
  ImGui::PushTextWrapPos(0);
  ImGui::TextUnformatted(text.c_str(), text.c_str() + text.size());
  ImGui::PopTextWrapPos();
}

void Caption(const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  WrappedText(text);
  ImGui::PopStyleColor();
}

namespace {

const ImVec4 kErrorColour(1, 0.45f, 0.4f, 1), kWarningColour(1, 0.8f, 0.3f, 1);

// SameLine if an item `width` pixels wide still fits on the current line, else a new line.
void SameLineIfFits(float width) {
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float end = ImGui::GetItemRectMax().x + spacing + width;
  if (end <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) ImGui::SameLine();
}

// A checkbox placed after the previous item if it fits there.
bool FlowCheckbox(const char* label, bool* value) {
  SameLineIfFits(ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x);
  return ImGui::Checkbox(label, value);
}

// A button placed after the previous item if it fits there.
bool FlowButton(const char* label) {
  SameLineIfFits(ImGui::CalcTextSize(label, nullptr, true).x + ImGui::GetStyle().FramePadding.x * 2);
  return ImGui::Button(label);
}

void Tooltip(const char* text) {
  if (ImGui::IsItemHovered() && text) ImGui::SetTooltip("%s", text);
}

const char* const kSpeedNames[] = {"real time x 1", "x 10", "x 100", "x 1000", "turbo"};
static_assert(sizeof kSpeedNames / sizeof kSpeedNames[0] == kSpeedCount, "ORDER: Speed");

void DrawRunButtons(App& app) {
  if (ImGui::Button("Step")) app.Step(1);
  Tooltip("Pause and advance by one control step (shortcut: '.').");
  ImGui::SameLine();
  if (ImGui::Button("Reset")) app.Reset();
  Tooltip("Start the experiment again from generation 0, with the edited world and script (shortcut: 'r').");
  ImGui::SameLine();
  if (ImGui::Button("+10 gen")) app.RunGenerations(10);
  Tooltip("Evolve ten more generations as fast as possible, then pause.");
  ImGui::SameLine();
  int speed = static_cast<int>(app.GetSpeed());
  ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 3.2f);
  if (ImGui::Combo("speed", &speed, kSpeedNames, kSpeedCount)) app.SetSpeed(static_cast<Speed>(speed));
  Tooltip("Simulated time per wall-clock second; turbo evolves as fast as the frame budget allows.");
}

// The evolution's pace, as a tooltip of the progress bar (the line before).
void ProgressTooltip(const exp::Run& lead, const AppState& s) {
  if (!ImGui::IsItemHovered()) return;
  const exp::EvolutionParams& e = lead.Experiment().evolution;
  const double stepsPerGeneration = static_cast<double>(e.population) / 2 * e.tournament * e.stepsPerEval;
  ImGui::SetTooltip("A generation is population/2 tournaments (%.0f control steps); the bar shows the current one.\n"
                    "%.0f fps   %.0f control steps/s   %.2f generations/s",
                    stepsPerGeneration, s.fps, s.stepsPerSecond, s.stepsPerSecond / stepsPerGeneration);
}

// The progress of the run the controls count in: the main run's, or in compare mode the
// slowest method's.
void DrawProgress(App& app, App::Impl& m) {
  const exp::Run* lead = &app.Main().Run();
  if (m.compare && !m.compareRuns.empty()) {
    lead = &m.compareRuns.front()->session.Run();
    for (const auto& c : m.compareRuns)
      if (c->session.Run().Generation() < lead->Generation()) lead = &c->session.Run();
  }
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "%d of %d generations done", lead->Generation(), lead->Experiment().generations);
  ImGui::ProgressBar(static_cast<float>(lead->GenerationProgress()), ImVec2(-1, 0), overlay);
  ProgressTooltip(*lead, app.State());
  if (m.compare) {
    Caption(std::to_string(m.compareRuns.size()) + " methods side by side: their numbers are in the Compare window.");
  } else {
    AppState s = app.State();
    char numbers[128];
    std::snprintf(numbers, sizeof numbers, "best %.4g   average %.4g   diversity %.3f", s.bestFitness, s.avgFitness, s.entropy);
    WrappedText(numbers);
    Tooltip("Fitness of the last generation's champion and the population's average; diversity is the "
            "population's entropy (0: every program scores alike).");
  }
}

// The text size, for projectors and large rooms.
void DrawTextSize(App& app) {
  static const char* const kTextScaleNames[] = {"text 100 %", "text 125 %", "text 150 %", "text 200 %"};
  static_assert(sizeof kTextScaleNames / sizeof kTextScaleNames[0] == std::size(kTextScales), "ORDER: kTextScales");
  int current = 0;
  for (std::size_t i = 0; i < std::size(kTextScales); ++i)
    if (app.TextScale() == kTextScales[i]) current = static_cast<int>(i);
  const float width = ImGui::CalcTextSize(kTextScaleNames[3]).x + ImGui::GetFrameHeight() + ImGui::GetStyle().FramePadding.x * 2;
  SameLineIfFits(width);
  ImGui::SetNextItemWidth(width);
  if (ImGui::Combo("##text size", &current, kTextScaleNames, static_cast<int>(std::size(kTextScales))))
    app.SetTextScale(kTextScales[current]);
  Tooltip("Larger text for a projector; on a narrow screen the windows are shown one at a time.");
}

}  // namespace

/// The World window's tool bar: what a click does, what the view draws, the text size.
void DrawWorldTools(App& app, App::Impl& m) {
  int tool = static_cast<int>(m.view.tool);
  const char* names[kToolCount];
  for (int t = 0; t < kToolCount; ++t) names[t] = ToolName(static_cast<Tool>(t));
  ImGui::SetNextItemWidth(ImGui::CalcTextSize("Add light box").x + ImGui::GetFrameHeight() + ImGui::GetStyle().FramePadding.x * 2);
  if (ImGui::Combo("click", &tool, names, kToolCount)) m.view.tool = static_cast<Tool>(tool);
  Tooltip("Select to drag robots and objects (the run goes on in the edited world); the add tools "
          "place a new object where you click; Delete removes the object clicked. Right-drag pans, "
          "the wheel zooms.");
  FlowCheckbox("senses", &m.style.sensorRays);
  Tooltip("What the robot senses: its 8 infrared sensors as red rays, longer and brighter the nearer an "
          "obstacle; its 8 light sensors as yellow bars, longer the brighter the light.");
  FlowCheckbox("motors", &m.style.motorArrows);
  Tooltip("Each wheel's command as an arrow: forwards or backwards, longer the faster.");
  FlowCheckbox("trace", &m.style.trace);
  FlowCheckbox("light", &m.style.lightFalloff);
  DrawTextSize(app);
}

void DrawControls(App& app, App::Impl& m) {
  DrawRunButtons(app);
  DrawProgress(app, m);
  bool compare = app.Comparing();
  if (ImGui::Checkbox("Compare all methods", &compare)) {
    if (compare) app.SetCompare(true);
    else m.confirmLeaveCompare = true;  // asked first: leaving ends the runs
  }
  Tooltip("Run every GP method on the same task and seed, each with its own world and population.");
  if (m.status.empty()) return;
  if (!m.statusError) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.6f, 0.9f, 0.6f, 1));
    ImGui::TextWrapped("%s", m.status.c_str());
  } else {  // one line: the whole text is in the message window (DrawMessage)
    std::string headline = m.status.substr(0, m.status.find('\n'));
    if (!headline.empty() && headline.back() == ':') headline.pop_back();
    if (!m.messageOpen && ImGui::SmallButton("Show")) m.messageOpen = true;
    if (!m.messageOpen) ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::TextWrapped("%s", headline.c_str());
  }
  ImGui::PopStyleColor();
}

// [SECTION] Narrow displays ----------------------------------------------------------------------

float NarrowViewsHeight() { return ImGui::GetFrameHeight() + ImGui::GetStyle().WindowPadding.y * 2; }

void DrawNarrowViews(App& app, App::Impl& m) {
  static const char* const kNarrowViewNames[] = {"Lesson", "World", "Plots", "Program", "Experiment"};
  static_assert(sizeof kNarrowViewNames / sizeof kNarrowViewNames[0] == static_cast<int>(NarrowView::kCount),
                "ORDER: NarrowView");
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, NarrowViewsHeight()));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("##views", nullptr, flags)) {
    for (int v = 0; v < static_cast<int>(NarrowView::kCount); ++v) {
      if (v > 0) ImGui::SameLine();
      const bool current = m.narrowView == static_cast<NarrowView>(v);
      if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
      if (ImGui::Button(kNarrowViewNames[v])) m.narrowView = static_cast<NarrowView>(v);
      if (current) ImGui::PopStyleColor();
    }
    ImGui::SameLine();
    if (ImGui::SmallButton(app.Running() ? "||" : ">")) app.Running() ? app.Pause() : app.Play();
  }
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

// One editable field per scalar of a JSON object (but the keys `hidden` names); nested objects
// become tree nodes.
bool EditJsonObject(base::Json* object, const KeyTooltip& tooltipOf, const std::function<bool(const std::string&)>& hidden = {}) {
  bool changed = false;
  for (auto it = object->begin(); it != object->end(); ++it) {
    const std::string& key = it.key();
    base::Json& v = it.value();
    if (hidden && hidden(key)) continue;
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
        changed = EditJsonObject(&v, tooltipOf, hidden) || changed;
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

// The presets by their experiments' names ("obstacle avoidance, tree GP"); the file names
// show in each entry's tooltip.
void DrawPresets(App& app, App::Impl& m) {
  const std::vector<Preset>& presets = m.host.presets;
  std::string current = "(" + app.Main().Document().name + ")";  // loaded from elsewhere
  for (std::size_t i = 0; i < presets.size(); ++i)
    if (presets[i].file == m.presetFile) current = m.presetLabels[i];
  if (ImGui::BeginCombo("preset", current.c_str())) {
    for (std::size_t i = 0; i < presets.size(); ++i) {
      ImGui::PushID(static_cast<int>(i));
      if (ImGui::Selectable(m.presetLabels[i].c_str(), presets[i].file == m.presetFile)) app.LoadPreset(presets[i].file);
      Tooltip(presets[i].file.c_str());
      ImGui::PopID();
    }
    ImGui::EndCombo();
  }
  Tooltip("Every experiment shipped in assets/experiments: a world, a task and a method.");
}

void DrawMethodChoice(App::Impl& m) {
  base::Json& method = m.draft["method"];
  std::string name = method.value("name", "tree");
  const gp::MethodInfo* current = gp::FindMethod(name);
  if (ImGui::BeginCombo("method", current ? current->plainName : name.c_str())) {
    for (const gp::MethodInfo& info : gp::Methods()) {
      const bool selected = name == info.name;
      if (ImGui::Selectable(info.plainName, selected) && !selected) {
        method = info.defaults();
        method["name"] = info.name;
        m.draftDirty = true;
      }
      Tooltip(info.summary);
    }
    ImGui::EndCombo();
  }
  if (const gp::MethodInfo* info = gp::FindMethod(name)) {
    Tooltip((std::string(info->plainName) + ": " + info->summary).c_str());
    Caption(info->summary);
  }
}

// The edits of the draft against the experiment in force, as "path: old -> new" lines.
void DiffJson(const base::Json& now, const base::Json& draft, const std::string& path, std::vector<std::string>* out) {
  if (draft.is_object() && now.is_object()) {
    for (auto it = draft.begin(); it != draft.end(); ++it)
      DiffJson(now.contains(it.key()) ? now[it.key()] : base::Json(), it.value(), path.empty() ? it.key() : path + "." + it.key(), out);
    return;
  }
  if (now != draft) out->push_back(path + ": " + (now.is_null() ? "(none)" : now.dump()) + " -> " + draft.dump());
}

// Pending edits, with Apply and restart beside them; the experiment in force is unchanged.
void DrawPending(App& app, App::Impl& m) {
  if (!m.draftDirty) return;
  std::vector<std::string> edits;
  DiffJson(exp::ResolvedExperimentJson(app.Main().Document()), m.draft, "", &edits);
  if (edits.empty()) return void(m.draftDirty = false);
  ImGui::PushStyleColor(ImGuiCol_ChildBg, ImVec4(0.32f, 0.26f, 0.08f, 1));
  const float lines = static_cast<float>(std::min<std::size_t>(edits.size(), 3) + 2);
  ImGui::BeginChild("##pending", ImVec2(-1, ImGui::GetTextLineHeightWithSpacing() * lines + ImGui::GetFrameHeightWithSpacing()), true);
  ImGui::TextUnformatted("Not applied yet (the run goes on as it was):");
  for (std::size_t i = 0; i < std::min<std::size_t>(edits.size(), 3); ++i) ImGui::BulletText("%s", edits[i].c_str());
  if (edits.size() > 3) ImGui::TextDisabled("... and %zu more", edits.size() - 3);
  if (ImGui::Button("Apply and restart")) app.ApplyDraft();
  ImGui::SameLine();
  if (ImGui::Button("Discard")) app.DiscardDraft();
  ImGui::EndChild();
  ImGui::PopStyleColor();
}

void DrawFileButtons(App& app, App::Impl& m) {
  if (m.host.openFile && ImGui::Button("Open...")) m.host.openFile();
  Tooltip("Open an experiment (.json) to run it, or browse results: a run folder's stats.csv or the "
          "summary.json of `kgp report`.");
  if (m.host.saveFile) {
    if (FlowButton("Save experiment")) m.host.saveFile("experiment.json", app.ExperimentJson());
    Tooltip("The self-contained experiment (edited world and script included) as JSON.");
    if (m.compare) {
      if (FlowButton("Comparison CSV")) ExportComparison(app, m);
      Tooltip("Every method's statistics, one row per method and generation, and the experiment.");
    } else {
      if (FlowButton("Stats CSV")) m.host.saveFile("stats.csv", app.StatsCsv());
      Tooltip("One row per generation, the same columns and bytes as `kgp run` writes.");
    }
    if (FlowButton("Best controller")) m.host.saveFile("best.json", app.BestControllerJson());
    Tooltip("The last generation's best program as a controller/1 file (see `kgp eval`).");
  }
  if (m.host.shareLink && FlowButton("Share link")) m.host.shareLink(app.ExperimentJson());
  Tooltip("A link that opens this exact experiment (world edits and script included) and seed.");
}

}  // namespace

void DrawExperimentPanel(App& app, App::Impl& m) {
  if (!BeginPanel(m, "Experiment")) return ImGui::End();
  if (ImGui::BeginTabBar("##experiment")) {
    if (ImGui::BeginTabItem("Settings")) {
      DrawSettings(app, m);
      ImGui::EndTabItem();
    }
    const ImGuiTabItemFlags fitnessFlags = m.showFitness ? ImGuiTabItemFlags_SetSelected : 0;
    m.showFitness = false;
    if (ImGui::BeginTabItem("Fitness function", nullptr, fitnessFlags)) {
      DrawFitnessTab(app, m);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

void DrawSettings(App& app, App::Impl& m) {
  DrawPresets(app, m);
  DrawFileButtons(app, m);
  ImGui::Separator();
  DrawPending(app, m);
  if (!m.draftDirty) {
    Caption("Changes below apply when you press Apply and restart.");
  }
  ImGui::PushItemWidth(ImGui::GetFontSize() * 9);
  long long seed = m.draft.value("seed", 1LL);
  if (ImGui::InputScalar("seed", ImGuiDataType_S64, &seed)) m.draft["seed"] = seed, m.draftDirty = true;
  Tooltip(ExperimentKeyTooltip("seed"));
  DrawMethodChoice(m);
  if (ImGui::CollapsingHeader("Method parameters", ImGuiTreeNodeFlags_DefaultOpen))
    m.draftDirty = EditJsonObject(&m.draft["method"], MethodTooltips(m.draft["method"].value("name", "")),
                                  [](const std::string& key) { return key == "name"; }) ||  // the combo above
                   m.draftDirty;
  if (ImGui::CollapsingHeader("Evolution", ImGuiTreeNodeFlags_DefaultOpen))
    m.draftDirty = EditJsonObject(&m.draft["evolution"], Tooltips("An evolution parameter (docs/evolution.md).")) || m.draftDirty;
  if (ImGui::CollapsingHeader("Task parameters") && m.draft["task"].contains("params"))
    m.draftDirty = EditJsonObject(&m.draft["task"]["params"], Tooltips("A param of the fitness script.")) || m.draftDirty;
  ImGui::PopItemWidth();
  constexpr std::size_t kShown = 50;  // a document can hold thousands of mistakes
  ImGui::PushTextWrapPos(0);
  for (std::size_t i = 0; i < std::min(kShown, m.loadDiagnostics.size()); ++i) {
    const base::Diagnostic& d = m.loadDiagnostics[i];
    ImGui::TextColored(d.severity == base::Severity::kError ? kErrorColour : kWarningColour,
                       "%s", base::FormatDiagnostic("experiment", d).c_str());
  }
  ImGui::PopTextWrapPos();
  if (m.loadDiagnostics.size() > kShown) ImGui::TextDisabled("... and %zu more", m.loadDiagnostics.size() - kShown);
}

// [SECTION] Fitness editor ------------------------------------------------------------------------

// The tab: the editor, or (while the large window is open) a way back to it.
void DrawFitnessTab(App& app, App::Impl& m) {
  if (m.fitnessLarge) {
    Caption("The script is open in the large Fitness function window.");
    if (ImGui::Button("Edit here")) m.fitnessLarge = false;
    return;
  }
  if (ImGui::SmallButton("Large window")) m.fitnessLarge = true;
  Tooltip("Edit the script in a window over the world, wide enough for its lines.");
  DrawFitnessEditor(app, m);
}

void DrawLargeFitnessEditor(App& app, App::Impl& m) {
  if (!m.fitnessLarge) return;
  if (BeginPanel(m, "Fitness function", &m.fitnessLarge)) DrawFitnessEditor(app, m);
  ImGui::End();
}

void DrawFitnessEditor(App& app, App::Impl& m) {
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
}

// [SECTION] World and inspector -------------------------------------------------------------------

void DrawWorldWindow(App& app, App::Impl& m) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(2, 2));
  const bool open = BeginPanel(m, "World", nullptr, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PopStyleVar();
  if (open) {
    DrawWorldTools(app, m);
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
    Caption("Click a robot to see its 16 sensor values and motor commands live, or an object to edit it.");
  }
  ImGui::End();
}

// [SECTION] Plots ---------------------------------------------------------------------------------

namespace {

// Columns drawn together, always, under a plain title and a one-line caption; every other
// column gets a plot of its own once it is used.
struct PlotGroup {
  const char* title;
  const char* caption;
  std::vector<const char*> names;
  bool smooth;  // noisy per-generation values: a moving average over them
  double yMin = kAutoRange, yMax = kAutoRange;  // a fixed y range (behaviour types 1-3)
};
const std::vector<PlotGroup>& PlotGroups() {
  static const std::vector<PlotGroup> kGroups = {
      {"How good the programs are (fitness)",
       "Higher is better. Best: the generation's champion; average: the whole population.",
       {"best_fitness", "avg_fitness"}, true},
      {"How often the robot touched something",
       "Control steps of the generation in which the robot touched an obstacle. Lower is better.",
       {"collisions"}, true},
      {"Champion's behaviour type", "1 blind, 2 reactive, 3 purposeful (on the test world; docs/behaviour.md).",
       {"behaviour"}, false, 0.5, 3.5},
      {"How varied the population is (entropy)",
       "0 when every program scores alike; falls as the population converges.", {"entropy"}, false},
      {"How big the programs are", "Average nodes (size), structural (SC) and evaluational (EC) complexity.",
       {"avg_size", "avg_sc", "avg_ec"}, false},
  };
  return kGroups;
}

// The behaviour column as a step line: each classification holds until the next, nothing
// before the first (0 in the column means "not classified after this generation").
std::vector<double> HeldBehaviour(const std::vector<double>& column) {
  std::vector<double> held(column.size(), std::numeric_limits<double>::quiet_NaN());
  double last = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < column.size(); ++i) held[i] = last = column[i] > 0 ? column[i] : last;
  return held;
}

// One plot of a group. Series with exactly the same values are one line, labelled with every
// name ("size = SC = EC"), and the caption says so.
void PlotGroupColumns(const StatsSeries& series, const PlotGroup& g) {
  std::vector<std::vector<double>> values;
  std::vector<std::string> labels;
  for (const char* name : g.names) {
    const int c = exp::StatsColumnIndex(name);
    std::vector<double> v = std::string(name) == "behaviour" ? HeldBehaviour(series.Column(c)) : series.Column(c);
    const std::string label = exp::StatsColumns()[static_cast<std::size_t>(c)].label;
    auto same = std::find(values.begin(), values.end(), v);
    if (same != values.end() && !v.empty()) labels[static_cast<std::size_t>(same - values.begin())] += " = " + label;
    else values.push_back(std::move(v)), labels.push_back(label);
  }
  std::vector<PlotSeries> lines;
  for (std::size_t i = 0; i < values.size(); ++i) {
    lines.push_back({labels[i].c_str(), values[i].data(), values[i].size(), SeriesColor(static_cast<int>(i))});
    lines.back().smooth = g.smooth;
  }
  Plot(g.title, g.title, lines.data(), static_cast<int>(lines.size()), ImVec2(-1, ImGui::GetFontSize() * 9), g.yMin, g.yMax);
  Caption(std::string(g.caption) + (values.size() < g.names.size() ? " Equal lines are drawn once." : ""));
}

void PlotColumn(const StatsSeries& series, const exp::StatsColumn& column) {
  const std::vector<double>& v = series.Column(exp::StatsColumnIndex(column.name));
  PlotSeries line{column.label, v.data(), v.size(), SeriesColor(0)};
  Plot(column.label, column.label, &line, 1, ImVec2(-1, ImGui::GetFontSize() * 8));
  Caption(column.tooltip);
}

}  // namespace

void DrawPlots(App& app, App::Impl& m) {
  if (!BeginPanel(m, "Plots")) return ImGui::End();
  if (m.compare) {
    DrawComparePlots(app, m);
    return ImGui::End();
  }
  m.series.Sync(app.Main().Run().History());
  if (m.series.Rows() == 0) Caption("Plots grow as generations finish.");
  DrawStatsPlots(m.series);
  ImGui::End();
}

void DrawStatsPlots(const StatsSeries& series) {
  const std::vector<exp::StatsColumn>& columns = exp::StatsColumns();
  std::vector<bool> grouped(columns.size(), false);
  for (const PlotGroup& g : PlotGroups()) {
    const bool classified = g.names.front() != std::string("behaviour") || series.Used(exp::StatsColumnIndex("behaviour"));
    if (classified) PlotGroupColumns(series, g);
    for (const char* name : g.names) grouped[static_cast<std::size_t>(exp::StatsColumnIndex(name))] = true;
  }
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (!grouped[c] && series.Used(static_cast<int>(c))) PlotColumn(series, columns[c]);
  if (ImGui::CollapsingHeader("What the columns mean")) {
    ImGui::PushTextWrapPos(0);
    for (const exp::StatsColumn& c : columns) ImGui::BulletText("%s: %s", c.label, c.tooltip);
    ImGui::PopTextWrapPos();
  }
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

std::string BehaviourLine(const exp::Run& run) {
  const exp::TaskKind task = run.Experiment().task.behaviour;
  if (task == exp::TaskKind::kNone || run.Experiment().classifyEvery <= 0) return "";
  const std::vector<exp::Stats>& h = run.History();
  auto it = std::find_if(h.rbegin(), h.rend(), [](const exp::Stats& s) { return s.behaviour > 0; });
  if (it == h.rend()) return "Behaviour: the champion's type is measured every " + std::to_string(run.Experiment().classifyEvery) +
                             " generations, on the test world.";
  return "Behaviour: Type " + std::to_string(it->behaviour) + ", " + exp::BehaviourTypeWords(task, it->behaviour) +
         " (champion of generation " + std::to_string(it->generation) + ", on the test world)";
}

void DrawProgram(App& app, App::Impl& m) {
  if (!BeginPanel(m, "Program")) return ImGui::End();
  const exp::Run& run = ShownSession(app, m).Run();
  if (m.compare) {
    Caption("Compare mode: the run selected in the Compare window (click a header there).");
  }
  if (run.History().empty()) {
    Caption("The best program appears after the first generation.");
    return ImGui::End();
  }
  const exp::Stats& last = run.History().back();
  const gp::MethodInfo* method = gp::FindMethod(run.Experiment().method);
  ImGui::Text("Champion of generation %d (%s)", last.generation, method ? method->plainName : run.Experiment().method.c_str());
  HelpMarker("The individual with the best mean fitness over its own evaluations, with the functions, "
             "modules or ADFs it uses.");
  const std::string behaviour = BehaviourLine(run);
  if (!behaviour.empty()) {
    WrappedText(behaviour);
  }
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
