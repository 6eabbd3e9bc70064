# Tests of the OMPL-free hull and gain modules. Included from tests/CMakeLists.txt.

gg_add_test(test_gg_hull
  SOURCES hull/test_hull_config.cpp hull/test_hull_input.cpp hull/test_delaunay.cpp
          hull/test_chi_shape.cpp hull/test_narrow_gap_filter.cpp hull/test_build_hull.cpp
          hull/test_hull_properties.cpp
  DEPS gg::hull)

# libFuzzer targets. Only clang has libFuzzer; build them in a separate build directory:
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DGG_BUILD_FUZZERS=ON
#   cmake --build build-fuzz --target fuzz_hull && build-fuzz/tests/fuzz_hull -runs=1000000
option(GG_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(GG_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "GG_BUILD_FUZZERS needs clang (libFuzzer); the fuzz targets are skipped")
endif()

# gg_add_fuzz_target(<name> SOURCES ... DEPS ... CORPUS <dir> [INSTRUMENT <targets>...]):
# - always: <name>_replay, the target's LLVMFuzzerTestOneInput driven by a plain main() over the
#   committed corpus, and the ctest <name>_smoke that runs it (any compiler, labels unit;fuzz);
# - with GG_BUILD_FUZZERS and clang: <name>, the libFuzzer executable with ASan and UBSan, and
#   coverage instrumentation of the INSTRUMENT libraries (whose users then link the sanitizers).
function(gg_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "CORPUS" "SOURCES;DEPS;INSTRUMENT" ${ARGN})
  add_executable(${name}_replay ${ARG_SOURCES} fuzz/fuzz_replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${ARG_DEPS})
  target_include_directories(${name}_replay PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  gg_set_target_properties(${name}_replay)
  add_test(NAME ${name}_smoke COMMAND ${name}_replay "${ARG_CORPUS}")
  set_tests_properties(${name}_smoke PROPERTIES LABELS "unit;fuzz" TIMEOUT 120)
  if(GG_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS})
    target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    gg_set_target_properties(${name})
    target_compile_options(${name} PRIVATE ${flags})
    target_link_options(${name} PRIVATE ${flags})
    foreach(lib ${ARG_INSTRUMENT})
      target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
      target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
    endforeach()
  endif()
endfunction()

gg_add_fuzz_target(fuzz_hull SOURCES fuzz/fuzz_hull.cpp DEPS gg::hull
                   CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus_hull" INSTRUMENT gg_hull)

# --- gain module below (owned by the gain engineer) ---

gg_add_test(test_gg_gain
  SOURCES gain/test_point_in_polygon.cpp gain/test_graph_gain.cpp gain/test_graph_gain_hull.cpp
          gain/test_graph_gain_oracle.cpp gain/test_paper_literal.cpp gain/test_unknown_gain.cpp
          gain/test_exploration_ranker.cpp gain/test_gain_config.cpp gain/test_known_columns.cpp
  DEPS gg::gain)

# Graph Gain fast == naive on arbitrary polygons, labels, viewpoints and rules; the committed
# seeds come from fuzz/make_gain_corpus.py.
gg_add_fuzz_target(fuzz_gain SOURCES fuzz/fuzz_gain.cpp DEPS gg::gain
                   CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus_gain" INSTRUMENT gg_gain)
