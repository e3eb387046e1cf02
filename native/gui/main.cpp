// kgp-gui: the viewer as a desktop program (GLFW + OpenGL 3). Setup, a frame loop, shutdown;
// files come from the command line, drag and drop, or the desktop's file dialog (zenity).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <GL/gl.h>
#include <GLFW/glfw3.h>

#include "core/viewer/app.h"
#include "imgui.h"
#include "native/gui/png.h"
#include "shell/shell.h"

namespace {

const char kHelp[] =
    "usage: kgp-gui [FILE|FOLDER] [--assets DIR] [--generations N] [--screenshot FILE.png]\n\n"
    "The KheperaGP viewer on the desktop: the same windows as the browser app. Space plays or\n"
    "pauses, '.' steps, 'r' resets; drop a file onto the window to open it.\n\n"
    "  FILE                an experiment to run (default: the obstacle avoidance preset), or\n"
    "                      results to browse: a run's stats.csv or a report's summary.json\n"
    "  FOLDER              a report folder (its summary.json) or a run folder (its stats.csv)\n"
    "  --assets DIR        the assets folder (presets); found next to the program by default\n"
    "  --generations N     evolve N generations at full speed after opening, then pause\n"
    "  --screenshot FILE   save the window as a PNG (after --generations, if given) and quit;\n"
    "                      prints the run's state as JSON (the Results window's, if one is open)\n";

struct Options {
  std::string experiment, assets, screenshot;
  int generations = 0;
};

bool ParseArgs(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= argc) return false;
      *out = argv[++i];
      return true;
    };
    std::string v;
    if (a == "-h" || a == "--help") {
      std::fputs(kHelp, stdout);
      std::exit(0);
    } else if (a == "--assets") {
      if (!value(&o->assets)) return false;
    } else if (a == "--screenshot") {
      if (!value(&o->screenshot)) return false;
    } else if (a == "--generations") {
      if (!value(&v) || (o->generations = std::atoi(v.c_str())) <= 0) return false;
    } else if (a[0] != '-' && o->experiment.empty()) {
      o->experiment = a;
    } else {
      return false;
    }
  }
  return true;
}

bool IsFolder(const std::string& path) {
  return access((path + "/experiments").c_str(), R_OK) == 0;
}

// The assets folder: given, in the current folder, or in the checkout the program was built in.
std::string FindAssets(const std::string& given) {
  if (!given.empty()) return given;
  if (IsFolder("assets")) return "assets";
  char exe[4096];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    std::string dir(exe, static_cast<std::size_t>(n));
    for (int up = 0; up < 4; ++up) {
      dir = dir.substr(0, dir.find_last_of('/'));
      if (IsFolder(dir + "/assets")) return dir + "/assets";
    }
  }
  return "assets";
}

// A path from the desktop's file dialog, or "" when there is none or it was cancelled.
std::string AskPath(const std::string& zenityArgs) {
  if (std::system("command -v zenity >/dev/null 2>&1") != 0) return "";
  std::FILE* p = popen(("zenity " + zenityArgs + " 2>/dev/null").c_str(), "r");
  if (!p) return "";
  char buf[4096];
  std::string path = std::fgets(buf, sizeof buf, p) ? buf : "";
  pclose(p);
  while (!path.empty() && (path.back() == '\n' || path.back() == '\r')) path.pop_back();
  return path;
}

kgp::viewer::App* gApp = nullptr;

// A folder stands for the results in it: a report's summary.json, else a run's stats.csv.
std::string ResolvePath(const std::string& path) {
  if (access((path + "/.").c_str(), F_OK) != 0) return path;
  for (const char* name : {"/summary.json", "/stats.csv"})
    if (access((path + name).c_str(), R_OK) == 0) return path + name;
  return path;
}

// Opens `path` in the app; false with the reason in `error`. `*read` tells whether the file
// could be read (a file the app then refuses shows the app's own message).
bool OpenPath(const std::string& path, std::string* error, bool* read = nullptr) {
  const std::string file = ResolvePath(path);
  std::string text;
  kgp::base::Diagnostics ds;
  if (!kgp::shell::ReadTextFile(file, &text, error)) return false;
  if (read) *read = true;
  if (gApp->OpenText(text, file, &ds)) return true;
  *error = kgp::base::FormatDiagnostics(file, ds, text);
  return false;
}

void OpenPath(const std::string& path) {
  std::string error;
  bool read = false;
  if (!OpenPath(path, &error, &read) && !read) gApp->Notify(error, true);
}

kgp::viewer::Host MakeHost(const std::string& assets) {
  kgp::viewer::Host host;
  host.presets = kgp::shell::LoadPresets(assets + "/experiments");
  host.lessons = kgp::shell::LoadLessons(assets + "/lessons");
  host.readFile = kgp::shell::ReadTextFile;
  host.saveFile = [](const std::string& name, const std::string& contents) {
    std::string path = AskPath("--file-selection --save --confirm-overwrite --filename=" + name);
    if (path.empty()) path = name;  // no dialog: the current folder
    std::string error;
    if (kgp::shell::WriteTextFile(path, contents, &error)) gApp->Notify("Saved " + path);
    else gApp->Notify(error, true);
  };
  host.openFile = [] {
    std::string path = AskPath("--file-selection --file-filter='*.json *.csv'");
    if (path.empty()) gApp->Notify("Open a file by passing it on the command line or dropping it onto the window");
    else OpenPath(path);
  };
  host.now = [] { return glfwGetTime(); };
  host.platform = "desktop";
  return host;
}

bool SaveScreenshot(GLFWwindow* window, const std::string& path) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w) * h * 4), flipped(pixels.size());
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y)
    std::copy(pixels.begin() + (h - 1 - y) * row, pixels.begin() + (h - y) * row, flipped.begin() + y * row);
  std::string error;
  return kgp::shell::WriteTextFile(path, kgp::shell::EncodePng(flipped, w, h), &error);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!ParseArgs(argc, argv, &o)) {
    std::fputs(kHelp, stderr);
    return 2;
  }
  GLFWwindow* window = kgp::shell::OpenWindow("KheperaGP", 1440, 900);
  if (!window) {
    std::fputs("kgp-gui: cannot open an OpenGL 3 window\n", stderr);
    return 1;
  }
  float sx = 1, sy = 1;
  glfwGetWindowContentScale(window, &sx, &sy);
  kgp::shell::SetUiScale(sx);
  kgp::viewer::App app(MakeHost(FindAssets(o.assets)));
  gApp = &app;
  glfwSetDropCallback(window, [](GLFWwindow*, int count, const char** paths) {
    if (count > 0) OpenPath(paths[0]);
  });
  std::string error;
  if (!o.experiment.empty() && !OpenPath(o.experiment, &error)) {
    std::fprintf(stderr, "kgp-gui: %s\n", error.c_str());
    return 2;
  }
  if (o.generations > 0) app.RunGenerations(o.generations);
  constexpr int kSettleFrames = 3;  // windows, tables and tab bars size themselves in the first frames
  int frames = 0, rc = 0;
  float textScale = 1;  // the text size the fonts were built for
  while (!glfwWindowShouldClose(window)) {
    if (app.TextScale() != textScale) kgp::shell::SetUiScale(sx, textScale = app.TextScale());
    kgp::shell::BeginFrame();
    app.Frame();
    if (!o.screenshot.empty() && ++frames > kSettleFrames && !app.Busy()) {
      kgp::shell::RenderFrame(window);  // read back before presenting
      rc = SaveScreenshot(window, o.screenshot) ? 0 : 1;
      std::fputs((app.ResultsOpen() ? app.ResultsStateJson() : app.StateJson()).c_str(), stdout);
      break;
    }
    kgp::shell::EndFrame(window, app.WantsRender());
  }
  kgp::shell::CloseWindow(window);
  return rc;
}
