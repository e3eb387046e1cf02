// One truth on screen: edits of the Experiment panel stay pending until applied, the method in
// force is the one the state names, and compare mode exports what its runs hold.
#include <string>

#include "tests/viewer/viewer_test_util.h"

namespace kgp {
namespace {

using viewer::testing::HeadlessImGui;
using viewer::testing::Parse;
using viewer::testing::RepoHost;

// obstacle_tree made tiny through the draft (population 4, 2-step evaluations).
void MakeTiny(viewer::App& app) {
  REQUIRE(app.EditDraft(R"({"evolution": {"population": 4, "steps_per_eval": 2, "generations": 2}})"));
  REQUIRE(app.ApplyDraft());
}

}  // namespace

TEST_CASE("a method chosen in the Experiment panel is pending until Apply and restart", "[viewer][truth]") {
  HeadlessImGui imgui;
  viewer::App app(RepoHost());
  MakeTiny(app);
  CHECK_FALSE(app.DraftPending());
  REQUIRE(app.EditDraft(R"({"method": {"name": "linear"}})"));
  CHECK(app.DraftPending());
  CHECK(Parse(app.StateJson())["pending"] == true);
  app.Step(3);
  app.Reset();  // restarts the experiment in force, and says the edits wait
  CHECK(app.State().method == "tree");
  CHECK(app.State().message.find("not applied") != std::string::npos);
  imgui.Frame(app);
  REQUIRE(app.ApplyDraft());
  CHECK(app.State().method == "linear");
  CHECK(app.Main().Document().method == "linear");
  CHECK_FALSE(app.DraftPending());
  CHECK(Parse(app.ExperimentJson())["method"]["name"] == "linear");
  REQUIRE(app.EditDraft(R"({"seed": 99})"));
  CHECK(app.DraftPending());
  app.DiscardDraft();
  CHECK_FALSE(app.DraftPending());
  CHECK(app.Main().Document().seed == 1);
  CHECK_FALSE(app.EditDraft("[1, 2]"));
  CHECK_FALSE(app.EditDraft("{not json"));
  imgui.Frame(app);
}

TEST_CASE("compare mode's CSV holds every method's rows as their own stats.csv", "[viewer][truth]") {
  HeadlessImGui imgui;
  viewer::App app(RepoHost());
  MakeTiny(app);
  app.SetCompare(true);
  app.RunGenerations(2);
  for (int i = 0; i < 400 && app.Running(); ++i) imgui.Frame(app);
  REQUIRE_FALSE(app.Running());
  const base::Json runs = Parse(app.CompareStateJson());
  REQUIRE(runs.size() == 5);
  const std::string csv = app.CompareCsv();
  for (const base::Json& run : runs) {
    const std::string stats = run["statsCsv"].get<std::string>(), method = run["method"].get<std::string>();
    CHECK(run["generation"] == 2);
    const std::string firstRow = stats.substr(stats.find('\n') + 1);
    std::string prefixed;
    for (std::size_t at = 0; at < firstRow.size();) {
      const std::size_t end = firstRow.find('\n', at);
      prefixed += method + "," + firstRow.substr(at, end - at + 1);
      at = end + 1;
    }
    CHECK(csv.find(prefixed) != std::string::npos);
  }
  CHECK(csv.rfind("method,generation,", 0) == 0);
  app.SetCompare(false);
  CHECK_FALSE(app.Comparing());
}

}  // namespace kgp
