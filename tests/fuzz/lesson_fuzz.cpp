// libFuzzer target over lesson cards (viewer::ParseLessonCard, as the viewer reads
// assets/lessons/NN-id.md) and lesson file names (viewer::LessonId).
// Besides crashes, hangs and sanitizer reports it catches broken invariants (each traps):
//   - a rejected card says where (line and column) and why;
//   - an accepted card has a title, an introduction and all three sections, a speed the
//     viewer offers, and parses again to the same card.
// Built by the optional lesson_fuzz target (clang, -DKGP_BUILD_FUZZERS=ON); the normal build
// replays the seed corpus through the same function (lesson_fuzz_replay, a ctest test).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/viewer/lesson.h"
#include "tests/fuzz/fuzz_common.h"

namespace {

using kgp::fuzz::Require;
using kgp::viewer::LessonCard;

bool SameCard(const LessonCard& a, const LessonCard& b) {
  return a.title == b.title && a.intro == b.intro && a.watch == b.watch && a.tryThis == b.tryThis &&
         a.shows == b.shows && a.speed == b.speed && a.compare == b.compare && a.showFitness == b.showFitness;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = kgp::fuzz::InputText(data, size);
  const std::string id = kgp::viewer::LessonId(text);
  Require(id.size() <= text.size());
  LessonCard card;
  kgp::base::Diagnostics ds;
  if (!kgp::viewer::ParseLessonCard(text, &card, &ds)) {
    Require(kgp::fuzz::Located(ds));
    return 0;
  }
  Require(!card.title.empty() && !card.intro.empty() && !card.watch.empty() && !card.tryThis.empty() &&
          !card.shows.empty());
  Require(card.speed == "x1" || card.speed == "x10" || card.speed == "x100" || card.speed == "x1000" ||
          card.speed == "turbo");
  LessonCard again;
  kgp::base::Diagnostics none;
  Require(kgp::viewer::ParseLessonCard(text, &again, &none) && SameCard(card, again));
  return 0;
}
