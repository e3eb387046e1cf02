# Fuzzing the fitness language (tests/fuzz/fitness_fuzz.cpp) and snapshots, the saved state
# `kgp run --resume` reads (tests/fuzz/snapshot_fuzz.cpp).
#
# Always (native builds): fitness_fuzz_replay and snapshot_fuzz_replay feed every file of their
# seed corpus once through the fuzz target, as the ctest tests native.fitness.fuzz_corpus and
# native.snapshot.fuzz_corpus, so a fixed crash stays fixed.
#
# With -DKGP_BUILD_FUZZERS=ON and clang: the libFuzzer binaries fitness_fuzz and snapshot_fuzz,
# with ASan and UBSan:
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
#         -DCMAKE_C_COMPILER=clang -DKGP_BUILD_FUZZERS=ON
#   cmake --build build/fuzz --target fitness_fuzz
#   mkdir -p build/fuzz/corpus && build/fuzz/tests/fuzz/fitness_fuzz build/fuzz/corpus \
#         tests/fuzz/corpus/fitness -dict=tests/fuzz/fitness.dict -jobs=1 -max_total_time=600
#   cmake --build build/fuzz --target snapshot_fuzz
#   mkdir -p build/fuzz/snapshots && build/fuzz/tests/fuzz/snapshot_fuzz build/fuzz/snapshots \
#         tests/fuzz/corpus/snapshot -dict=tests/fuzz/snapshot.dict -max_len=65536 -max_total_time=600
# New inputs go to build/fuzz/corpus (or snapshots); add a crash reproducer (once fixed) to the
# seed corpus.

set(KGP_FITNESS_CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus/fitness")
set(KGP_SNAPSHOT_CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus/snapshot")

add_executable(fitness_fuzz_replay fitness_fuzz.cpp replay_main.cpp)
target_link_libraries(fitness_fuzz_replay PRIVATE kgp_core)
target_compile_options(fitness_fuzz_replay PRIVATE ${KGP_WARNINGS})
add_test(NAME native.fitness.fuzz_corpus COMMAND fitness_fuzz_replay "${KGP_FITNESS_CORPUS}")

add_executable(snapshot_fuzz_replay snapshot_fuzz.cpp replay_main.cpp)
target_link_libraries(snapshot_fuzz_replay PRIVATE kgp_core)
target_compile_options(snapshot_fuzz_replay PRIVATE ${KGP_WARNINGS})
add_test(NAME native.snapshot.fuzz_corpus COMMAND snapshot_fuzz_replay "${KGP_SNAPSHOT_CORPUS}")

if(KGP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "KGP_BUILD_FUZZERS needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(KGP_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g)
  # The language's own sources, all instrumented (the rest of the core is not involved).
  file(GLOB KGP_FUZZED_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/core/base/*.cpp"
       "${CMAKE_SOURCE_DIR}/core/fitness/*.cpp")
  add_executable(fitness_fuzz fitness_fuzz.cpp ${KGP_FUZZED_SOURCES})
  target_include_directories(fitness_fuzz PRIVATE "${CMAKE_SOURCE_DIR}")
  target_link_libraries(fitness_fuzz PRIVATE kgp_header_deps)
  target_compile_options(fitness_fuzz PRIVATE ${KGP_FUZZ_FLAGS})
  target_link_options(fitness_fuzz PRIVATE ${KGP_FUZZ_FLAGS})
  # A resume involves the whole core: all of it instrumented; Box2D (a dependency) is not.
  file(GLOB KGP_CORE_FUZZED_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/core/base/*.cpp"
       "${CMAKE_SOURCE_DIR}/core/sim/*.cpp" "${CMAKE_SOURCE_DIR}/core/fitness/*.cpp"
       "${CMAKE_SOURCE_DIR}/core/gp/*.cpp" "${CMAKE_SOURCE_DIR}/core/exp/*.cpp")
  add_executable(snapshot_fuzz snapshot_fuzz.cpp ${KGP_CORE_FUZZED_SOURCES})
  target_include_directories(snapshot_fuzz PRIVATE "${CMAKE_SOURCE_DIR}")
  target_link_libraries(snapshot_fuzz PRIVATE kgp_header_deps box2d)
  target_compile_options(snapshot_fuzz PRIVATE ${KGP_FUZZ_FLAGS})
  target_link_options(snapshot_fuzz PRIVATE ${KGP_FUZZ_FLAGS})
endif()
