// What the two GLFW shells of the viewer share — the browser app (web/main.cpp, Emscripten's
// GLFW + WebGL2) and kgp-gui (native/gui/main.cpp, GLFW + OpenGL 3): window and Dear ImGui
// set-up (ImGui's GLFW backend and our own renderer, shell/gl_renderer.h), the per-frame calls
// around viewer::App::Frame, scaling for high-DPI displays, and reading the experiment presets
// from a (real or packaged) folder.
#ifndef KGP_SHELL_SHELL_H
#define KGP_SHELL_SHELL_H

#include <string>
#include <vector>

#include "core/viewer/app.h"

struct GLFWwindow;

namespace kgp::shell {

/// Reads a whole file; false with `error` set if it cannot.
bool ReadTextFile(const std::string& path, std::string* text, std::string* error);
/// Writes a whole file; false with `error` set if it cannot.
bool WriteTextFile(const std::string& path, const std::string& text, std::string* error);
/// Every *.json file of `folder`, sorted by name, as presets.
std::vector<viewer::Preset> LoadPresets(const std::string& folder);

/// The lessons of `folder`: every NN-id.md card with its NN-id.json experiment, sorted by
/// name (a card without its experiment is left out).
std::vector<viewer::LessonFiles> LoadLessons(const std::string& folder);

/// Creates the window with an OpenGL (ES) 3 context, the ImGui context, ImGui's GLFW backend
/// and the renderer; nullptr if GLFW, the context or the renderer cannot be created (the
/// renderer's reason is printed on stderr).
GLFWwindow* OpenWindow(const char* title, int width, int height);
/// Fonts and sizes for `scale` device pixels per logical pixel and the user's `textScale`
/// (viewer::App::TextScale); call again when either changes, between frames.
void SetUiScale(float scale, float textScale = 1);
/// Starts an ImGui frame (after polling events).
void BeginFrame();
/// Renders the frame into the window's back buffer (which can then be read back).
void RenderFrame(GLFWwindow* window);
/// RenderFrame, then presents it; with `draw` false the frame is ended without drawing (the
/// window keeps showing the previous one).
void EndFrame(GLFWwindow* window, bool draw = true);
/// Destroys the backends, the ImGui context and the window.
void CloseWindow(GLFWwindow* window);

}  // namespace kgp::shell

#endif
