# KheperaGP: one build for native (kgp, kgp-gui, tests) and WebAssembly (core tests under node;
# the viewer web app). Configure through the presets: `cmake --preset native` / `cmake --preset web`.
cmake_minimum_required(VERSION 3.22)
project(KheperaGP VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(KGP_ENABLE_ASSERTS "Keep KGP_ASSERT on in optimised builds" ON)
option(KGP_BUILD_TESTS "Build the Catch2 test suite" ON)
option(KGP_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(KGP_BUILD_VIEWER "Build the Dear ImGui viewer (web app with Emscripten, kgp-gui natively)" ON)

set(KGP_THIRD_PARTY_DIR "${CMAKE_SOURCE_DIR}/third_party" CACHE PATH "Unpacked Debian source packages")

# Determinism (docs/simulator.md, "Determinism"): no FMA contraction, no fast-math, anywhere, for every target
# including Box2D. -fno-math-errno lets sqrt compile to the IEEE instruction everywhere.
add_compile_options(-ffp-contract=off -fno-fast-math -fno-math-errno)
if(KGP_ENABLE_ASSERTS)
  add_compile_definitions(KGP_ENABLE_ASSERTS)
endif()

if(EMSCRIPTEN)
  # Catch2 reports failures by throwing, so the test build enables exceptions in every object
  # and at link time. The core itself never throws or catches.
  add_compile_options(-fexceptions)
  add_link_options(-fexceptions)
endif()

include(cmake/Dependencies.cmake)

set(KGP_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)

add_subdirectory(core)
if(KGP_BUILD_VIEWER)
  add_subdirectory(shell)
endif()
add_subdirectory(native)
if(EMSCRIPTEN AND KGP_BUILD_VIEWER)
  add_subdirectory(web)
endif()
if(KGP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
