# Fuzzing every input a user can give, one target each (tests/fuzz/<name>_fuzz.cpp):
#   fitness        the fitness language (.fit scripts)
#   snapshot       snapshots, the saved state `kgp run --resume` reads
#   world          world/1 files, then a short simulation of what loads
#   experiment     experiment/1 files (and a run folder's experiment.json), then a short run
#   controller     controller/1 files (best.json, kgp eval), then a few control steps
#   program        program text of each method (first byte: the method), then runs and breeding
#   study          study/1 plans (kgp batch) and batch.json (kgp batch --status, kgp report)
#   classic_world  Khepera Simulator 2.0 .world files (kgp import-world)
#   stats          stats.csv (kgp report, the viewer), then the report's statistics and page
#   summary        a report's summary.json (the viewer)
#   compiled       the program engine: random trees with functions and linear programs from the
#                  bytes, compiled code against the reference interpreters
#   lesson         the viewer's lesson cards (assets/lessons/*.md)
# The targets over JSON formats share a structure-aware mutator (json_mutator.h); all share
# fuzz_common.h.
#
# Always (native builds): <name>_fuzz_replay feeds every file of the seed corpus corpus/<name>
# once through the target (and, for the JSON targets, a few mutants of each), as the ctest test
# native.<name>.fuzz_corpus, so a fixed crash stays fixed.
#
# With -DKGP_BUILD_FUZZERS=ON and clang: the libFuzzer binaries <name>_fuzz, with ASan and UBSan:
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
#         -DCMAKE_C_COMPILER=clang -DKGP_BUILD_FUZZERS=ON
#   cmake --build build/fuzz --target <name>_fuzz
#   mkdir -p build/fuzz/<name> && build/fuzz/tests/fuzz/<name>_fuzz build/fuzz/<name> \
#         tests/fuzz/corpus/<name> -dict=tests/fuzz/<name>.dict -max_len=<bytes> -timeout=10 \
#         -max_total_time=900
# with -max_len 4096 for fitness, program and compiled, 65536 for the others (classic worlds hold
# an 8000-word bitmap: about 25 kB). New inputs go to build/fuzz/<name>; add a crash reproducer
# (once fixed) to the seed corpus.

# kgp_fuzz_target(NAME [SOURCES...]): NAME_fuzz.cpp (with SOURCES, files of the core outside
# kgp_core) as NAME_fuzz_replay (the ctest test native.NAME.fuzz_corpus over corpus/NAME) and,
# with KGP_BUILD_FUZZERS, as the libFuzzer binary NAME_fuzz over the instrumented core
# (kgp_fuzz_core).
function(kgp_fuzz_target name)
  add_executable(${name}_fuzz_replay ${name}_fuzz.cpp replay_main.cpp ${ARGN})
  target_link_libraries(${name}_fuzz_replay PRIVATE kgp_core)
  target_compile_options(${name}_fuzz_replay PRIVATE ${KGP_WARNINGS})
  target_compile_definitions(${name}_fuzz_replay PRIVATE KGP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME native.${name}.fuzz_corpus COMMAND ${name}_fuzz_replay "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  if(NOT KGP_BUILD_FUZZERS)
    return()
  endif()
  add_executable(${name}_fuzz ${name}_fuzz.cpp ${ARGN})
  target_link_libraries(${name}_fuzz PRIVATE kgp_fuzz_core)
  target_compile_definitions(${name}_fuzz PRIVATE KGP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_compile_options(${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

if(KGP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "KGP_BUILD_FUZZERS needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # The whole core, instrumented once for every target (Box2D, a dependency, is not).
  file(GLOB KGP_CORE_FUZZED_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/core/base/*.cpp"
       "${CMAKE_SOURCE_DIR}/core/sim/*.cpp" "${CMAKE_SOURCE_DIR}/core/fitness/*.cpp"
       "${CMAKE_SOURCE_DIR}/core/gp/*.cpp" "${CMAKE_SOURCE_DIR}/core/exp/*.cpp")
  add_library(kgp_fuzz_core STATIC ${KGP_CORE_FUZZED_SOURCES})
  target_include_directories(kgp_fuzz_core PUBLIC "${CMAKE_SOURCE_DIR}")
  target_link_libraries(kgp_fuzz_core PUBLIC kgp_header_deps box2d)
  target_compile_definitions(kgp_fuzz_core PUBLIC EIGEN_DONT_VECTORIZE EIGEN_MPL2_ONLY)  # as kgp_core
  target_compile_options(kgp_fuzz_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
endif()

foreach(name fitness snapshot world experiment controller program study classic_world stats summary compiled)
  kgp_fuzz_target(${name})
endforeach()
kgp_fuzz_target(lesson "${CMAKE_SOURCE_DIR}/core/viewer/lesson.cpp")  # the card parser needs no ImGui
