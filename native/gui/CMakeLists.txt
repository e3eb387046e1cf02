# kgp-gui: the viewer on the desktop (GLFW + OpenGL 3). shell.cpp is shared with web/.
find_package(glfw3 3.3 QUIET)
find_package(OpenGL QUIET)
if(NOT glfw3_FOUND OR NOT OPENGL_FOUND)
  message(STATUS "kgp-gui skipped: GLFW 3.3 or OpenGL development files not found (run scripts/setup)")
  return()
endif()
add_executable(kgp-gui main.cpp png.cpp shell.cpp "${IMGUI_DIR}/backends/imgui_impl_glfw.cpp"
                       "${IMGUI_DIR}/backends/imgui_impl_opengl3.cpp")
target_link_libraries(kgp-gui PRIVATE kgp_viewer glfw OpenGL::GL ${CMAKE_DL_LIBS})
target_include_directories(kgp-gui SYSTEM PRIVATE "${IMGUI_DIR}")
set_source_files_properties(main.cpp png.cpp shell.cpp PROPERTIES COMPILE_OPTIONS "${KGP_WARNINGS}")
set_target_properties(kgp-gui PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
