// The lessons: card parsing with located errors, every shipped lesson loading and opening in
// the viewer, the "now" line, and going on past the generation limit.
#include <dirent.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/viewer/lesson.h"
#include "tests/viewer/viewer_test_util.h"

namespace kgp {
namespace {

using exp::testing::ReadFromRepo;
using viewer::testing::HeadlessImGui;
using viewer::testing::Parse;
using viewer::testing::RepoHost;

constexpr const char* kGoodCard =
    "# A robot that learns\n"
    "speed: x100\n"
    "show: fitness\n"
    "\n"
    "It learns while it drives.\n"
    "Press Play.\n"
    "\n"
    "## Watch\n"
    "- the robot\n"
    "- the plots\n"
    "## Try\n"
    "Drag a brick.\n"
    "\n"
    "Then another.\n"
    "## What it shows\n"
    "Evolution works.\n";

// The first error's "line: message" for `text`, or "" if it parses.
std::string FirstError(const std::string& text) {
  viewer::LessonCard card;
  base::Diagnostics ds;
  if (viewer::ParseLessonCard(text, &card, &ds)) return "";
  REQUIRE_FALSE(ds.empty());
  return std::to_string(ds.front().line) + ": " + ds.front().message;
}

// Host::lessons from assets/lessons, as the shells read them.
std::vector<viewer::LessonFiles> RepoLessons() {
  std::vector<std::string> cards;
  DIR* dir = opendir((std::string(KGP_SOURCE_DIR) + "/assets/lessons").c_str());
  REQUIRE(dir);
  while (dirent* e = readdir(dir)) {
    const std::string name = e->d_name;
    if (name.size() > 3 && name.compare(name.size() - 3, 3, ".md") == 0) cards.push_back(name);
  }
  closedir(dir);
  std::sort(cards.begin(), cards.end());
  std::vector<viewer::LessonFiles> lessons;
  for (const std::string& card : cards) {
    viewer::LessonFiles f;
    std::string error;
    f.cardFile = "assets/lessons/" + card;
    f.experimentFile = f.cardFile.substr(0, f.cardFile.size() - 3) + ".json";
    REQUIRE(ReadFromRepo(f.cardFile, &f.cardText, &error));
    REQUIRE(ReadFromRepo(f.experimentFile, &f.experimentText, &error));
    lessons.push_back(f);
  }
  return lessons;
}

// The obstacle experiment, tiny (`generations` of 2 tournaments of 2-step evaluations).
std::string TinyExperiment(int generations) {
  std::string text, error;
  REQUIRE(ReadFromRepo("assets/experiments/obstacle_tree.json", &text, &error));
  base::Json doc = Parse(text);
  doc["evolution"]["generations"] = generations;
  doc["evolution"]["population"] = 4;
  doc["evolution"]["steps_per_eval"] = 2;
  doc["world"] = "assets/worlds/obstacle_arena.json";
  doc["test_worlds"] = base::Json::array({"assets/worlds/obstacle_test.json"});
  doc["task"]["fitness"] = "assets/fitness/obstacle_avoidance.fit";
  return base::DumpJson(doc);
}

void RunWhileRunning(HeadlessImGui& imgui, viewer::App& app) {
  for (int i = 0; i < 400 && app.Running(); ++i) imgui.Frame(app);
  REQUIRE_FALSE(app.Running());
}

}  // namespace

TEST_CASE("a lesson card gives its title, introduction, sections and options", "[viewer][lesson]") {
  viewer::LessonCard card;
  base::Diagnostics ds;
  REQUIRE(viewer::ParseLessonCard(kGoodCard, &card, &ds));
  CHECK(card.title == "A robot that learns");
  CHECK(card.intro == "It learns while it drives. Press Play.");
  CHECK(card.watch == "- the robot\n- the plots");
  CHECK(card.tryThis == "Drag a brick.\n\nThen another.");
  CHECK(card.shows == "Evolution works.");
  CHECK(card.speed == "x100");
  CHECK_FALSE(card.compare);
  CHECK(card.showFitness);
  CHECK(ds.empty());
}

TEST_CASE("a bad lesson card is refused with the line and the problem", "[viewer][lesson]") {
  const std::string good = kGoodCard;
  CHECK(FirstError(good).empty());
  CHECK(FirstError("") == "1: the card is empty: it needs a '# Title'");
  CHECK(FirstError("A robot\n") == "1: a card begins with its title: '# Title'");
  CHECK(FirstError("# Title\n## Watch\nx\n## Try\ny\n## What it shows\nz\n") ==
        "1: the card needs an introduction under its title");
  CHECK(FirstError("# T\nspeed: fast\n\nIntro.\n").find("2: speed 'fast' is not one of") == 0);
  CHECK(FirstError("# T\ncolour: red\nIntro.\n").find("2: unknown option 'colour'") == 0);
  CHECK(FirstError("# T\nshow: plots\nIntro.\n").find("2: show 'plots' is not world or fitness") == 0);
  CHECK(FirstError("# T\nIntro.\n## Watch\nx\n## Notes\ny\n").find("5: unknown section 'Notes'") == 0);
  CHECK(FirstError("# T\nIntro.\n## Watch\nx\n## Try\ny\n") .find("the card needs a '## What it shows' section") != std::string::npos);
  CHECK(FirstError("# T\nIntro.\n### Watch\n").find("3: a section heading is '## Name'") == 0);
  CHECK(FirstError(good + "## Watch\nagain\n").find("section 'Watch' appears twice") != std::string::npos);
  CHECK(FirstError(std::string(viewer::kMaxLessonCardBytes + 1, 'x')).find("longer than") != std::string::npos);
  // An introduction that begins like an option but is not one is text.
  viewer::LessonCard card;
  base::Diagnostics ds;
  REQUIRE(viewer::ParseLessonCard("# T\nNote: this is text.\n## Watch\nx\n## Try\ny\n## What it shows\nz\n", &card, &ds));
  CHECK(card.intro == "Note: this is text.");
}

TEST_CASE("lesson ids drop folders, the extension and the order prefix", "[viewer][lesson]") {
  CHECK(viewer::LessonId("assets/lessons/01-start-here.md") == "start-here");
  CHECK(viewer::LessonId("02-walls.json") == "walls");
  CHECK(viewer::LessonId("x/no-prefix.md") == "no-prefix");
  CHECK(viewer::LessonId("7up.md") == "7up");
}

TEST_CASE("every shipped lesson loads, opens with its speed and mode, and runs", "[viewer][lesson]") {
  HeadlessImGui imgui;
  viewer::Host host = RepoHost();
  host.lessons = RepoLessons();
  REQUIRE(host.lessons.size() >= 5);
  viewer::App app(host);
  const std::vector<std::string> ids = app.LessonIds();
  REQUIRE(ids.size() == host.lessons.size());  // every card parses
  CHECK(ids.front() == "start-here");
  CHECK(app.State().lesson == "start-here");  // the page opens on it
  for (std::size_t i = 0; i < ids.size(); ++i) {
    INFO(ids[i]);
    viewer::LessonCard card;
    base::Diagnostics ds;
    REQUIRE(viewer::ParseLessonCard(host.lessons[i].cardText, &card, &ds));
    REQUIRE(app.OpenLesson(ids[i]));
    CHECK(app.State().lesson == ids[i]);
    CHECK(app.GetSpeed() == viewer::SpeedNamed(card.speed));
    CHECK(app.Comparing() == card.compare);
    CHECK(Parse(app.StateJson())["lesson"] == ids[i]);
    app.Step(3);
    imgui.Frame(app);
  }
  CHECK_FALSE(app.OpenLesson("no-such-lesson"));
  CHECK(app.State().lesson == ids.back());
  base::Diagnostics ds;
  REQUIRE(app.OpenText(TinyExperiment(2), "tiny.json", &ds));
  CHECK(app.State().lesson.empty());  // an experiment of one's own is not a lesson
}

TEST_CASE("a lesson card that does not parse is left out and named", "[viewer][lesson]") {
  HeadlessImGui imgui;
  viewer::Host host = RepoHost();
  host.lessons = RepoLessons();
  host.lessons[1].cardText = "no title here";
  viewer::App app(host);
  CHECK(app.LessonIds().size() == host.lessons.size() - 1);
  CHECK(app.State().messageError);
  CHECK(app.State().message.find("02-walls.md:1:1: a card begins with its title") != std::string::npos);
}

TEST_CASE("the now line follows the tournament, the contestant and its steps", "[viewer][lesson]") {
  HeadlessImGui imgui;
  viewer::App app(RepoHost());
  base::Diagnostics ds;
  REQUIRE(app.OpenText(TinyExperiment(3), "tiny.json", &ds));
  exp::EvolutionMoment now = app.Main().Run().Moment();
  CHECK(now.individual == -1);
  CHECK(now.tournaments == 2);
  app.Step(1);
  now = app.Main().Run().Moment();
  CHECK(now.step == 1);
  CHECK(now.steps == 2);
  CHECK(now.contestant == 0);
  CHECK(now.contestants == 4);
  CHECK(now.individual >= 0);
  app.Step(2);  // the first contestant's two steps, then one of the second's
  now = app.Main().Run().Moment();
  CHECK(now.contestant == 1);
  CHECK(now.step == 1);
  app.Step(5);  // the first tournament's last step: between tournaments
  now = app.Main().Run().Moment();
  CHECK(now.tournament == 1);
  CHECK(now.individual == -1);
  imgui.Frame(app);
}

TEST_CASE("Continue goes on past the generation limit, and +10 gen moves the limit along", "[viewer][lesson]") {
  HeadlessImGui imgui;
  viewer::App app(RepoHost());
  base::Diagnostics ds;
  REQUIRE(app.OpenText(TinyExperiment(2), "tiny.json", &ds));
  app.SetSpeed(viewer::Speed::kTurbo);
  app.Play();
  RunWhileRunning(imgui, app);
  REQUIRE(app.AtGenerationLimit());
  app.Continue();  // as many again
  CHECK(app.Running());
  RunWhileRunning(imgui, app);
  CHECK(app.State().generation == 4);
  CHECK(app.Main().Document().generations == 4);  // exports say how long the run was
  app.RunGenerations(3);
  CHECK(app.Main().Run().Experiment().generations == 7);
  RunWhileRunning(imgui, app);
  CHECK(app.State().generation == 7);
  CHECK(app.AtGenerationLimit());
}

}  // namespace kgp
