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

# Catch2 reports failures by throwing. With Emscripten exceptions cost at run time (every call
# that may throw through a frame with cleanups goes through JavaScript), so only the test
# binaries enable them (kgp_enable_exceptions in tests/); the core, kgp and the web app, which
# never throw or catch, are built without. Natively they are on everywhere, at no cost.
function(kgp_enable_exceptions target)
  if(EMSCRIPTEN)
    target_compile_options(${target} PRIVATE -fexceptions)
    target_link_options(${target} PRIVATE -fexceptions)
  endif()
endfunction()

# Link-time optimisation in native Release builds: the sensor models, the VM and the fitness
# language's small functions inline across files (docs/batch.md, "Speed"). Not for the
# sanitizer builds of the fuzz targets, nor with Emscripten (Debian's ships no LTO system
# libraries, and LTO of our own objects alone made the WebAssembly kgp slower).
option(KGP_LTO "Link-time optimisation in native Release builds" ON)
if(KGP_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT KGP_BUILD_FUZZERS AND NOT EMSCRIPTEN)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT kgp_ipo_supported OUTPUT kgp_ipo_error LANGUAGES C CXX)
  if(kgp_ipo_supported)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  else()
    message(STATUS "Link-time optimisation unavailable: ${kgp_ipo_error}")
  endif()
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
