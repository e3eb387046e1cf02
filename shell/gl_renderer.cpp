#include "shell/gl_renderer.h"

#include <cstddef>
#include <cstdint>

#include "imgui.h"

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
// Desktop GL 3 functions are not exported by every libGL: they are loaded at run time with the
// small loader Dear ImGui ships for its own backend (it covers every function used here).
#define IMGL3W_IMPL
#include "backends/imgui_impl_opengl3_loader.h"
#endif

namespace kgp::shell {

namespace {

#ifdef __EMSCRIPTEN__
constexpr const char* kGlslVersion = "#version 300 es\n";
#else
constexpr const char* kGlslVersion = "#version 130\n";
#endif

// Most of what ImGui draws is solid (window and frame backgrounds, the world): its vertices
// all point at the atlas's white pixel. Those fragments skip the texture read, which in
// software rendering is much of a fragment's cost. `projection`'s third column is free (it
// multiplies z, always 0): it carries the white pixel's uv.
constexpr const char* kVertexShader = R"(
uniform mat4 projection;
in vec2 position;
in vec2 uv;
in vec4 colour;
out vec2 fragmentUv;
out vec4 fragmentColour;
flat out int textured;
void main() {
  fragmentUv = uv;
  fragmentColour = colour;
  textured = uv == projection[2].xy ? 0 : 1;
  gl_Position = projection * vec4(position, 0.0, 1.0);
}
)";

constexpr const char* kFragmentShader = R"(
precision mediump float;
uniform sampler2D atlas;
in vec2 fragmentUv;
in vec4 fragmentColour;
flat in int textured;
out vec4 pixel;
void main() {
  pixel = textured == 0 ? fragmentColour : fragmentColour * textureLod(atlas, fragmentUv, 0.0);
}
)";

// Whether a shader's compile or a program's link (`status`, read with `getIv`) succeeded; if
// not, `what` and the log (read with `getLog`) in `error`.
template <typename GetIv, typename GetLog>
bool Succeeded(GLuint object, GLenum status, GetIv getIv, GetLog getLog, const std::string& what, std::string* error) {
  GLint ok = GL_FALSE;
  getIv(object, status, &ok);
  if (ok == GL_TRUE) return true;
  char log[1024] = "";
  getLog(object, static_cast<GLsizei>(sizeof log), nullptr, log);
  *error = what + ": " + log;
  return false;
}

// A compiled shader, or 0 with the compiler's log in `error`.
GLuint CompileShader(GLenum type, const char* body, std::string* error) {
  GLuint shader = glCreateShader(type);
  const GLchar* sources[] = {kGlslVersion, body};
  glShaderSource(shader, 2, sources, nullptr);
  glCompileShader(shader);
  const std::string what = type == GL_VERTEX_SHADER ? "vertex shader" : "fragment shader";
  if (Succeeded(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, what, error)) return shader;
  glDeleteShader(shader);
  return 0;
}

// The linked program of the two shaders, or 0 with the reason in `error`.
GLuint LinkProgram(std::string* error) {
  GLuint vertex = CompileShader(GL_VERTEX_SHADER, kVertexShader, error);
  GLuint fragment = vertex ? CompileShader(GL_FRAGMENT_SHADER, kFragmentShader, error) : 0;
  if (!fragment) {
    if (vertex) glDeleteShader(vertex);
    return 0;
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDetachShader(program, vertex);
  glDetachShader(program, fragment);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  if (Succeeded(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, "shader program", error)) return program;
  glDeleteProgram(program);
  return 0;
}

// Points attribute `name` of `program` at `count` components of ImDrawVert at `offset`.
void VertexAttribute(GLuint program, const char* name, GLint count, GLenum type, bool normalized, std::size_t offset) {
  const GLint location = glGetAttribLocation(program, name);
  if (location < 0) return;  // optimised away: nothing to feed
  glEnableVertexAttribArray(static_cast<GLuint>(location));
  glVertexAttribPointer(static_cast<GLuint>(location), count, type, normalized ? GL_TRUE : GL_FALSE,
                        sizeof(ImDrawVert), reinterpret_cast<const void*>(offset));
}

// Column-major orthographic projection of ImGui's display rectangle onto clip space (y down),
// with the atlas's white pixel in the third column (see kVertexShader).
void Projection(const ImDrawData& data, float m[16]) {
  const float left = data.DisplayPos.x, right = data.DisplayPos.x + data.DisplaySize.x;
  const float top = data.DisplayPos.y, bottom = data.DisplayPos.y + data.DisplaySize.y;
  for (int i = 0; i < 16; ++i) m[i] = 0;
  m[0] = 2 / (right - left);
  m[5] = 2 / (top - bottom);
  m[8] = ImGui::GetIO().Fonts->TexUvWhitePixel.x;
  m[9] = ImGui::GetIO().Fonts->TexUvWhitePixel.y;
  m[10] = -1;
  m[12] = (right + left) / (left - right);
  m[13] = (top + bottom) / (bottom - top);
  m[15] = 1;
}

}  // namespace

GlRenderer::~GlRenderer() {
  if (fontTexture_) glDeleteTextures(1, &fontTexture_);
  if (vertexBuffer_) glDeleteBuffers(1, &vertexBuffer_);
  if (indexBuffer_) glDeleteBuffers(1, &indexBuffer_);
  if (vertexArray_) glDeleteVertexArrays(1, &vertexArray_);
  if (program_) glDeleteProgram(program_);
  if (ImGui::GetCurrentContext()) ImGui::GetIO().BackendRendererName = nullptr;
}

bool GlRenderer::Init(std::string* error) {
#ifndef __EMSCRIPTEN__
  if (imgl3wInit() != 0) {
    *error = "cannot load the OpenGL 3 functions";
    return false;
  }
#endif
  program_ = LinkProgram(error);
  if (!program_) return false;
  projectionLocation_ = glGetUniformLocation(program_, "projection");
  atlasLocation_ = glGetUniformLocation(program_, "atlas");
  glGenBuffers(1, &vertexBuffer_);
  glGenBuffers(1, &indexBuffer_);
  glGenVertexArrays(1, &vertexArray_);
  glBindVertexArray(vertexArray_);  // records the attribute layout and the index buffer
  glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
  VertexAttribute(program_, "position", 2, GL_FLOAT, false, offsetof(ImDrawVert, pos));
  VertexAttribute(program_, "uv", 2, GL_FLOAT, false, offsetof(ImDrawVert, uv));
  VertexAttribute(program_, "colour", 4, GL_UNSIGNED_BYTE, true, offsetof(ImDrawVert, col));
  glBindVertexArray(0);
  ImGui::GetIO().BackendRendererName = "kgp::shell::GlRenderer";
  RebuildFontTexture();
  return true;
}

void GlRenderer::RebuildFontTexture() {
  ImGuiIO& io = ImGui::GetIO();
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  if (!fontTexture_) glGenTextures(1, &fontTexture_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, fontTexture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(fontTexture_)));
}

void GlRenderer::Render(const ImDrawData& data, int width, int height, const float clear[4]) {
  width_ = width;
  height_ = height;
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);  // glClear clears only inside an enabled scissor box
  glClearColor(clear[0], clear[1], clear[2], clear[3]);
  glClear(GL_COLOR_BUFFER_BIT);
  if (width <= 0 || height <= 0 || data.DisplaySize.x <= 0 || data.DisplaySize.y <= 0) return;
  SetRenderState(data);
  for (int i = 0; i < data.CmdListsCount; ++i) DrawList(*data.CmdLists[i], data);
}

void GlRenderer::SetRenderState(const ImDrawData& data) {
  glViewport(0, 0, width_, height_);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_SCISSOR_TEST);
  glUseProgram(program_);
  float projection[16];
  Projection(data, projection);
  glUniformMatrix4fv(projectionLocation_, 1, GL_FALSE, projection);
  glUniform1i(atlasLocation_, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vertexArray_);
  glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);  // not part of the vertex array's state
  boundTexture_ = 0;
  glBindTexture(GL_TEXTURE_2D, 0);
}

void GlRenderer::DrawList(const ImDrawList& list, const ImDrawData& data) {
  // Orphaning the buffers each list lets the driver keep drawing from the previous contents.
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(list.VtxBuffer.Size) * sizeof(ImDrawVert),
               list.VtxBuffer.Data, GL_STREAM_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(list.IdxBuffer.Size) * sizeof(ImDrawIdx),
               list.IdxBuffer.Data, GL_STREAM_DRAW);
  for (const ImDrawCmd& cmd : list.CmdBuffer) {
    if (cmd.UserCallback == nullptr) {
      DrawCommand(cmd, data);
      continue;
    }
    if (cmd.UserCallback != ImDrawCallback_ResetRenderState) cmd.UserCallback(&list, &cmd);
    SetRenderState(data);  // a callback may have changed anything
  }
}

void GlRenderer::DrawCommand(const ImDrawCmd& cmd, const ImDrawData& data) {
  const ImVec2 origin = data.DisplayPos, scale = data.FramebufferScale;
  const float x0 = (cmd.ClipRect.x - origin.x) * scale.x, y0 = (cmd.ClipRect.y - origin.y) * scale.y;
  const float x1 = (cmd.ClipRect.z - origin.x) * scale.x, y1 = (cmd.ClipRect.w - origin.y) * scale.y;
  if (x1 <= x0 || y1 <= y0 || cmd.ElemCount == 0) return;
  glScissor(static_cast<GLint>(x0), static_cast<GLint>(static_cast<float>(height_) - y1), static_cast<GLsizei>(x1 - x0),
            static_cast<GLsizei>(y1 - y0));  // GL's y goes up from the bottom
  const auto texture = static_cast<GLuint>(reinterpret_cast<std::intptr_t>(cmd.GetTexID()));
  if (texture != boundTexture_) glBindTexture(GL_TEXTURE_2D, boundTexture_ = texture);
  const GLenum indexType = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), indexType,
                 reinterpret_cast<const void*>(static_cast<std::uintptr_t>(cmd.IdxOffset) * sizeof(ImDrawIdx)));
}

}  // namespace kgp::shell
