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

struct App::Impl {
  Host host;
  WorldView view;
  WorldViewStyle style;
  StatsSeries series;
  std::string presetFile;  // the preset (or file) the document came from

  // Fitness editor: the text being edited, its live diagnostics, the script in force.
  std::string fitnessText, appliedFitness;
  base::Diagnostics fitnessDiagnostics;
  bool fitnessCompiles = true;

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
  float layoutW = 0, layoutH = 0;  // display size the window layout was made for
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
/// The tooltip for an experiment key (e.g. "population"), or nullptr.
const char* ExperimentKeyTooltip(const std::string& key);

}  // namespace kgp::viewer

#endif
