// Bad input for the viewer, fed where the browser feeds it: files through App::OpenText (the
// Open... button, a dropped file), experiments through App::LoadExperimentText (share links,
// the test API) and fitness scripts through App::ApplyFitness (the editor's Apply). First a
// corpus of hand-made bad inputs, then deterministic random mutations of good ones: the
// assets, runs' stats.csv files and a report's summary.json (a fixed seed: every run feeds
// the same cases). Each case must end with the input taken, or refused with a located error
// and an error message on show; the test API's answer must be valid JSON; and the viewer must
// go on: frames draw, the run steps and Reset works.
//
// Built natively and for WebAssembly, where ctest runs it under node with the web app's stack
// and checks on stack overflow: there a trap, an uncaught exception, a stack overflow or
// memory beyond the module's limit ends the process. KGP_FUZZ_SCALE=N multiplies the number of
// random cases (default 1); a failing case is written to viewer_fuzz_failure.txt.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/base/json.h"
#include "core/base/rng.h"
#include "core/viewer/app.h"
#include "imgui.h"
#include "imgui_internal.h"
#include "tests/exp/exp_test_util.h"
#include "tests/viewer/viewer_test_util.h"

using namespace kgp;
using exp::testing::ReadFromRepo;

namespace {

const char* const kExperiments[] = {"obstacle_tree", "obstacle_linear", "obstacle_adf", "obstacle_ma",
                                    "obstacle_arl",  "wall_tree",       "wall_arl",     "light_linear",
                                    "light_ma",      "light_adf"};
const char* const kOtherAssets[] = {"assets/worlds/obstacle_arena.json", "assets/worlds/light_island.json",
                                    "assets/fitness/obstacle_avoidance.fit", "assets/fitness/wall_following.fit",
                                    "assets/fitness/light_avoidance.fit", "assets/studies/paper.json"};
const char* const kMethods[] = {"tree", "linear", "adf", "ma", "arl"};

// A file to open: its name (which tells nothing: the content decides), its bytes and, for
// JSON, the document (mutations start from it).
struct Input {
  Input(std::string n, std::string t) : name(std::move(n)), text(std::move(t)) {}
  std::string name, text;
  base::Json doc;
};

int Scale() {
  const char* s = std::getenv("KGP_FUZZ_SCALE");
  return s && std::atoi(s) > 0 ? std::atoi(s) : 1;
}

std::string Repo(const std::string& path) {
  std::string text, error;
  REQUIRE(ReadFromRepo(path, &text, &error));
  return text;
}

// Every good input the mutations start from.
struct Corpus {
  std::vector<Input> experiments;  // the asset files (worlds and scripts by path) ...
  std::vector<Input> resolved;     // ... and self-contained, as share links carry them
  std::vector<Input> results;      // stats.csv files and a summary.json
  std::vector<Input> others;       // worlds, scripts, a study
  std::vector<Input> scripts;      // fitness scripts

  std::vector<const Input*> Files() const {
    std::vector<const Input*> all;
    for (const auto* group : {&experiments, &resolved, &results, &others})
      for (const Input& i : *group) all.push_back(&i);
    return all;
  }
};

const Corpus& GoodInputs() {
  static const Corpus corpus = [] {
    Corpus c;
    viewer::App app(viewer::testing::RepoHost());  // no frames: no ImGui context needed
    for (const char* name : kExperiments) {
      const std::string file = std::string("assets/experiments/") + name + ".json";
      c.experiments.push_back({file, Repo(file)});
      base::Diagnostics ds;
      REQUIRE(app.LoadExperimentText(c.experiments.back().text, file, &ds));
      c.resolved.push_back({"assets/experiments/share link", app.ExperimentJson()});
    }
    for (const char* method : kMethods) c.results.push_back({"run/stats.csv", viewer::testing::RunStatsCsv(method, 3)});
    c.results.push_back({"study/summary.json", viewer::testing::SummaryJson()});
    for (const char* file : kOtherAssets) {
      c.others.push_back({file, Repo(file)});
      if (std::string(file).find(".fit") != std::string::npos) c.scripts.push_back(c.others.back());
    }
    c.scripts.push_back({"inline", "param alpha = 3;\nlet m = (m1 + m2) / 2;\nif collided then -1 else alpha * m - max(s) / 1023"});
    for (auto* group : {&c.experiments, &c.resolved, &c.results}) {
      for (Input& in : *group) {
        base::Diagnostics ds;
        if (in.name.find(".csv") == std::string::npos) REQUIRE(base::ParseJson(in.text, &in.doc, &ds));
      }
    }
    return c;
  }();
  return corpus;
}

// [SECTION] Mutations ---------------------------------------------------------------------------

std::size_t Below(base::Rng& rng, std::size_t n) { return n == 0 ? 0 : base::UniformInt(rng, static_cast<std::uint32_t>(n)); }

template <typename T, std::size_t N>
const T& Pick(base::Rng& rng, const T (&items)[N]) { return items[Below(rng, N)]; }

// Bytes and tokens that JSON, CSV and the fitness language treat specially.
const char* const kTokens[] = {
    "{", "}", "[", "]", "\"", ",", ":", "\\", "\\u", "\\ud800", "\\u0000", "null", "true", "-", "e", "1e308",
    "1e999", "-0", "NaN", "nan", "inf", "-inf", "\n", "\r\n", "\t", " ", "\"kgp\": \"experiment/1\"",
    "\"kgp\": \"report/1\"", "generation,", "#", "(", ")", "/", "*", "let ", "param ", "if ", "then ", "else ",
    "m1", "s[", "l[9]", "sum(s)", "max(", "clamp(", "1/0", "0/0", "\xff", "\xc3", "\xe2\x82", "\xed\xa0\x80",
    "\xf4\x90\x80\x80", "\xef\xbb\xbf", "\x01", "\x1b", "", "\xc2\xa0",
    "99999999999999999999", "9007199254740993", "-2147483649", "[[[[[[[[", "]]]]]]]]", "{\"a\":{\"a\":{\"a\":"};

const char* const kNumbers[] = {"0", "-1", "1", "0.5", "-0", "1e308", "-1e308", "1e-320", "4", "100000", "100001",
                                "2147483648", "9007199254740993", "18446744073709551616", "1e999", "3.5", "NaN"};

// A token as bytes (the empty one stands for a NUL byte, which a C string cannot hold).
std::string Token(base::Rng& rng) {
  const std::string token = Pick(rng, kTokens);
  return token.empty() ? std::string(1, '\0') : token;
}

// One random edit of the bytes of `s`; `other` is another input to splice with.
void MutateOnce(base::Rng& rng, std::string* s, const std::string& other) {
  const std::size_t at = Below(rng, s->size() + 1);
  switch (Below(rng, 9)) {
    case 0:
      if (!s->empty()) (*s)[Below(rng, s->size())] ^= static_cast<char>(1u << Below(rng, 8));
      break;
    case 1:
      if (!s->empty()) (*s)[Below(rng, s->size())] = static_cast<char>(Below(rng, 256));
      break;
    case 2: s->insert(at, Token(rng)); break;
    case 3: s->erase(at, 1 + Below(rng, 16)); break;
    case 4: {
      const std::size_t from = Below(rng, s->size() + 1);
      s->insert(at, s->substr(from, 1 + Below(rng, 64)));
      break;
    }
    case 5: s->resize(at); break;
    case 6: *s = s->substr(0, at) + other.substr(Below(rng, other.size() + 1)); break;
    case 7: {  // a number replaced by an awkward one
      const std::size_t digit = s->find_first_of("0123456789", at);
      if (digit == std::string::npos) break;
      const std::size_t end = s->find_first_not_of("0123456789.eE+-", digit);
      s->replace(digit, (end == std::string::npos ? s->size() : end) - digit, Pick(rng, kNumbers));
      break;
    }
    default:
      for (std::size_t n = 1 + Below(rng, 8); n > 0; --n) s->insert(at, 1, static_cast<char>(Below(rng, 256)));
      break;
  }
}

std::string MutateBytes(base::Rng& rng, std::string s, const std::string& other) {
  for (std::size_t n = 1 + Below(rng, 4); n > 0; --n) MutateOnce(rng, &s, other);
  return s;
}

// A value of the wrong type, out of range, empty, long or deep.
base::Json AwkwardValue(base::Rng& rng) {
  switch (Below(rng, 16)) {
    case 0: return nullptr;
    case 1: return Below(rng, 2) == 0;
    case 2: return -1;
    case 3: return 0;
    case 4: return 1e308;
    case 5: return -1e308;
    case 6: return 0.5;
    case 7: return std::uint64_t{1} << 63;
    case 8: return "";
    case 9: return Pick(rng, {"tree", "linear", "adf", "ma", "arl", "brick", "lamp", "obstacle", "x"});
    case 10: return "../worlds/missing.json";
    case 11: return base::Json::array();
    case 12: return base::Json::object();
    case 13: return base::Json::array({1, 2});
    case 14: {  // nested up to just past the parser's limit
      base::Json deep = 1;
      for (std::size_t n = 40 + Below(rng, 30); n > 0; --n) deep = base::Json::array({deep});
      return deep;
    }
    default: return base::Json(std::vector<double>(1 + Below(rng, 3000), 7));
  }
}

// A value of `doc` with the way to reach it from its container.
struct Slot {
  base::Json* value;
  base::Json* parent;  // nullptr for the root
  std::string key;     // in an object parent
  std::size_t index;   // in an array parent
};

void CollectSlots(base::Json* j, base::Json* parent, const std::string& key, std::size_t index, std::vector<Slot>* out) {
  out->push_back({j, parent, key, index});
  if (j->is_object())
    for (auto it = j->begin(); it != j->end(); ++it) CollectSlots(&it.value(), j, it.key(), 0, out);
  else if (j->is_array())
    for (std::size_t i = 0; i < j->size(); ++i) CollectSlots(&(*j)[i], j, "", i, out);
}

// One random edit of the document `doc`: a value replaced, removed, copied elsewhere, or a key added.
void MutateDocument(base::Rng& rng, base::Json* doc) {
  std::vector<Slot> slots;
  CollectSlots(doc, nullptr, "", 0, &slots);
  const Slot& s = slots[Below(rng, slots.size())];
  switch (Below(rng, 5)) {
    case 0:
    case 1: *s.value = AwkwardValue(rng); break;
    case 2:
      if (s.parent && s.parent->is_object()) s.parent->erase(s.key);
      else if (s.parent) s.parent->erase(s.index);
      break;
    case 3: {
      const base::Json copy = *slots[Below(rng, slots.size())].value;
      *s.value = copy;
      break;
    }
    default:
      if (s.value->is_object()) (*s.value)[Below(rng, 2) ? "from_the_future" : "kgp"] = AwkwardValue(rng);
      else if (s.value->is_array()) s.value->push_back(AwkwardValue(rng));
      break;
  }
}

std::string MutateJson(base::Rng& rng, base::Json doc) {
  for (std::size_t n = 1 + Below(rng, 3); n > 0; --n) MutateDocument(rng, &doc);
  return Below(rng, 2) ? doc.dump() : base::DumpJson(doc);
}

// One random edit of the cells of a CSV text.
std::string MutateCsv(base::Rng& rng, const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    std::vector<std::string> cells;
    const std::string line = text.substr(start, nl - start);
    for (std::size_t c = 0;;) {
      const std::size_t comma = line.find(',', c);
      cells.push_back(line.substr(c, comma == std::string::npos ? std::string::npos : comma - c));
      if (comma == std::string::npos) break;
      c = comma + 1;
    }
    rows.push_back(cells);
    start = nl + 1;
  }
  for (std::size_t n = 1 + Below(rng, 3); n > 0; --n) {
    std::vector<std::string>& row = rows[Below(rng, rows.size())];
    if (row.empty()) row.emplace_back();
    const std::size_t cell = Below(rng, row.size());
    switch (Below(rng, 6)) {
      case 0:
      case 1: row[cell] = Pick(rng, {"nan", "inf", "-inf", "", "x", "1e308", "1e309", "-1", "1,2", "\"", "0x10",
                                     "18446744073709551616", "generation", "2147483648", " 1", "1 "});
        break;
      case 2: row.erase(row.begin() + static_cast<std::ptrdiff_t>(cell)); break;
      case 3: rows.insert(rows.begin() + static_cast<std::ptrdiff_t>(Below(rng, rows.size() + 1)), row); break;
      case 4: row.push_back(kNumbers[Below(rng, sizeof kNumbers / sizeof kNumbers[0])]); break;
      default: rows.erase(rows.begin() + static_cast<std::ptrdiff_t>(Below(rng, rows.size()))); break;
    }
    if (rows.empty()) break;
  }
  const char* eol = Below(rng, 4) == 0 ? "\r\n" : "\n";
  std::string out;
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) out += (c ? "," : "") + row[c];
    out += eol;
  }
  return out;
}

// [SECTION] The harness -------------------------------------------------------------------------

class Harness {
 public:
  Harness() : app_(viewer::testing::RepoHost()), start_(std::chrono::steady_clock::now()) { imgui_.Frame(app_); }

  /// A file opened with Open... (App::OpenText); true if it was taken.
  bool Open(const Input& in) {
    base::Diagnostics ds;
    const bool ok = app_.OpenText(in.text, in.name, &ds);
    return Check(ok, in.name, ds, in.text, "OpenText");
  }
  /// An experiment as a share link or the test API hands it over (App::LoadExperimentText).
  bool Load(const std::string& text) {
    base::Diagnostics ds;
    const bool ok = app_.LoadExperimentText(text, "assets/experiments/share link", &ds);
    return Check(ok, "experiment", ds, text, "LoadExperimentText");
  }
  /// A script applied from the fitness editor (App::ApplyFitness).
  bool Apply(const std::string& source) {
    base::Diagnostics ds;
    const bool ok = app_.ApplyFitness(source, &ds);
    return Check(ok, "fitness", ds, source, "ApplyFitness");
  }

  viewer::App& Viewer() { return app_; }
  int Frame() { return imgui_.Frame(app_); }

  /// Prints what was fed ("what: N cases, A taken, R refused, S s").
  void Report(const char* what) const {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::printf("%s: %d cases, %d taken, %d refused, %.1f s\n", what, cases_, taken_, cases_ - taken_, seconds);
    std::fflush(stdout);
  }
  int Cases() const { return cases_; }
  int Taken() const { return taken_; }

 private:
  static bool Located(const base::Diagnostic& d) { return d.line > 0 || !d.path.empty(); }

  void Fail(const std::string& why, const std::string& input, const char* entry, const base::Diagnostics& ds = {}) {
    std::ofstream("viewer_fuzz_failure.txt", std::ios::binary) << input;
    FAIL(entry << ", case " << cases_ << ": " << why << " (the input is in viewer_fuzz_failure.txt)\n"
               << base::FormatDiagnostics("input", ds));
  }

  // The answer to one case, then the viewer goes on: what was taken is drawn and run; now and
  // then a frame, a step and a reset show that a refusal left it working.
  bool Check(bool ok, const std::string& file, const base::Diagnostics& ds, const std::string& input,
             const char* entry) {
    ++cases_;
    base::Json answer;
    base::Diagnostics ignored;
    if (!base::ParseJson(viewer::LoadResultJson(ok, file, ds), &answer, &ignored) || answer["ok"] != ok)
      Fail("the test API's answer is not valid JSON", input, entry);
    if (!ok) {
      bool located = false;
      for (const base::Diagnostic& d : ds) located = located || (d.severity == base::Severity::kError && Located(d));
      if (!located) Fail("refused without a located error", input, entry, ds);
      const viewer::AppState s = app_.State();
      if (!s.messageError || s.message.empty()) Fail("refused without an error message", input, entry);
    } else {
      ++taken_;
      app_.Step(kSteps);
      Frame();
    }
    if (cases_ % 97 == 0) {
      Frame();
      app_.Step(1);
      if (!base::ParseJson(app_.StateJson(), &answer, &ignored)) Fail("state() is not valid JSON", input, entry);
    }
    if (cases_ % 1009 == 0 && !app_.Reset()) Fail("Reset failed", input, entry);
    return ok;
  }

  static constexpr int kSteps = 8;  // control steps run after an input is taken
  viewer::testing::HeadlessImGui imgui_;
  viewer::App app_;
  std::chrono::steady_clock::time_point start_;
  int cases_ = 0, taken_ = 0;
};

std::string Repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

}  // namespace

TEST_CASE("bad files are refused with a located error and the viewer goes on", "[viewer][fuzz]") {
  const Corpus& good = GoodInputs();
  Harness h;
  const std::string experiment = good.experiments.front().text, summary = good.results.back().text;
  const std::string png("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x01\0\0\0\x01\x08\x06\0\0\0\x1f\x15\xc4\x89", 33);
  const std::vector<Input> bad = {
      {"empty.json", ""},
      {"blank.json", " \n\t\r\n"},
      {"picture.png", png},
      {"nul.json", std::string("{\"kgp\": \"experiment/1\"\0}", 25)},
      {"latin1.json", "{\"kgp\": \"experiment/1\", \"name\": \"caf\xe9\"}"},
      {"surrogate.json", "{\"name\": \"\xed\xa0\x80\"}"},
      {"overlong.json", "{\"name\": \"\xc0\xaf\"}"},
      {"cut.json", experiment.substr(0, experiment.size() / 2)},
      {"cut-summary.json", summary.substr(0, summary.size() / 3)},
      {"bom-csv.csv", "\xef\xbb\xbfgeneration,best_fitness\n0,1\n"},
      {"deep.json", Repeat("[", 100000)},
      {"deep-object.json", Repeat("{\"a\":", 5000)},
      {"controls.json", "\x01\x02\x1b[31m{}"},
      {"huge.json", "{\"name\": \"" + std::string(viewer::kMaxOpenBytes, 'a') + "\"}"},
      {"numbers.json", "{\"kgp\": \"experiment/1\", \"seed\": 1e999}"},
      {"report.json", "{\"kgp\": \"report/1\"}"},
      {"stats.csv", "generation,best_fitness\n0,nan\n1,\n"},
      {"header.csv", "generation\n"},
      {"world.json", good.others.front().text},
      {"script.fit", good.scripts.front().text},
  };
  for (const Input& in : bad) {
    INFO(in.name);
    CHECK_FALSE(h.Open(in));
    h.Frame();
    const ImGuiWindow* message = ImGui::FindWindowByName("Message");
    REQUIRE(message != nullptr);
    CHECK(message->Active);  // the refusal is on show, over the world
    CHECK(h.Viewer().State().message.find(in.name.substr(0, in.name.find('.'))) != std::string::npos);
  }
  // A byte order mark is skipped; the picture and the NUL byte are reported where they are.
  base::Diagnostics ds;
  CHECK(h.Viewer().OpenText("\xef\xbb\xbf" + experiment, "assets/experiments/bom.json", &ds));
  ds.clear();
  CHECK_FALSE(h.Viewer().OpenText(png, "picture.png", &ds));
  REQUIRE(ds.size() == 1);
  CHECK(base::FormatDiagnostic("picture.png", ds[0]) ==
        "picture.png:1:1: not text: a byte that is not UTF-8 (0x89); is it a binary file?");
  ds.clear();
  CHECK_FALSE(h.Viewer().OpenText(std::string("{\n  \"a\": \0", 10), "nul.json", &ds));
  CHECK(base::FormatDiagnostic("nul.json", ds.at(0)) == "nul.json:2:8: not text: a NUL byte; is it a binary file?");
  ds.clear();
  CHECK_FALSE(h.Viewer().OpenText(std::string(viewer::kMaxOpenBytes + 1, 'a'), "big.json", &ds));
  CHECK(ds.at(0).message.find("too long") == 0);

  // Bad scripts stay in the editor with their diagnostics; the one in force stays.
  const std::string inForce = h.Viewer().Main().Document().task.source;
  for (const std::string& script : {std::string("1 + \xff"), std::string("1 +\0 2", 6), std::string("1 \x01\x1b + 2"),
                                    Repeat("1 + ", 25000) + "1", Repeat("(", 100000), std::string(3 << 20, '#')}) {
    CHECK_FALSE(h.Apply(script));
    CHECK(h.Viewer().Main().Document().task.source == inForce);
  }
  CHECK(h.Apply("42"));
  h.Viewer().Play();
  for (int i = 0; i < 5; ++i) h.Frame();
  CHECK(h.Viewer().Reset());
  h.Report("corpus");
}

TEST_CASE("random edits of good files never trap the viewer", "[viewer][fuzz]") {
  const std::vector<const Input*> files = GoodInputs().Files();
  Harness h;
  base::Rng rng(20240611, 1);
  const int cases = 60000 * Scale();
  for (int i = 0; i < cases; ++i) {
    const Input& base = *files[Below(rng, files.size())];
    const Input& other = *files[Below(rng, files.size())];
    h.Open({base.name, MutateBytes(rng, base.text, other.text)});
  }
  h.Report("byte edits of files");
  CHECK(h.Cases() == cases);
}

TEST_CASE("random edits of experiments never trap the viewer", "[viewer][fuzz]") {
  const Corpus& good = GoodInputs();
  Harness h;
  base::Rng rng(20240611, 2);
  const int cases = 30000 * Scale();
  for (int i = 0; i < cases; ++i) {
    const bool resolved = Below(rng, 2) == 0;
    const Input& base = (resolved ? good.resolved : good.experiments)[Below(rng, good.experiments.size())];
    if (Below(rng, 8) == 0) h.Load(MutateBytes(rng, base.text, base.text));
    else if (resolved) h.Load(MutateJson(rng, base.doc));
    else h.Open({base.name, MutateJson(rng, base.doc)});
  }
  h.Report("edits of experiments");
  CHECK(h.Taken() > 0);
}

TEST_CASE("random edits of results files never trap the viewer", "[viewer][fuzz]") {
  const Corpus& good = GoodInputs();
  Harness h;
  base::Rng rng(20240611, 3);
  const int cases = 40000 * Scale();
  for (int i = 0; i < cases; ++i) {
    const Input& base = good.results[Below(rng, good.results.size())];
    const bool summary = base.name.find("summary") != std::string::npos;
    h.Open({base.name, summary ? MutateJson(rng, base.doc) : MutateCsv(rng, base.text)});
  }
  h.Report("edits of results");
  CHECK(h.Taken() > 0);
}

TEST_CASE("random edits of fitness scripts never trap the viewer", "[viewer][fuzz]") {
  const Corpus& good = GoodInputs();
  Harness h;
  base::Rng rng(20240611, 4);
  const int cases = 60000 * Scale();
  for (int i = 0; i < cases; ++i) {
    const Input& base = good.scripts[Below(rng, good.scripts.size())];
    const Input& other = good.scripts[Below(rng, good.scripts.size())];
    h.Apply(MutateBytes(rng, base.text, other.text));
  }
  h.Report("edits of fitness scripts");
  CHECK(h.Taken() > 0);
}
