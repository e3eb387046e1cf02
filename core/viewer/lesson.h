// viewer::Lesson: a built-in lesson of the viewer — an experiment/1 file and a card that says,
// in a teacher's words, what to watch, what to try and what it shows (assets/lessons/).
//
// A card is a small Markdown file (docs/viewer.md, "Lessons"):
//
//   # A robot that learns not to crash          <- the title (first line)
//   speed: x10                                  <- options (optional): speed, mode, show
//
//   One or two sentences on what this is.       <- the introduction
//   ## Watch
//   ...
//   ## Try
//   ...
//   ## What it shows
//   ...
//
// Lesson files are named NN-id.md / NN-id.json: NN orders the menu, `id` names the lesson in
// links (#lesson=id).
#ifndef KGP_VIEWER_LESSON_H
#define KGP_VIEWER_LESSON_H

#include <string>
#include <string_view>

#include "core/base/diagnostic.h"

namespace kgp::viewer {

/// What a card says. Every text is plain (paragraphs separated by a blank line, "- " bullets
/// kept as lines).
struct LessonCard {
  std::string title, intro, watch, tryThis, shows;
  std::string speed = "x10";  ///< the speed the lesson runs at: x1, x10, x100, x1000 or turbo
  bool compare = false;       ///< "mode: compare": the lesson runs every method side by side
  bool showFitness = false;   ///< "show: fitness": the lesson opens on the fitness function's tab
};

/// Parses a card; false with located errors (nothing else changed) if the title, the
/// introduction or one of the three sections is missing, a section or option is unknown, an
/// option's value is not one of its choices, or the text is longer than kMaxLessonCardBytes.
bool ParseLessonCard(std::string_view text, LessonCard* card, base::Diagnostics* errors);
inline constexpr std::size_t kMaxLessonCardBytes = 16 * 1024;

/// The id of a lesson file: its name without folders, extension and "NN-" order prefix
/// ("assets/lessons/01-start-here.md" -> "start-here").
std::string LessonId(std::string_view file);

}  // namespace kgp::viewer

#endif
