# kgp_shell: the GLFW + Dear ImGui shell the two viewer programs share — the browser app (web/,
# Emscripten's GLFW on WebGL2) and kgp-gui (native/gui/, GLFW on OpenGL 3). It holds the
# window and ImGui set-up with ImGui's GLFW backend, our own OpenGL (ES) 3 renderer
# (gl_renderer.cpp, in place of ImGui's OpenGL 3 backend) and the per-frame calls around
# viewer::App.
set(KGP_IMGUI_BACKENDS "${IMGUI_DIR}/backends/imgui_impl_glfw.cpp")

if(NOT EMSCRIPTEN)
  find_package(glfw3 3.3 QUIET)
  find_package(OpenGL QUIET)
  if(NOT glfw3_FOUND OR NOT OPENGL_FOUND)
    message(STATUS "kgp_shell (and kgp-gui) skipped: GLFW 3.3 or OpenGL development files not found (run scripts/setup)")
    return()
  endif()
endif()

add_library(kgp_shell STATIC shell.cpp gl_renderer.cpp ${KGP_IMGUI_BACKENDS})
target_link_libraries(kgp_shell PUBLIC kgp_viewer)
target_include_directories(kgp_shell SYSTEM PUBLIC "${IMGUI_DIR}")
set_source_files_properties(shell.cpp gl_renderer.cpp PROPERTIES COMPILE_OPTIONS "${KGP_WARNINGS}")
if(EMSCRIPTEN)
  target_link_options(kgp_shell PUBLIC -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2)
else()
  target_link_libraries(kgp_shell PUBLIC glfw OpenGL::GL ${CMAKE_DL_LIBS})
endif()
