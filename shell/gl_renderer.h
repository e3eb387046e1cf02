// kgp::shell::GlRenderer: draws Dear ImGui's draw data with OpenGL ES 3 / WebGL2 (the browser
// app) or desktop OpenGL 3 (kgp-gui), in place of ImGui's stock OpenGL 3 backend.
//
// The stock backend saves and restores the GL state around every frame (some twenty glGet and
// glIsEnabled calls); in WebGL each one is a getParameter call, which stalls software
// rendering. Nothing else draws into the viewer's context, so this renderer never reads GL
// state: every frame it sets all the state it draws with — viewport, blending, scissor, no
// depth, stencil or culling, its program, vertex array, buffers and textures — and leaves it so.
#ifndef KGP_SHELL_GL_RENDERER_H
#define KGP_SHELL_GL_RENDERER_H

#include <string>

struct ImDrawData;
struct ImDrawList;
struct ImDrawCmd;

namespace kgp::shell {

class GlRenderer {
 public:
  /// The GL context must be current; call Init before anything else.
  GlRenderer() = default;
  /// Deletes the GL objects (the context must still be current).
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  /// Loads the GL functions (desktop), builds the shader program, vertex array and buffers,
  /// and the font texture of the current ImGui context; false with `error` set if the GL
  /// functions cannot be loaded or the shaders do not compile or link.
  bool Init(std::string* error);
  /// Rebuilds the font texture from ImGui's font atlas (after its fonts change) and hands it
  /// to ImGui as the atlas's texture id.
  void RebuildFontTexture();
  /// Clears the default framebuffer (`width` × `height` pixels) to `clear` (RGBA, 0–1) and
  /// draws `data` into it.
  void Render(const ImDrawData& data, int width, int height, const float clear[4]);

 private:
  void SetRenderState(const ImDrawData& data);
  void DrawList(const ImDrawList& list, const ImDrawData& data);
  void DrawCommand(const ImDrawCmd& cmd, const ImDrawData& data);

  unsigned program_ = 0, vertexArray_ = 0, vertexBuffer_ = 0, indexBuffer_ = 0, fontTexture_ = 0;
  int projectionLocation_ = -1, atlasLocation_ = -1;
  int width_ = 0, height_ = 0;  // this frame's framebuffer, in pixels
  unsigned boundTexture_ = 0;  // the texture this frame last bound (not read back from GL)
};

}  // namespace kgp::shell

#endif
