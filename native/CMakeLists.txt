# Native shells. kgp (cli/) also builds with Emscripten to run under node for benchmarks and
# cross-platform checks; kgp-gui (gui/) is the desktop viewer.
add_subdirectory(cli)
if(KGP_BUILD_VIEWER AND NOT EMSCRIPTEN)
  add_subdirectory(gui)
endif()
