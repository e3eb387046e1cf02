// The viewer's windows, one function each (panels.cpp, compare.cpp). Each draws one ImGui
// window from the App's public controls and its internals.
#ifndef KGP_VIEWER_DETAIL_PANELS_H
#define KGP_VIEWER_DETAIL_PANELS_H

#include "core/viewer/app.h"
#include "core/viewer/detail/app_impl.h"

namespace kgp::viewer {

/// The Lesson window (lesson_panel.cpp): the card, the big Play, the "now" line.
void DrawLesson(App& app, App::Impl& m);
/// What the on-line loop of `run` is doing now, in a sentence ("Generation 3 of 100: ...").
std::string NowLine(const exp::Run& run);
/// The run's controls, progress and status (inside the Lesson window).
void DrawControls(App& app, App::Impl& m);
/// The Experiment window: its Settings and Fitness function tabs.
void DrawExperimentPanel(App& app, App::Impl& m);
void DrawSettings(App& app, App::Impl& m);
void DrawFitnessTab(App& app, App::Impl& m);
void DrawFitnessEditor(App& app, App::Impl& m);
/// The fitness editor in a window of its own over the world (while m.fitnessLarge).
void DrawLargeFitnessEditor(App& app, App::Impl& m);
/// The World window's tool bar.
void DrawWorldTools(App& app, App::Impl& m);
void DrawWorldWindow(App& app, App::Impl& m);
void DrawInspector(App& app, App::Impl& m);
void DrawPlots(App& app, App::Impl& m);
/// The Plots window's plots of a run's statistics (a live run's, or a stats.csv's).
void DrawStatsPlots(const StatsSeries& series);
void DrawProgram(App& app, App::Impl& m);
/// The latest classified champion's behaviour type in words ("Behaviour: Type 3, purposeful:
/// ..."); a note that it comes later before the first; "" for a task without types.
std::string BehaviourLine(const exp::Run& run);
/// A narrow display's row of view buttons (Lesson, World, Plots, Program, Experiment).
void DrawNarrowViews(App& app, App::Impl& m);
/// The last error (App::Notify) in a window over the world, until it is closed or replaced.
void DrawMessage(App::Impl& m);

/// The run the Program window and "watch the best" show: in compare mode the selected
/// method's, else the main run.
Session& ShownSession(App& app, App::Impl& m);
/// Compare mode: one run per method on the current experiment, same seed for all.
void StartCompare(App& app, App::Impl& m);
void DrawCompare(App& app, App::Impl& m);
/// Offers comparison.csv and experiment.json (Host::saveFile).
void ExportComparison(App& app, App::Impl& m);
/// The question before leaving compare mode (opened by m.confirmLeaveCompare).
void DrawLeaveCompare(App& app, App::Impl& m);
/// Compare mode's overlaid plots (inside the Plots window).
void DrawComparePlots(App& app, App::Impl& m);
/// The Results window (a stats.csv or summary.json opened with App::OpenText).
void DrawResultsWindow(App::Impl& m);
/// Starts "watch the best" with the current champion.
void StartWatch(App& app, App::Impl& m);
void DrawWatch(App& app, App::Impl& m, double frameSeconds);

}  // namespace kgp::viewer

#endif
