# kgp: the command-line tool. Thin: parses arguments, reads files, calls the core.
file(GLOB KGP_CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(kgp ${KGP_CLI_SOURCES})
target_link_libraries(kgp PRIVATE kgp_core)
target_compile_options(kgp PRIVATE ${KGP_WARNINGS})
target_compile_definitions(kgp PRIVATE KGP_VERSION="${PROJECT_VERSION}")
set_target_properties(kgp PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
if(EMSCRIPTEN)
  # The same CLI runs under node (`node --no-experimental-fetch build/web/kgp.js ...`), which is
  # how WebAssembly benchmarks and native-vs-web determinism checks are made.
  target_link_options(kgp PRIVATE -sNODERAWFS=1 -sEXIT_RUNTIME=1 -sALLOW_MEMORY_GROWTH=1)
endif()
