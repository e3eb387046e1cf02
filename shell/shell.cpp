#include "shell/shell.h"

#include <dirent.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "backends/imgui_impl_glfw.h"
#include "imgui.h"
#include "shell/gl_renderer.h"

#include <GLFW/glfw3.h>

namespace kgp::shell {

namespace {

std::unique_ptr<GlRenderer> gRenderer;  // the one window's renderer, from OpenWindow to CloseWindow
constexpr float kBackground[4] = {0.11f, 0.12f, 0.14f, 1};

}  // namespace

bool ReadTextFile(const std::string& path, std::string* text, std::string* error) {
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    *error = "cannot open '" + path + "': " + std::strerror(errno);
    return false;
  }
  text->clear();
  char buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text->append(buf, n);
  const int failure = std::ferror(f) ? (errno != 0 ? errno : EIO) : 0;
  std::fclose(f);
  if (failure != 0) *error = "cannot read '" + path + "': " + std::strerror(failure);
  return failure == 0;
}

bool WriteTextFile(const std::string& path, const std::string& text, std::string* error) {
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  bool ok = f && std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (f && std::fclose(f) != 0) ok = false;
  if (!ok) *error = "cannot write '" + path + "': " + std::strerror(errno != 0 ? errno : EIO);
  return ok;
}

namespace {

// The names of the files of `folder` that end in `suffix`, sorted.
std::vector<std::string> FilesEndingIn(const std::string& folder, const std::string& suffix) {
  std::vector<std::string> names;
  if (DIR* dir = opendir(folder.c_str())) {
    while (dirent* e = readdir(dir)) {
      std::string name = e->d_name;
      if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        names.push_back(name);
    }
    closedir(dir);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

std::vector<viewer::LessonFiles> LoadLessons(const std::string& folder) {
  std::vector<viewer::LessonFiles> lessons;
  for (const std::string& card : FilesEndingIn(folder, ".md")) {
    viewer::LessonFiles f;
    std::string error;
    f.cardFile = folder + "/" + card;
    f.experimentFile = f.cardFile.substr(0, f.cardFile.size() - 3) + ".json";
    if (ReadTextFile(f.cardFile, &f.cardText, &error) && ReadTextFile(f.experimentFile, &f.experimentText, &error))
      lessons.push_back(std::move(f));
  }
  return lessons;
}

std::vector<viewer::Preset> LoadPresets(const std::string& folder) {
  const std::vector<std::string> names = FilesEndingIn(folder, ".json");
  std::vector<viewer::Preset> presets;
  for (const std::string& name : names) {
    viewer::Preset p;
    std::string error;
    p.file = folder + "/" + name;
    if (ReadTextFile(p.file, &p.text, &error)) presets.push_back(std::move(p));
  }
  return presets;
}

GLFWwindow* OpenWindow(const char* title, int width, int height) {
  if (!glfwInit()) return nullptr;
#ifdef __EMSCRIPTEN__
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
#endif
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  GLFWwindow* window = glfwCreateWindow(width, height, title, nullptr, nullptr);
  if (!window) return nullptr;
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout follows the window; nothing is written
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  gRenderer = std::make_unique<GlRenderer>();
  std::string error;
  if (!gRenderer->Init(&error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    CloseWindow(window);
    return nullptr;
  }
  return window;
}

void SetUiScale(float scale, float textScale) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig font;
  // The pixel font is sharpest at whole multiples of 13 px: the device's scale goes by whole
  // steps; a larger text size is the user's choice, slightly soft.
  font.SizePixels = std::round(13.0f * static_cast<float>(std::max(1, static_cast<int>(scale + 0.5f))) * textScale);
  io.Fonts->AddFontDefault(&font);
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 4;
  style.FrameRounding = 3;
  style.ScaleAllSizes(font.SizePixels / 13.0f);
  ImGui::GetStyle() = style;
  gRenderer->RebuildFontTexture();
}

void BeginFrame() {
  glfwPollEvents();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void RenderFrame(GLFWwindow* window) {
  ImGui::Render();
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  gRenderer->Render(*ImGui::GetDrawData(), w, h, kBackground);
}

void EndFrame(GLFWwindow* window, bool draw) {
  if (!draw) {
    ImGui::Render();
    return;
  }
  RenderFrame(window);
  glfwSwapBuffers(window);
}

void CloseWindow(GLFWwindow* window) {
  gRenderer.reset();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
}

}  // namespace kgp::shell
