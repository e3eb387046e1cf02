# kgp-gui: the viewer on the desktop (GLFW + OpenGL 3), over the shell shared with web/.
if(NOT TARGET kgp_shell)
  return()
endif()
add_executable(kgp-gui main.cpp png.cpp)
target_link_libraries(kgp-gui PRIVATE kgp_shell)
target_compile_options(kgp-gui PRIVATE ${KGP_WARNINGS})
set_target_properties(kgp-gui PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
