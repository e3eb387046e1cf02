// viewer::App: the whole viewer — world view, controls, experiment panel, fitness editor,
// plots, program view, "watch the best", compare mode and exports — as Dear ImGui windows.
// Backend-free: a shell (web/, native/gui/) creates the ImGui context and the window, fills a
// Host with what only it can do (files, downloads, share links, a clock), and calls Frame()
// once per frame between ImGui::NewFrame() and ImGui::Render().
//
// Evolution is time-sliced: each frame advances the run by what the speed setting asks for
// (real time × 1, × 10, ...), never past a per-frame time budget, so the UI stays responsive;
// turbo evolves for as much of the frame as keeps the display above ~30 fps.
#ifndef KGP_VIEWER_APP_H
#define KGP_VIEWER_APP_H

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/base/diagnostic.h"
#include "core/exp/experiment.h"
#include "core/viewer/session.h"

namespace kgp::viewer {

/// One entry of the presets list: an assets/experiments/*.json file.
struct Preset {
  std::string file;  ///< its path, as the FileReader resolves it (e.g. "assets/experiments/x.json")
  std::string text;  ///< its contents
};

/// One built-in lesson's two files: its card (assets/lessons/NN-id.md, viewer/lesson.h) and
/// its experiment (NN-id.json), with their paths as the FileReader resolves them.
struct LessonFiles {
  std::string cardFile, cardText;
  std::string experimentFile, experimentText;
};

/// What the shell provides. Every callback may be empty (the feature is then not offered).
struct Host {
  std::vector<Preset> presets;
  std::vector<LessonFiles> lessons;  ///< in menu order; the first opens at start ("Start here")
  exp::FileReader readFile;  ///< resolves the worlds and scripts experiments name
  /// Offers `contents` as a file download / save (name is a suggestion, e.g. "stats.csv").
  std::function<void(const std::string& name, const std::string& contents)> saveFile;
  /// Asks the user for a file; the shell calls App::OpenText with it.
  std::function<void()> openFile;
  /// Makes a share link of the experiment JSON and shows it.
  std::function<void(const std::string& experimentJson)> shareLink;
  /// Seconds on a monotonic clock (time budgets and fps only; never affects results).
  std::function<double()> now;
  std::string platform = "web";  ///< shown in the About line ("web" or "desktop")
};

/// The largest text the viewer opens (a file, a shared experiment, ...); a longer one is
/// refused before it is parsed.
inline constexpr std::size_t kMaxOpenBytes = std::size_t{16} << 20;

/// The text sizes offered (ORDER: kTextScaleNames in panels.cpp).
inline constexpr float kTextScales[] = {1, 1.25f, 1.5f, 2};

/// Speed settings (ORDER: kSpeedNames in app.cpp).
enum class Speed { kRealTime, kTimes10, kTimes100, kTimes1000, kTurbo, kCount };
inline constexpr int kSpeedCount = static_cast<int>(Speed::kCount);

/// The speed a lesson card names ("x1", "x10", "x100", "x1000", "turbo"); x10 for any other.
Speed SpeedNamed(const std::string& name);

/// The numbers the HTML mirror and the test API report.
struct AppState {
  int generation = 0;
  double bestFitness = 0, avgFitness = 0, entropy = 0;
  bool running = false;
  std::string method, experiment;
  std::string lesson;  ///< the id of the lesson open ("" when the experiment is not a lesson's)
  bool pending = false;  ///< the Experiment panel holds edits not applied yet
  double fps = 0;
  double stepsPerSecond = 0;  ///< control steps of evolution per wall-clock second, recently
  std::string message;        ///< the status line (App::Notify); an error also shows over the world
  bool messageError = false;
};

class App {
 public:
  explicit App(Host host);
  ~App();

  /// Loads an experiment/1 document (unknown keys are warnings, missing ones take defaults)
  /// and restarts; false with errors (nothing changed, the errors shown) if it does not load:
  /// text that is not UTF-8 or longer than kMaxOpenBytes is refused before it is parsed.
  bool LoadExperimentText(const std::string& text, const std::string& file, base::Diagnostics* errors);
  /// Loads the preset whose file name contains `name` (e.g. "obstacle_tree"); false if none.
  bool LoadPreset(const std::string& name);
  /// Opens the lesson `id` (LessonId of its files): its experiment, its speed and mode, its
  /// card in the Lesson window. False (nothing changed) if there is no such lesson or its
  /// experiment does not load.
  bool OpenLesson(const std::string& id);
  /// The ids of the lessons, in menu order.
  std::vector<std::string> LessonIds() const;
  /// Opens a file by its content: a stats.csv or a report's summary.json in the Results
  /// window (the run goes on untouched), anything else as an experiment (LoadExperimentText).
  /// A leading UTF-8 byte order mark is skipped; binary or non-UTF-8 text and text longer than
  /// kMaxOpenBytes are refused. False with located errors (also shown) if it does not load.
  bool OpenText(const std::string& text, const std::string& file, base::Diagnostics* errors);
  /// The Results window's contents as JSON (viewer::Results::StateJson; kind "none" if none).
  std::string ResultsStateJson() const;
  /// True while the Results window shows a file.
  bool ResultsOpen() const;

  /// Draws every window and advances the run(s) for this frame.
  void Frame();
  /// Whether the shell should render this frame's draw data: always, except in turbo, which
  /// renders a few times a second so that evolution gets the frame (input is still handled
  /// every frame).
  bool WantsRender() const;
  /// Whether the screen changes without input: evolution running, "watch the best" driving.
  /// A shell may skip frames while this is false and no input or API call has arrived (the
  /// page then idles instead of redrawing the same picture).
  bool Animating() const;

  // --- Controls (buttons, shortcuts and the shell's test API call these) --------------------
  /// Starts the run, unless it has reached its experiment's generations: then it says so and
  /// stays paused (RunGenerations goes on past the limit).
  void Play();
  void Pause() { running_ = false, goal_ = -1; }
  /// At the generation limit: lets every driven run go on for as many generations again as
  /// the experiment had when it was loaded, and plays.
  void Continue();
  bool Reset();
  /// Advances the paused run by `steps` control steps at once.
  void Step(int steps);
  /// Evolves at turbo speed until `count` more generations have finished, then pauses.
  void RunGenerations(int count);
  /// Every run the controls drive has reached its experiment's generations.
  bool AtGenerationLimit() const;
  /// True while a RunGenerations goal is pending.
  bool Busy() const { return goal_ >= 0; }
  void SetSpeed(Speed speed) { speed_ = speed; }
  Speed GetSpeed() const { return speed_; }
  bool Running() const { return running_ || goal_ >= 0; }
  /// Compare mode: every method on the current experiment, same seed, side by side (the
  /// controls then drive all of them; State() keeps describing the main run).
  void SetCompare(bool on);
  bool Comparing() const;
  /// Compare mode's runs as JSON: [{method, generation, bestFitness, statsCsv}, ...].
  std::string CompareStateJson() const;
  /// Compare mode's statistics in one CSV: a method column, then stats.csv's columns (one row
  /// per method and generation; each method's rows are the bytes its own stats.csv holds).
  std::string CompareCsv() const;
  /// What Export comparison does: offers comparison.csv (CompareCsv) and experiment.json
  /// through Host::saveFile (nothing outside compare mode or without saveFile).
  void ExportComparison();
  /// Opens "watch the best" with the current champion (after the first generation).
  void WatchBest();
  /// Replaces the fitness script of the running evolution (and of compare mode's runs). A
  /// script that does not compile (or is not UTF-8 text) is left in the editor with its
  /// diagnostics, and the script in force stays.
  bool ApplyFitness(const std::string& source, base::Diagnostics* diagnostics);

  /// The text size the user chose (1 = 100 %; projectors want more). The shell rebuilds its
  /// fonts at this scale before the next frame; the layout follows.
  float TextScale() const;
  void SetTextScale(float scale);

  // --- The Experiment panel's draft: edits that apply when the run restarts ----------------
  /// Merges `patch` (JSON text: an object with experiment/1 keys, e.g. {"method": {"name":
  /// "linear"}}; a "method" with a new name takes that method's defaults) into the draft; false
  /// if it is not a JSON object.
  bool EditDraft(const std::string& patch);
  /// True while the draft differs from the experiment in force.
  bool DraftPending() const;
  /// Restarts with the draft (the lesson, if one is open, stays open); false if it does not load.
  bool ApplyDraft();
  void DiscardDraft();

  AppState State() const;
  /// State() as the JSON the web test API returns: {generation, bestFitness, avgFitness,
  /// entropy, running, method, experiment, fps, stepsPerSecond, message: {text, error},
  /// robots: [{x, y, heading}], objects: [{type, x, y, angle}]} (mm, degrees).
  std::string StateJson() const;
  Session& Main() { return *main_; }
  std::string StatsCsv() const;
  std::string ExperimentJson() const;
  std::string BestControllerJson() const;
  /// Where world point (mm) appears in the main world view, in framebuffer pixels.
  bool WorldToScreen(double x, double y, float* sx, float* sy) const;

  /// A message for the status line ("Loaded ...", the errors of the last load, ...); an error
  /// also shows in a window over the world until it is closed or replaced. Kept to its first
  /// few kilobytes.
  void Notify(const std::string& message, bool error = false);

  struct Impl;  // detail/app_impl.h

 private:
  void ReadPresetLabels();
  std::string ReadLessons();
  void AfterLoad();
  /// LoadExperimentText for text that CheckText has passed.
  bool LoadCheckedExperiment(const std::string& text, const std::string& file, base::Diagnostics* errors);
  /// Records a refused load: its errors go to `errors` and, under `headline`, to Notify.
  bool Refuse(const std::string& headline, const std::string& file, const base::Diagnostics& ds,
              base::Diagnostics* errors);
  /// Refuse for an experiment, whose errors the Experiment panel lists as well.
  bool RefuseExperiment(const std::string& file, const base::Diagnostics& ds, base::Diagnostics* errors);
  /// The sessions the controls drive: the main run, or in compare mode every method's run.
  std::vector<Session*> Driven() const;
  void NotifyGenerationLimit();
  int LeadGeneration() const;
  void ScheduleFrame(double now, double dt);
  void Evolve(double frameSeconds);
  void AdvanceAll(long long wanted, double budgetSeconds);
  void HandleShortcuts();
  void Layout();
  void LayoutNarrow();

  std::unique_ptr<Impl> impl_;
  std::unique_ptr<Session> main_;
  bool running_ = false;
  int goal_ = -1;  // generation RunGenerations waits for, -1 when none
  Speed speed_ = Speed::kTimes10;
  Speed speedBeforeGoal_ = Speed::kTimes10;
};

/// The web test API's answer to a load or an Apply: {ok, errors: ["file:line:col: message",
/// ...], warnings: [...]}. Always valid JSON: bytes of the messages that are not UTF-8 are
/// replaced by U+FFFD.
std::string LoadResultJson(bool ok, const std::string& file, const base::Diagnostics& diagnostics);

}  // namespace kgp::viewer

#endif
