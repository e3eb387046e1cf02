# One Catch2 test binary over the whole core; the same sources build natively (ctest, one test
# case per ctest entry) and with Emscripten (one ctest entry running the binary under node).

file(GLOB KGP_TEST_SOURCES CONFIGURE_DEPENDS */*.cpp)
list(FILTER KGP_TEST_SOURCES EXCLUDE REGEX "/(fuzz|web|cli)/")
add_executable(kgp_tests catch_main.cpp ${KGP_TEST_SOURCES})
target_link_libraries(kgp_tests PRIVATE kgp_core)
target_compile_definitions(kgp_tests PRIVATE KGP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(kgp_tests PRIVATE ${KGP_WARNINGS})

# The CLI tests, against this build's kgp (under node for WebAssembly).
if(EMSCRIPTEN)
  set(KGP_CLI_COMMAND node --no-experimental-fetch --stack-size=8000 $<TARGET_FILE:kgp>)
else()
  set(KGP_CLI_COMMAND $<TARGET_FILE:kgp>)
endif()
add_test(NAME cli.kgp COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh ${CMAKE_SOURCE_DIR} ${KGP_CLI_COMMAND})

if(EMSCRIPTEN)
  target_link_options(kgp_tests PRIVATE -sNODERAWFS=1 -sEXIT_RUNTIME=1 -sALLOW_MEMORY_GROWTH=1
                      -sTOTAL_STACK=8388608)
  add_test(NAME wasm.kgp_tests
           COMMAND node --no-experimental-fetch --stack-size=8000 $<TARGET_FILE:kgp_tests> "~[slow]")
else()
  include(/usr/lib/cmake/Catch2/Catch.cmake)
  catch_discover_tests(kgp_tests TEST_PREFIX "native." EXTRA_ARGS "--warn" "NoAssertions")
  add_subdirectory(fuzz)
endif()

# The libm link guard, on the objects of this build (native or WebAssembly).
if(EMSCRIPTEN)
  find_program(KGP_NM NAMES emnm llvm-nm REQUIRED)
else()
  find_program(KGP_NM NAMES nm REQUIRED)
endif()
add_test(NAME link_guard.no_libm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_no_libm.sh ${KGP_NM}
                 $<TARGET_FILE:kgp_base> $<TARGET_FILE:kgp_core> $<TARGET_FILE:box2d>)
