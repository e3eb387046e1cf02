// The browser app: viewer::App in Emscripten's GLFW window (WebGL2), driven by the browser's
// animation frames — and idle, drawing nothing, while nothing changes. Setup, a frame function
// and the C entry points web/kgp.js calls (the window.kgp test API, share links, files,
// clipboard, resizing); everything else is the viewer.
#include <emscripten/emscripten.h>

#include <algorithm>
#include <memory>
#include <string>

#include "core/base/json.h"
#include "shell/shell.h"
#include "core/viewer/app.h"
#include "imgui.h"

#include <GLFW/glfw3.h>

namespace {

GLFWwindow* gWindow = nullptr;
std::unique_ptr<kgp::viewer::App> gApp;
std::string gReply;         // the last string returned to JavaScript (valid until the next call)
std::string gClipboard;     // what the page last saw pasted or copied
float gScale = 0;
float gTextScale = 1;  // the text size the fonts were built for (App::TextScale)

const char* Reply(std::string s) {
  gReply = std::move(s);
  return gReply.c_str();
}

// Packaged assets live under /assets (--preload-file); experiments name worlds relative to
// their own folder, which the FileReader sees as ordinary paths.
constexpr const char* kPresetFolder = "/assets/experiments";
constexpr const char* kLessonFolder = "/assets/lessons";
// A share link's experiment, as the viewer names it in messages ("share link: /seed: ...").
constexpr const char* kSharedFile = "/assets/experiments/share link";

EM_JS(void, JsSaveFile, (const char* name, const char* contents), {
  window.kgpShell.saveFile(UTF8ToString(name), UTF8ToString(contents));
});
EM_JS(void, JsOpenFile, (), { window.kgpShell.openFile(); });
EM_JS(void, JsShareLink, (const char* json), { window.kgpShell.shareLink(UTF8ToString(json)); });
EM_JS(void, JsCopy, (const char* text), { window.kgpShell.copy(UTF8ToString(text)); });

void SetClipboard(void*, const char* text) {
  gClipboard = text;
  JsCopy(text);
}
const char* GetClipboard(void*) { return gClipboard.c_str(); }

kgp::viewer::Host MakeHost() {
  kgp::viewer::Host host;
  host.presets = kgp::shell::LoadPresets(kPresetFolder);
  host.lessons = kgp::shell::LoadLessons(kLessonFolder);
  host.readFile = kgp::shell::ReadTextFile;
  host.saveFile = [](const std::string& name, const std::string& contents) { JsSaveFile(name.c_str(), contents.c_str()); };
  host.openFile = [] { JsOpenFile(); };
  host.shareLink = [](const std::string& json) { JsShareLink(json.c_str()); };
  host.now = [] { return emscripten_get_now() * 0.001; };
  host.platform = "web";
  return host;
}

// --- Drawing only when the picture can change ------------------------------------------------
// Paused and left alone, the viewer would draw the same picture every animation frame (in
// software WebGL, a core kept busy): such frames are skipped whole — no ImGui frame, no drawing;
// the canvas keeps showing the last one. Input and every entry point below that changes
// anything call Wake(); the frames then run for kSettleSeconds, which ImGui needs after an
// event (hover, tooltips, windows and tables that size themselves over a few frames).
constexpr double kSettleSeconds = 0.5;
// While a text field has the keyboard its cursor blinks (ImGui: shown 0.8 s, hidden 0.4 s of
// every 1.2 s); a frame every 0.2 s shows that (2 Hz would alias with it and hardly blink).
constexpr double kCaretFrameSeconds = 0.2;

double gAwakeUntil = 0;        // seconds (Now()); frames run until then
double gLastFrame = 0;         // when the last frame ran
unsigned gFramesDrawn = 0;     // frames drawn onto the canvas since the start
unsigned gFramesRun = 0;       // ImGui frames run (drawn or not: turbo draws few), which see input

double Now() { return emscripten_get_now() * 0.001; }
void Wake() { gAwakeUntil = std::max(gAwakeUntil, Now() + kSettleSeconds); }

// Whether this animation frame has to run: the run or "watch the best" moves (and the picture
// settles after it stops), something woke the viewer recently, or a text cursor blinks.
bool FrameNeeded(double now) {
  if (gApp->Animating()) gAwakeUntil = now + kSettleSeconds;
  if (now < gAwakeUntil) return true;
  return ImGui::GetIO().WantTextInput && now - gLastFrame >= kCaretFrameSeconds;
}

void Frame() {
  const double now = Now();
  if (!FrameNeeded(now)) return;
  gLastFrame = now;
  ++gFramesRun;
  if (gApp->TextScale() != gTextScale) kgp::shell::SetUiScale(gScale, gTextScale = gApp->TextScale());
  kgp::shell::BeginFrame();
  gApp->Frame();
  const bool draw = gApp->WantsRender();
  kgp::shell::EndFrame(gWindow, draw);
  if (draw) ++gFramesDrawn;
}

// Text handed over by web/kgp.js: bytes in the heap with their length (so NUL bytes and
// bytes that are not UTF-8 reach the viewer, which refuses them with a message).
std::string Text(const char* bytes, int length) {
  return bytes && length > 0 ? std::string(bytes, static_cast<std::size_t>(length)) : std::string();
}

}  // namespace

// The entry points web/kgp.js calls. Every one that changes anything calls Wake(), so that the
// frame loop draws the change (see FrameNeeded); the ones that only read do not.
extern "C" {

// Something happened on the page (web/kgp.js calls it from its input listeners).
EMSCRIPTEN_KEEPALIVE void kgp_wake() { Wake(); }
// Frames drawn onto the canvas since the start (a paused page left alone draws none).
EMSCRIPTEN_KEEPALIVE double kgp_frames_drawn() { return gFramesDrawn; }
// ImGui frames run so far (web/kgp.js holds input back until a frame has seen a press).
EMSCRIPTEN_KEEPALIVE double kgp_frames_run() { return gFramesRun; }

// Canvas size in device pixels and the device pixel ratio (web/kgp.js calls it on resize).
EMSCRIPTEN_KEEPALIVE void kgp_resize(int width, int height, float scale) {
  if (!gWindow) return;
  Wake();
  glfwSetWindowSize(gWindow, width, height);
  if (scale != gScale) kgp::shell::SetUiScale(gScale = scale, gTextScale);
}

EMSCRIPTEN_KEEPALIVE const char* kgp_state() { return Reply(gApp->StateJson()); }
EMSCRIPTEN_KEEPALIVE void kgp_start() { Wake(); gApp->Play(); }
EMSCRIPTEN_KEEPALIVE void kgp_pause() { Wake(); gApp->Pause(); }
EMSCRIPTEN_KEEPALIVE void kgp_reset() { Wake(); gApp->Reset(); }
EMSCRIPTEN_KEEPALIVE void kgp_step(int steps) { Wake(); gApp->Step(steps); }
EMSCRIPTEN_KEEPALIVE void kgp_run_generations(int count) { Wake(); gApp->RunGenerations(count); }
EMSCRIPTEN_KEEPALIVE int kgp_busy() { return gApp->Busy() ? 1 : 0; }
EMSCRIPTEN_KEEPALIVE void kgp_set_speed(int speed) {
  Wake();
  if (speed >= 0 && speed < kgp::viewer::kSpeedCount) gApp->SetSpeed(static_cast<kgp::viewer::Speed>(speed));
}
EMSCRIPTEN_KEEPALIVE void kgp_set_compare(int on) { Wake(); gApp->SetCompare(on != 0); }
EMSCRIPTEN_KEEPALIVE void kgp_watch_best() { Wake(); gApp->WatchBest(); }
EMSCRIPTEN_KEEPALIVE void kgp_continue() { Wake(); gApp->Continue(); }
// The Experiment panel's draft: a JSON patch merged into it (1 if it was an object), applied
// by a restart (1 if it loaded), or dropped.
EMSCRIPTEN_KEEPALIVE int kgp_edit_draft(const char* patch, int length) { Wake(); return gApp->EditDraft(Text(patch, length)) ? 1 : 0; }
EMSCRIPTEN_KEEPALIVE int kgp_apply_draft() { Wake(); return gApp->ApplyDraft() ? 1 : 0; }
EMSCRIPTEN_KEEPALIVE void kgp_discard_draft() { Wake(); gApp->DiscardDraft(); }
EMSCRIPTEN_KEEPALIVE void kgp_set_text_scale(double scale) { Wake(); gApp->SetTextScale(static_cast<float>(scale)); }
EMSCRIPTEN_KEEPALIVE const char* kgp_compare_csv() { return Reply(gApp->CompareCsv()); }
EMSCRIPTEN_KEEPALIVE void kgp_export_comparison() { gApp->ExportComparison(); }
// Opens a lesson by its id (#lesson=ID links): 1 if it opened.
EMSCRIPTEN_KEEPALIVE int kgp_open_lesson(const char* id, int length) { Wake(); return gApp->OpenLesson(Text(id, length)) ? 1 : 0; }
// The lessons' ids, in menu order: a JSON array.
EMSCRIPTEN_KEEPALIVE const char* kgp_lessons() { return Reply(kgp::base::Json(gApp->LessonIds()).dump()); }
// Compare mode's runs: [{method, generation, bestFitness}, ...].
EMSCRIPTEN_KEEPALIVE const char* kgp_compare_state() { return Reply(gApp->CompareStateJson()); }
EMSCRIPTEN_KEEPALIVE const char* kgp_stats_csv() { return Reply(gApp->StatsCsv()); }
EMSCRIPTEN_KEEPALIVE const char* kgp_experiment_json() { return Reply(gApp->ExperimentJson()); }
EMSCRIPTEN_KEEPALIVE const char* kgp_best_controller_json() { return Reply(gApp->BestControllerJson()); }
EMSCRIPTEN_KEEPALIVE void kgp_notify(const char* message, int length, int error) {
  Wake();
  gApp->Notify(Text(message, length), error != 0);
}
// One wheel event in notches (web/kgp.js turns the browser's pixel, line and page deltas into
// them; positive y is wheel up), added as ImGui's GLFW backend adds a native one.
EMSCRIPTEN_KEEPALIVE void kgp_wheel(double x, double y) {
  Wake();
  ImGuiIO& io = ImGui::GetIO();
  io.MouseWheelH += static_cast<float>(x);
  io.MouseWheel += static_cast<float>(y);
}
EMSCRIPTEN_KEEPALIVE void kgp_set_clipboard(const char* text, int length) { Wake(); gClipboard = Text(text, length); }
// The longest file kgp_open_file takes (the page reads no more of a file than one byte past it).
EMSCRIPTEN_KEEPALIVE double kgp_max_open_bytes() { return static_cast<double>(kgp::viewer::kMaxOpenBytes); }

// An experiment (a share link's, or the test API's): {ok, errors, warnings}.
EMSCRIPTEN_KEEPALIVE const char* kgp_load_experiment(const char* json, int length) {
  Wake();
  kgp::base::Diagnostics ds;
  bool ok = gApp->LoadExperimentText(Text(json, length), kSharedFile, &ds);
  return Reply(kgp::viewer::LoadResultJson(ok, "experiment", ds));
}

// A file the user opened: an experiment, a stats.csv or a summary.json (App::OpenText).
EMSCRIPTEN_KEEPALIVE const char* kgp_open_file(const char* name, int nameLength, const char* text, int length) {
  Wake();
  kgp::base::Diagnostics ds;
  const std::string file = Text(name, nameLength);
  bool ok = gApp->OpenText(Text(text, length), file, &ds);
  return Reply(kgp::viewer::LoadResultJson(ok, file, ds));
}

EMSCRIPTEN_KEEPALIVE const char* kgp_results_state() { return Reply(gApp->ResultsStateJson()); }

// Replaces the running evolution's fitness script: {ok, errors: ["fitness:line:col: message", ...], warnings}.
EMSCRIPTEN_KEEPALIVE const char* kgp_set_fitness(const char* source, int length) {
  Wake();
  kgp::base::Diagnostics ds;
  bool ok = gApp->ApplyFitness(Text(source, length), &ds);
  return Reply(kgp::viewer::LoadResultJson(ok, "fitness", ds));
}

// Where world point (x, y) mm is drawn, in canvas device pixels: {x, y, visible}.
EMSCRIPTEN_KEEPALIVE const char* kgp_world_to_screen(double x, double y) {
  float sx = 0, sy = 0;
  bool visible = gApp->WorldToScreen(x, y, &sx, &sy);
  return Reply(kgp::base::Json({{"x", sx}, {"y", sy}, {"visible", visible}}).dump());
}

}  // extern "C"

int main() {
  gWindow = kgp::shell::OpenWindow("KheperaGP", 1280, 800);
  if (!gWindow) return 1;
  ImGuiIO& io = ImGui::GetIO();
  io.SetClipboardTextFn = SetClipboard;  // Emscripten's GLFW has no clipboard
  io.GetClipboardTextFn = GetClipboard;
  kgp::shell::SetUiScale(gScale = 1);
  gApp = std::make_unique<kgp::viewer::App>(MakeHost());
  EM_ASM({ window.kgpShell.started(); });
  Wake();
  emscripten_set_main_loop(Frame, 0, false);
  return 0;
}
