#include "core/viewer/app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <string_view>

#include "core/base/det_math.h"
#include "core/base/json.h"
#include "core/base/utf8.h"
#include "core/gp/registry.h"
#include "core/viewer/detail/app_impl.h"
#include "core/viewer/detail/panels.h"
#include "imgui.h"

namespace kgp::viewer {
namespace {

// Real-time multiples of the speed settings (turbo: as fast as the frame budget allows).
const double kSpeedFactor[] = {1, 10, 100, 1000, 0};
static_assert(sizeof kSpeedFactor / sizeof kSpeedFactor[0] == kSpeedCount, "ORDER: Speed");

constexpr double kFrameBudget = 0.012;       // seconds of evolution per frame at × N speeds
constexpr double kTurboBudget = 0.008;        // turbo: evolution per frame (a 60 Hz frame is 16.7 ms)
constexpr double kTurboRenderBudget = 0.003;  // ... in the frames that are rendered
constexpr int kChunkSteps = 64;              // control steps between clock checks
constexpr double kTurboRenderInterval = 0.25;  // turbo redraws at most this often (and on input) ...
constexpr double kTurboRenderShare = 0.10;     // ... and less often if drawing would take more of the time

constexpr std::size_t kMaxMessageBytes = 4096;  // of a status message (a long one is cut)
constexpr int kShownErrors = 6;                 // errors of a refused load listed in its message
constexpr std::size_t kMaxEditorBytes = std::size_t{1} << 20;  // a refused script shown in the editor
constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

}  // namespace

Speed SpeedNamed(const std::string& name) {
  const char* const names[] = {"x1", "x10", "x100", "x1000", "turbo"};
  static_assert(sizeof names / sizeof names[0] == kSpeedCount, "ORDER: Speed");
  for (int i = 0; i < kSpeedCount; ++i)
    if (name == names[i]) return static_cast<Speed>(i);
  return Speed::kTimes10;
}

bool CheckText(std::string_view text, base::Diagnostics* errors) {
  int line = 0, column = 0;
  if (text.size() > kMaxOpenBytes) {
    base::LineColumnAt(text, kMaxOpenBytes, &line, &column);
    errors->push_back(base::TextError(line, column, "too long: the viewer reads at most " +
                                                        std::to_string(kMaxOpenBytes >> 20) + " MB (it is passed here)"));
    return false;
  }
  const std::size_t nul = text.find('\0'), bad = base::FindNonUtf8(text);
  const std::size_t at = std::min(nul, bad);
  if (at == std::string_view::npos) return true;
  const std::string what = at == nul ? "a NUL byte" : base::NonUtf8Byte(static_cast<unsigned char>(text[at]));
  base::LineColumnAt(text, at, &line, &column);
  errors->push_back(base::TextError(line, column, "not text: " + what + "; is it a binary file?"));
  return false;
}

App::App(Host host) : impl_(std::make_unique<Impl>()), main_(std::make_unique<Session>()) {
  impl_->host = std::move(host);
  if (!impl_->host.now) impl_->host.now = [] { return ImGui::GetTime(); };
  ReadPresetLabels();
  const std::string refused = ReadLessons();
  if (!impl_->lessons.empty() && OpenLesson(impl_->lessons.front().id)) {
    if (!refused.empty()) Notify(refused, true);
    return;
  }
  for (const Preset& p : impl_->host.presets)
    if (p.file.find("obstacle_tree") != std::string::npos && LoadPreset("obstacle_tree")) return;
  if (!impl_->host.presets.empty()) LoadPreset(impl_->host.presets.front().file);
}

App::~App() = default;

// Each preset's experiment name (its file name if it has none).
void App::ReadPresetLabels() {
  for (const Preset& p : impl_->host.presets) {
    base::Json j;
    base::Diagnostics ignored;
    std::string name;
    if (CheckText(p.text, &ignored) && base::ParseJson(p.text, &j, &ignored) && j.is_object() && j.contains("name") &&
        j["name"].is_string())
      name = j["name"].get<std::string>();
    impl_->presetLabels.push_back(name.empty() ? exp::FileName(p.file) : name);
  }
}

// Parses the lessons' cards; a card that does not parse leaves its lesson out of the menu and
// is named in the returned message ("" when all parse).
std::string App::ReadLessons() {
  std::string refused;
  for (std::size_t i = 0; i < impl_->host.lessons.size(); ++i) {
    const LessonFiles& f = impl_->host.lessons[i];
    LessonEntry e{LessonId(f.cardFile), {}, i};
    base::Diagnostics ds;
    if (CheckText(f.cardText, &ds) && ParseLessonCard(f.cardText, &e.card, &ds)) {
      impl_->lessons.push_back(std::move(e));
      continue;
    }
    refused += (refused.empty() ? "A lesson card did not load:" : "") + std::string("\n") +
               base::FormatDiagnostic(exp::FileName(f.cardFile), ds.front());
  }
  return refused;
}

bool App::OpenLesson(const std::string& id) {
  Impl& m = *impl_;
  for (std::size_t i = 0; i < m.lessons.size(); ++i) {
    const LessonEntry& e = m.lessons[i];
    if (e.id != id) continue;
    const LessonFiles& f = m.host.lessons[e.files];
    if (m.compare) SetCompare(false);
    base::Diagnostics ds;
    if (!LoadExperimentText(f.experimentText, f.experimentFile, &ds)) return false;
    m.lesson = static_cast<int>(i);
    speed_ = SpeedNamed(e.card.speed);
    if (e.card.compare) SetCompare(true);
    m.showFitness = e.card.showFitness;
    Notify("");  // the Lesson window says which lesson this is
    return true;
  }
  return false;
}

std::vector<std::string> App::LessonIds() const {
  std::vector<std::string> ids;
  for (const LessonEntry& e : impl_->lessons) ids.push_back(e.id);
  return ids;
}

bool App::LoadExperimentText(const std::string& text, const std::string& file, base::Diagnostics* errors) {
  base::Diagnostics ds;
  if (!CheckText(text, &ds)) return RefuseExperiment(file, ds, errors);
  return LoadCheckedExperiment(text, file, errors);
}

bool App::LoadCheckedExperiment(const std::string& text, const std::string& file, base::Diagnostics* errors) {
  exp::ExperimentDef def;
  base::Diagnostics ds;
  if (!exp::LoadExperiment(text, file, impl_->host.readFile, {}, &def, &ds, base::UnknownKeys::kWarning) ||
      !main_->Load(def, &ds))
    return RefuseExperiment(file, ds, errors);
  errors->insert(errors->end(), ds.begin(), ds.end());  // warnings (unknown keys)
  impl_->loadDiagnostics = ds;
  impl_->presetFile = file;
  impl_->lesson = -1;  // OpenLesson sets it again
  impl_->loadedGenerations = def.generations;
  running_ = false;
  goal_ = -1;
  AfterLoad();
  Notify(ds.empty() ? "Loaded " + def.name : "Loaded " + def.name + " with " + std::to_string(ds.size()) + " warning(s)");
  return true;
}

bool App::LoadPreset(const std::string& name) {
  for (const Preset& p : impl_->host.presets) {
    if (p.file.find(name) == std::string::npos) continue;
    base::Diagnostics ds;
    return LoadExperimentText(p.text, p.file, &ds);
  }
  return false;
}

bool App::OpenText(const std::string& text, const std::string& file, base::Diagnostics* errors) {
  if (text.compare(0, kByteOrderMark.size(), kByteOrderMark) == 0)
    return OpenText(text.substr(kByteOrderMark.size()), file, errors);
  const std::string refused = exp::FileName(file) + " did not open:";
  base::Diagnostics ds;
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) ds.push_back(base::TextError(1, 1, "the file is empty"));
  if (!ds.empty() || !CheckText(text, &ds)) return Refuse(refused, file, ds, errors);
  base::Json parsed;
  const ResultsKind kind = SniffResults(text, &parsed);
  if (kind == ResultsKind::kNone) return LoadCheckedExperiment(text, file, errors);
  auto results = std::make_unique<Results>();
  if (!results->Load(kind, text, parsed, file, &ds)) return Refuse(refused, file, ds, errors);
  impl_->results = std::move(results);
  impl_->resultsOpen = impl_->resultsFocus = true;
  Notify("Opened " + file + " in the Results window (the run goes on behind it)");
  return true;
}

bool App::RefuseExperiment(const std::string& file, const base::Diagnostics& ds, base::Diagnostics* errors) {
  impl_->loadDiagnostics = ds;  // the Experiment panel lists them
  return Refuse("The experiment did not load:", file, ds, errors);
}

bool App::Refuse(const std::string& headline, const std::string& file, const base::Diagnostics& ds,
                 base::Diagnostics* errors) {
  errors->insert(errors->end(), ds.begin(), ds.end());
  std::string text = headline;
  int count = 0;
  for (const base::Diagnostic& d : ds)
    if (d.severity == base::Severity::kError && ++count <= kShownErrors) text += "\n" + base::FormatDiagnostic(exp::FileName(file), d);
  if (count > kShownErrors) text += "\n... and " + std::to_string(count - kShownErrors) + " more";
  Notify(text, true);
  return false;
}

std::string LoadResultJson(bool ok, const std::string& file, const base::Diagnostics& diagnostics) {
  base::Json errors = base::Json::array(), warnings = base::Json::array();
  for (const base::Diagnostic& d : diagnostics)
    (d.severity == base::Severity::kError ? errors : warnings).push_back(base::FormatDiagnostic(file, d));
  return base::DumpJson({{"ok", ok}, {"errors", errors}, {"warnings", warnings}});
}

std::string App::ResultsStateJson() const {
  return impl_->results ? impl_->results->StateJson() : Results().StateJson();
}

bool App::ResultsOpen() const { return impl_->results && impl_->resultsOpen; }

void App::AfterLoad() {
  Impl& m = *impl_;
  m.series.Clear();
  m.fitnessText = m.appliedFitness = main_->Document().task.source;
  m.fitnessDiagnostics.clear();
  m.fitnessCompiles = true;
  m.draft = exp::ResolvedExperimentJson(main_->Document());
  m.draftDirty = false;
  m.view.ResetView();
  m.watch.reset();
  m.stepCarry = 0;
  if (m.compare) StartCompare(*this, m);
}

bool App::Reset() {
  base::Diagnostics ds;
  if (!main_->Reset(&ds)) return false;
  impl_->series.Clear();
  impl_->stepCarry = 0;
  impl_->view.ResetView();  // the whole arena again
  goal_ = -1;
  if (impl_->compare) StartCompare(*this, *impl_);
  Notify(DraftPending() ? "Reset to generation 0 (the Experiment panel's edits are not applied: Apply and restart uses them)"
                        : "Reset to generation 0");
  return true;
}

bool App::AtGenerationLimit() const {
  const std::vector<Session*> driven = Driven();
  return !driven.empty() && std::all_of(driven.begin(), driven.end(), [](Session* s) { return s->Run().Finished(); });
}

void App::NotifyGenerationLimit() {
  Notify("Reached the experiment's " + std::to_string(Driven().front()->Run().Experiment().generations) +
         " generations: Continue goes on");
}

void App::Play() {
  if (AtGenerationLimit()) return NotifyGenerationLimit();
  running_ = true;
}

void App::Continue() {
  if (!AtGenerationLimit()) return Play();
  const int more = std::max(1, impl_->loadedGenerations);
  for (Session* s : Driven()) s->ExtendGenerations(more);
  if (impl_->compare) main_->ExtendGenerations(more);
  Notify("Going on for " + std::to_string(more) + " more generations");
  running_ = true;
}

std::vector<Session*> App::Driven() const {
  if (!impl_->compare) return {main_.get()};
  std::vector<Session*> sessions;
  for (const auto& c : impl_->compareRuns) sessions.push_back(&c->session);
  return sessions;
}

void App::Step(int steps) {
  running_ = false;
  for (Session* s : Driven()) {
    for (int done = 0; done < steps;) {  // across generation ends
      int taken = 0;
      s->Advance(steps - done, &taken);
      done += taken;
    }
  }
}

void App::RunGenerations(int count) {
  if (count <= 0) return;
  if (goal_ < 0) speedBeforeGoal_ = speed_;
  goal_ = LeadGeneration() + count;
  for (Session* s : Driven()) {  // past the limit, the limit goes along ("generation 110 of 110")
    const int beyond = goal_ - s->Run().Experiment().generations;
    if (beyond > 0) s->ExtendGenerations(beyond);
  }
}

// The generation the controls count in: the slowest driven run's.
int App::LeadGeneration() const {
  std::vector<Session*> driven = Driven();
  if (driven.empty()) return main_->Run().Generation();
  int lead = driven.front()->Run().Generation();
  for (const Session* s : driven) lead = std::min(lead, s->Run().Generation());
  return lead;
}

void App::SetCompare(bool on) {
  impl_->compare = on;
  goal_ = -1;
  if (on) StartCompare(*this, *impl_);
  else impl_->compareRuns.clear();
}

bool App::Comparing() const { return impl_->compare; }

std::string App::CompareCsv() const {
  const std::string header = exp::StatsCsvHeader();
  std::string csv = "method," + header;
  for (const auto& c : impl_->compareRuns) {
    const exp::Run& run = c->session.Run();
    for (const exp::Stats& s : run.History()) csv += run.Experiment().method + "," + exp::StatsCsvRow(s);
  }
  return csv;
}

void App::ExportComparison() {
  if (impl_->compare && impl_->host.saveFile) viewer::ExportComparison(*this, *impl_);
}

std::string App::CompareStateJson() const {
  base::Json runs = base::Json::array();
  for (const auto& c : impl_->compareRuns) {
    const exp::Run& run = c->session.Run();
    runs.push_back({{"method", run.Experiment().method},
                    {"generation", run.Generation()},
                    {"bestFitness", run.History().empty() ? 0.0 : run.History().back().bestFitness},
                    {"statsCsv", run.StatsCsv()}});
  }
  return base::DumpJson(runs);
}

void App::WatchBest() { StartWatch(*this, *impl_); }

bool App::ApplyFitness(const std::string& source, base::Diagnostics* diagnostics) {
  Impl& m = *impl_;
  base::Diagnostics ds;
  if (!CheckText(source, &ds) || !main_->SetFitnessSource(source, &ds)) {
    diagnostics->insert(diagnostics->end(), ds.begin(), ds.end());
    if (source.size() <= kMaxEditorBytes) m.fitnessText = source;  // the editor shows what did not apply
    m.fitnessDiagnostics = ds;
    m.fitnessCompiles = false;
    const base::Diagnostic* first = ds.empty() ? nullptr : &ds.front();
    Notify("The new script was not applied:" + (first ? "\n" + base::FormatDiagnostic("fitness", *first) : std::string()),
           true);
    return false;
  }
  for (auto& c : m.compareRuns) {
    base::Diagnostics ignored;
    c->session.SetFitnessSource(source, &ignored);
  }
  m.appliedFitness = m.fitnessText = source;
  m.fitnessDiagnostics = ds;  // warnings
  m.fitnessCompiles = true;
  m.draft = exp::ResolvedExperimentJson(main_->Document());
  Notify("The new fitness function is in force from the next step");
  return true;
}

float App::TextScale() const { return impl_->textScale; }

void App::SetTextScale(float scale) { impl_->textScale = std::clamp(scale, kTextScales[0], kTextScales[std::size(kTextScales) - 1]); }

bool App::EditDraft(const std::string& patch) {
  base::Json j;
  base::Diagnostics ds;
  if (!CheckText(patch, &ds) || !base::ParseJson(patch, &j, &ds) || !j.is_object()) return false;
  Impl& m = *impl_;
  if (j.contains("method") && j["method"].is_object() && j["method"].contains("name")) {
    const gp::MethodInfo* info = j["method"]["name"].is_string() ? gp::FindMethod(j["method"]["name"].get<std::string>()) : nullptr;
    if (info && info->name != m.draft["method"].value("name", std::string())) {
      m.draft["method"] = info->defaults();
      m.draft["method"]["name"] = info->name;
    }
  }
  m.draft.merge_patch(j);
  m.draftDirty = true;
  return true;
}

bool App::DraftPending() const {
  return impl_->draftDirty && impl_->draft != exp::ResolvedExperimentJson(main_->Document());
}

bool App::ApplyDraft() {
  Impl& m = *impl_;
  const int lesson = m.lesson;
  base::Diagnostics ds;
  if (!LoadExperimentText(base::DumpJson(m.draft), m.presetFile, &ds)) return false;  // a refusal says why
  m.lesson = lesson;
  return true;
}

void App::DiscardDraft() {
  impl_->draft = exp::ResolvedExperimentJson(main_->Document());
  impl_->draftDirty = false;
}

void App::Notify(const std::string& message, bool error) {
  std::size_t keep = std::min(message.size(), kMaxMessageBytes);
  while (keep > 0 && keep < message.size() && (static_cast<unsigned char>(message[keep]) & 0xC0) == 0x80) --keep;
  impl_->status = message.substr(0, keep) + (keep < message.size() ? " ..." : "");
  impl_->statusError = error;
  impl_->messageOpen = impl_->messageFocus = error;
}

std::string App::StatsCsv() const { return main_->Run().StatsCsv(); }
std::string App::ExperimentJson() const { return main_->ExperimentJson(); }
std::string App::BestControllerJson() const { return base::DumpJson(main_->Run().BestController()); }

bool App::WorldToScreen(double x, double y, float* sx, float* sy) const {
  ImVec2 p = impl_->view.WorldToScreen({x, y});
  *sx = p.x;
  *sy = p.y;
  return impl_->view.Visible();
}

AppState App::State() const {
  AppState s;
  const exp::Run& run = main_->Run();
  s.generation = run.Generation();
  if (!run.History().empty()) {
    const exp::Stats& last = run.History().back();
    s.bestFitness = last.bestFitness;
    s.avgFitness = last.avgFitness;
    s.entropy = last.entropy;
  }
  s.running = running_ || goal_ >= 0;
  s.method = run.Experiment().method;
  s.experiment = run.Experiment().name;
  if (impl_->lesson >= 0) s.lesson = impl_->lessons[static_cast<std::size_t>(impl_->lesson)].id;
  s.pending = DraftPending();
  s.fps = impl_->fps;
  s.stepsPerSecond = impl_->stepsPerSecond;
  s.message = impl_->status;
  s.messageError = impl_->statusError;
  return s;
}

std::string App::StateJson() const {
  AppState s = State();
  base::Json robots = base::Json::array(), objects = base::Json::array();
  const sim::World& world = main_->World();
  for (std::size_t i = 0; i < world.RobotCount(); ++i) {
    const sim::RobotState& r = world.Robot(world.RobotAt(i));
    robots.push_back({{"x", r.pose.pos.x}, {"y", r.pose.pos.y}, {"heading", r.pose.heading * base::kRadToDeg}});
  }
  for (sim::ObjectId id : world.Objects()) {
    const sim::ObjectDef& o = *world.FindObject(id);
    objects.push_back({{"type", sim::ObjectTypeName(o.type)}, {"x", o.pos.x}, {"y", o.pos.y}, {"angle", o.angle}});
  }
  base::Json j = {{"generation", s.generation}, {"bestFitness", s.bestFitness}, {"avgFitness", s.avgFitness},
                  {"entropy", s.entropy},       {"running", s.running},         {"method", s.method},
                  {"experiment", s.experiment}, {"lesson", s.lesson}, {"pending", s.pending}, {"fps", s.fps},                 {"stepsPerSecond", s.stepsPerSecond},
                  {"message", {{"text", s.message}, {"error", s.messageError}}},
                  {"robots", robots},           {"objects", objects}};
  j["layout"] = {{"narrow", impl_->narrow}, {"textScale", impl_->textScale}};
  const ImVec4 view = impl_->view.ScreenRect();
  j["view"] = {{"x", view.x}, {"y", view.y}, {"width", view.z}, {"height", view.w}, {"zoom", impl_->view.ZoomFactor()}};
  return base::DumpJson(j);  // replaces bytes that are not UTF-8 (file names, messages)
}

// [SECTION] Frame ---------------------------------------------------------------------------------

void App::Frame() {
  Impl& m = *impl_;
  const double now = m.host.now();
  const double dt = m.lastFrame < 0 ? 0 : std::min(0.25, now - m.lastFrame);
  m.lastFrame = now;
  ScheduleFrame(now, dt);
  HandleShortcuts();
  Layout();
  Evolve(dt);
  if (m.narrow) DrawNarrowViews(*this, m);
  const auto shown = [&](NarrowView v) { return !m.narrow || m.narrowView == v; };
  if (shown(NarrowView::kLesson)) DrawLesson(*this, m);
  if (shown(NarrowView::kExperiment)) DrawExperimentPanel(*this, m);
  if (shown(NarrowView::kWorld)) m.compare ? DrawCompare(*this, m) : DrawWorldWindow(*this, m);
  if (shown(NarrowView::kPlots)) DrawPlots(*this, m);
  if (shown(NarrowView::kProgram)) DrawProgram(*this, m);
  if (!m.narrow) DrawInspector(*this, m);
  if (!m.narrow || m.narrowView == NarrowView::kExperiment) DrawLargeFitnessEditor(*this, m);
  if (m.watch) DrawWatch(*this, m, dt);
  if (m.results && m.resultsOpen) DrawResultsWindow(m);
  DrawLeaveCompare(*this, m);
  DrawMessage(m);
  m.applyLayout = false;
}

// Counts frames per second and decides whether this frame is rendered: always, except in
// turbo, where frames are rendered at most every kTurboRenderInterval and rarely enough that
// drawing takes at most kTurboRenderShare of the time (and at once on any input).
void App::ScheduleFrame(double now, double dt) {
  Impl& m = *impl_;
  ++m.fpsFrames;
  if (m.fpsWindowStart < 0) m.fpsWindowStart = now;
  if (now - m.fpsWindowStart >= 1) {
    m.fps = m.fpsFrames / (now - m.fpsWindowStart);
    m.fpsFrames = 0;
    m.fpsWindowStart = now;
  }
  const bool turbo = goal_ >= 0 || (running_ && speed_ == Speed::kTurbo);
  if (m.renderedLast && dt > 0) m.renderCost = m.renderCost * 0.7 + dt * 0.3;  // that frame, drawing included
  const double interval = std::clamp(m.renderCost / kTurboRenderShare, kTurboRenderInterval, 2.0);
  const ImGuiIO& io = ImGui::GetIO();
  const bool input = io.MouseDelta.x != 0 || io.MouseDelta.y != 0 || io.InputQueueCharacters.Size > 0;
  m.renderDue = !turbo || input || now - m.lastRender >= interval;
  if (m.renderDue) m.lastRender = now;
  m.renderedLast = m.renderDue;
}

bool App::WantsRender() const { return impl_->renderDue; }

bool App::Animating() const { return Running() || impl_->watch != nullptr; }

// Space: play/pause, '.': one step, 'r': reset — unless a text field has the keyboard.
void App::HandleShortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || io.KeyCtrl || io.KeyAlt || io.KeySuper) return;
  for (int i = 0; i < io.InputQueueCharacters.Size; ++i) {
    switch (io.InputQueueCharacters[i]) {
      case ' ': Running() ? Pause() : Play(); break;
      case '.': Step(1); break;
      case 'r': Reset(); break;
      default: break;
    }
  }
}

void App::Evolve(double frameSeconds) {
  Impl& m = *impl_;
  const bool turbo = goal_ >= 0 || speed_ == Speed::kTurbo;
  if (!running_ && goal_ < 0) return;
  if (turbo) {
    // Most turbo frames are not rendered: evolve for most of a 60 Hz frame. The few that are
    // rendered leave the time to drawing.
    AdvanceAll(1LL << 40, m.renderDue ? kTurboRenderBudget : kTurboBudget);
    return;
  }
  const sim::World& world = main_->World();
  m.stepCarry += kSpeedFactor[static_cast<int>(speed_)] * frameSeconds / world.StepSeconds();
  long long wanted = static_cast<long long>(m.stepCarry);
  m.stepCarry -= static_cast<double>(wanted);
  AdvanceAll(wanted, kFrameBudget);
  m.stepCarry = std::min(m.stepCarry, 1.0);  // what the budget cut off is dropped, not owed
}

// Advances the main run (or every compare run, the same steps each) by up to `wanted` control
// steps within `budgetSeconds`, honouring a RunGenerations goal and the experiment's length.
void App::AdvanceAll(long long wanted, double budgetSeconds) {
  Impl& m = *impl_;
  const double start = m.host.now();
  const std::vector<Session*> driven = Driven();
  long long done = 0;
  while (!driven.empty() && done < wanted && m.host.now() - start < budgetSeconds) {
    const int chunk = static_cast<int>(std::min<long long>(kChunkSteps, wanted - done));
    int taken = 0;  // every driven run takes the same steps: their generations are equally long
    bool finished = false;
    for (Session* s : driven) finished = s->Advance(chunk, &taken) || finished;
    done += taken;
    if (!finished) continue;
    const int generation = LeadGeneration();
    if (goal_ >= 0 && generation >= goal_) {
      goal_ = -1;
      running_ = false;
      speed_ = speedBeforeGoal_;
      break;
    }
    if (goal_ < 0 && AtGenerationLimit()) {
      running_ = false;
      NotifyGenerationLimit();
      break;
    }
  }
  if (m.rateWindowStart < 0) m.rateWindowStart = start;
  m.rateSteps += done;
  const double window = m.host.now() - m.rateWindowStart;
  if (window >= 1) {
    m.stepsPerSecond = m.rateSteps / window;
    m.rateSteps = 0;
    m.rateWindowStart = m.host.now();
  }
}

// Windows are placed for the display size and the text size, and again whenever either
// changes: three columns, or on a narrow display (a phone, a tablet upright, large text) one
// window at a time below a row of view buttons.
void App::Layout() {
  Impl& m = *impl_;
  ImGuiIO& io = ImGui::GetIO();
  const float w = io.DisplaySize.x, h = io.DisplaySize.y, em = ImGui::GetFontSize();
  if (w == m.layoutW && h == m.layoutH && em == m.layoutEm) return;
  m.layoutW = w, m.layoutH = h, m.layoutEm = em;
  m.applyLayout = true;
  m.narrow = w < em * kNarrowEms;
  if (m.narrow) return LayoutNarrow();
  const float gap = em * 0.3f;
  const float left = std::max(em * 22, w * 0.24f), right = std::max(em * 24, w * 0.28f);
  const float mid = std::max(em * 10, w - left - right - 4 * gap);
  auto place = [&](const char* name, float x, float y, float ww, float hh) { m.layout[name] = ImVec4(x, y, ww, hh); };
  const float lessonH = std::max(em * 24, h * 0.64f);
  place("Lesson", gap, gap, left, lessonH);
  place("Experiment", gap, 2 * gap + lessonH, left, std::max(em * 8, h - lessonH - 3 * gap));
  const float inspectorH = em * 8.5f;
  place("World", 2 * gap + left, gap, mid, h - inspectorH - 3 * gap);
  place("Compare", 2 * gap + left, gap, mid, h - inspectorH - 3 * gap);
  place("Inspector", 2 * gap + left, h - inspectorH - gap, mid, inspectorH);
  const float programH = h * 0.32f;
  place("Plots", 3 * gap + left + mid, gap, right, h - programH - 3 * gap);
  place("Program", 3 * gap + left + mid, h - programH - gap, right, programH);
  place("Watch the best", 2 * gap + left + mid * 0.45f, gap + em * 3, mid * 0.5f, mid * 0.5f);
  place("Results", 2 * gap + left, gap, mid + right + gap, h - 2 * gap);
  place("Fitness function", 2 * gap + left, gap + em * 2, mid, h * 0.7f);
}

void App::LayoutNarrow() {
  Impl& m = *impl_;
  const ImGuiIO& io = ImGui::GetIO();
  const float w = io.DisplaySize.x, h = io.DisplaySize.y;
  const float top = NarrowViewsHeight();
  const ImVec4 below(0, top, w, std::max(1.0f, h - top));
  for (const char* name : {"Lesson", "Experiment", "World", "Compare", "Plots", "Program", "Results", "Fitness function"})
    m.layout[name] = below;
  m.layout["Watch the best"] = ImVec4(0, top + h * 0.3f, w, std::max(1.0f, h * 0.7f - top));
}

}  // namespace kgp::viewer
