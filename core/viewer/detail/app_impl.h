// Internals of viewer::App shared by its source files (app.cpp: frame loop, controls and
// state; panels.cpp: the windows; compare.cpp: compare mode and "watch the best").
#ifndef KGP_VIEWER_DETAIL_APP_IMPL_H
#define KGP_VIEWER_DETAIL_APP_IMPL_H

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/json.h"
#include "core/sim/controller.h"
#include "core/viewer/app.h"
#include "core/viewer/lesson.h"
#include "core/viewer/results.h"
#include "core/viewer/stats_columns.h"
#include "core/viewer/world_view.h"
#include "imgui.h"

namespace kgp::viewer {

/// "Watch the best": a champion driving alone in a copy of the world.
struct Watch {
  std::unique_ptr<sim::World> world;
  std::vector<std::unique_ptr<sim::Controller>> controllers;  ///< the champion, driving robot 0
  WorldView view;
  std::string program;
  int generation = 0;
  double carry = 0;  // fractional control steps owed
};

/// One method of compare mode: its own world and population.
struct CompareRun {
  Session session;
  StatsSeries series;
  WorldView view;
};

/// A lesson whose card parsed: Host::lessons[files] with its card.
struct LessonEntry {
  std::string id;
  LessonCard card;
  std::size_t files = 0;
};

/// The one window a narrow display shows at a time (ORDER: kNarrowViewNames in panels.cpp).
enum class NarrowView { kLesson, kWorld, kPlots, kProgram, kExperiment, kCount };
/// Below this many text heights of width the display is narrow (App::Layout).
inline constexpr float kNarrowEms = 62;
/// The height of the row of view buttons on a narrow display.
float NarrowViewsHeight();

struct App::Impl {
  Host host;
  std::vector<LessonEntry> lessons;
  int lesson = -1;  // the lesson open (index into lessons), -1 when the run is not a lesson's
  std::vector<std::string> presetLabels;  // each preset's experiment name, for menus
  int loadedGenerations = 0;              // the experiment's generations when it was loaded
  WorldView view;
  WorldViewStyle style;
  StatsSeries series;
  std::string presetFile;  // the preset (or file) the document came from

  // Fitness editor: the text being edited, its live diagnostics, the script in force.
  std::string fitnessText, appliedFitness;
  base::Diagnostics fitnessDiagnostics;
  bool fitnessCompiles = true;
  bool showFitness = false;  // bring the Fitness function tab to the front in the next frame
  bool fitnessLarge = false; // the editor is in its own large window

  // Experiment panel: the resolved experiment being edited; applied by a restart.
  base::Json draft;
  bool draftDirty = false;
  base::Diagnostics loadDiagnostics;

  std::unique_ptr<Watch> watch;
  std::unique_ptr<Results> results;  // the Results window's file, shown while resultsOpen
  bool resultsOpen = false;
  bool resultsFocus = false;  // bring the Results window to the front in the next frame
  bool compare = false;
  std::vector<std::unique_ptr<CompareRun>> compareRuns;
  std::size_t compareSelected = 0;  // the run the Program window shows
  bool confirmLeaveCompare = false; // open the "leave compare mode?" question in the next frame

  // Timing (wall clock: budgets and read-outs only).
  double lastFrame = -1, fps = 0, stepCarry = 0;
  double fpsWindowStart = -1;
  int fpsFrames = 0;
  double lastRender = -1;   // when a frame was last rendered
  double renderCost = 0;    // seconds a rendered frame takes, drawing included (smoothed)
  bool renderDue = true;    // this frame is rendered (in turbo, only a few are)
  bool renderedLast = true; // the previous frame was
  double rateWindowStart = -1, stepsPerSecond = 0;
  long long rateSteps = 0;
  float layoutW = 0, layoutH = 0, layoutEm = 0;  // display and text size the layout was made for
  bool narrow = false;                 // one window at a time (a phone, large text)
  NarrowView narrowView = NarrowView::kLesson;
  float textScale = 1;                 // the text size the user chose (1 = 100 %)
  std::map<std::string, ImVec4> layout;  // window name -> x, y, width, height
  bool applyLayout = false;              // this frame places every window

  std::string status;
  bool statusError = false;
  bool messageOpen = false;   // an error's window over the world is shown (until closed)
  bool messageFocus = false;  // bring it to the front in the next frame
};

/// Whether `text` is text the viewer reads: at most kMaxOpenBytes of UTF-8 with no NUL byte.
/// False with one located error ("not UTF-8 text: ...") otherwise.
bool CheckText(std::string_view text, base::Diagnostics* errors);

/// ImGui::Begin with the window placed by App::Layout (when it is first shown and whenever
/// the display size changes).
bool BeginPanel(App::Impl& m, const char* name, bool* open = nullptr, ImGuiWindowFlags flags = 0);
/// The colour of `method` in every plot (gp::MethodInfo::colour); the index-th series colour
/// for a method that is not registered.
ImU32 MethodColor(const std::string& method, int index);
/// A "(?)" marker with `text` as its tooltip, on the same line as the previous item.
void HelpMarker(const char* text);
/// `text` wrapped at the window's edge, in the normal or (Caption) the disabled colour.
void WrappedText(const std::string& text);
void Caption(const std::string& text);
/// The tooltip for an experiment key (e.g. "population"), or nullptr.
const char* ExperimentKeyTooltip(const std::string& key);

}  // namespace kgp::viewer

#endif
