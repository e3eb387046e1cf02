// The viewer's windows, one function each (panels.cpp, compare.cpp). Each draws one ImGui
// window from the App's public controls and its internals.
#ifndef KGP_VIEWER_DETAIL_PANELS_H
#define KGP_VIEWER_DETAIL_PANELS_H

#include "core/viewer/app.h"
#include "core/viewer/detail/app_impl.h"

namespace kgp::viewer {

void DrawControls(App& app, App::Impl& m);
void DrawExperimentPanel(App& app, App::Impl& m);
void DrawFitnessEditor(App& app, App::Impl& m);
void DrawWorldWindow(App& app, App::Impl& m);
void DrawInspector(App& app, App::Impl& m);
void DrawPlots(App& app, App::Impl& m);
/// The Plots window's plots of a run's statistics (a live run's, or a stats.csv's).
void DrawStatsPlots(const StatsSeries& series);
void DrawProgram(App& app, App::Impl& m);
/// The last error (App::Notify) in a window over the world, until it is closed or replaced.
void DrawMessage(App::Impl& m);

/// Compare mode: one run per method on the current experiment, same seed for all.
void StartCompare(App& app, App::Impl& m);
void DrawCompare(App& app, App::Impl& m);
/// Compare mode's overlaid plots (inside the Plots window).
void DrawComparePlots(App& app, App::Impl& m);
/// The Results window (a stats.csv or summary.json opened with App::OpenText).
void DrawResultsWindow(App::Impl& m);
/// Starts "watch the best" with the current champion.
void StartWatch(App& app, App::Impl& m);
void DrawWatch(App& app, App::Impl& m, double frameSeconds);

}  // namespace kgp::viewer

#endif
