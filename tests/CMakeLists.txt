find_package(GTest REQUIRED)
include(GoogleTest)

# Real maps from ../shared/data are used when that folder exists; tests skip otherwise.
get_filename_component(GG_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# gg_add_test(<name> SOURCES ... DEPS ...): one GoogleTest executable per module.
function(gg_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(${name} PRIVATE GG_SHARED_DATA_DIR="${GG_SHARED_DATA_DIR}"
                                             GG_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs"
                                             GG_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
  gg_set_target_properties(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

gg_add_test(test_gg_map SOURCES map/test_occupancy_map.cpp map/test_state_classifier.cpp
            map/test_terrain_evidence.cpp map/test_exact_footprint.cpp map/test_ray_keys.cpp
            map/test_deck_evidence.cpp map/test_edge_arrival.cpp
            map/test_step_evidence.cpp
            DEPS gg::map gg::config gg::sensor)
gg_add_test(test_gg_world SOURCES world/test_world.cpp world/test_mesh_voxelizer.cpp
                                 world/test_railing_alcove.cpp world/test_scan_floor.cpp
                                 world/test_terrain.cpp world/test_storeys.cpp
            DEPS gg::world gg::config gg::sensor gg::io gg_octomap)
gg_add_test(test_gg_explore SOURCES explore/test_coverage_meter.cpp explore/test_loop_parts.cpp
                                   explore/test_global_stage.cpp explore/test_graph_reach_meter.cpp
                                   explore/test_storey_coverage.cpp explore/test_floor_edges.cpp
                                   explore/test_storey_pictures.cpp
            DEPS gg::explore gg::config)
gg_add_test(test_gg_bench SOURCES bench/test_benchmark_log.cpp bench/test_planner_problem.cpp
            bench/test_campaign_sweep.cpp bench/test_campaign_runner.cpp
            bench/test_coverage_logs.cpp
            DEPS gg::bench gg::campaign gg::config yaml-cpp)
# The configuration loaders and the effective configuration they print (with the loaders' own
# key recorder, hence src/config on the include path).
gg_add_test(test_gg_config SOURCES config/test_explore_printer.cpp DEPS gg::config yaml-cpp)
target_include_directories(test_gg_config PRIVATE "${PROJECT_SOURCE_DIR}/src/config")
# The run files and their one definition (docs/metrics.schema.json, read with yaml-cpp).
gg_add_test(test_gg_explore_output SOURCES explore/test_explore_output.cpp
            DEPS gg::explore yaml-cpp)
# Whole explorations of a small world: an integration test (too slow for the sanitizer pass).
add_executable(test_gg_explorer explore/test_explorer.cpp)
target_link_libraries(test_gg_explorer PRIVATE gg::explore gg::config GTest::gtest_main)
target_compile_definitions(test_gg_explorer PRIVATE GG_TESTS_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                   GG_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
gg_set_target_properties(test_gg_explorer)
gtest_discover_tests(test_gg_explorer DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 600)
gg_add_test(test_gg_io SOURCES io/test_png_writer.cpp io/test_canvas.cpp io/test_bitmap_font.cpp DEPS gg::io)
gg_add_test(test_gg_sensor SOURCES sensor/test_lidar.cpp DEPS gg::sensor gg::config gg_octomap)

# The command-line tool on every built-in world, and its refusal of bad input (non-zero exit).
if(GG_BUILD_TOOLS)
  file(GLOB_RECURSE GG_BUILTIN_WORLDS RELATIVE "${PROJECT_SOURCE_DIR}/configs/worlds"
       "${PROJECT_SOURCE_DIR}/configs/worlds/*.yaml")
  foreach(world ${GG_BUILTIN_WORLDS})
    string(REPLACE "/" "_" name "${world}")
    add_test(NAME cli_world_${name}
             COMMAND graphgain world --config "${PROJECT_SOURCE_DIR}/configs/worlds/${world}"
                     --out "${CMAKE_CURRENT_BINARY_DIR}/cli/${name}")
    set_tests_properties(cli_world_${name} PROPERTIES LABELS cli TIMEOUT 300)
  endforeach()
  foreach(method graph unknown)
    add_test(NAME cli_plan_railing_room_${method}
             COMMAND graphgain plan --config "${PROJECT_SOURCE_DIR}/configs/worlds/railing_room.yaml"
                     --gain ${method} --out "${CMAKE_CURRENT_BINARY_DIR}/cli/plan_${method}")
    set_tests_properties(cli_plan_railing_room_${method} PROPERTIES LABELS cli TIMEOUT 300
                         PASS_REGULAR_EXPRESSION "Exact solution")
  endforeach()
  foreach(bad bad_world_unknown_key bad_world_start_in_wall)
    add_test(NAME cli_rejects_${bad}
             COMMAND graphgain world --config "${CMAKE_CURRENT_SOURCE_DIR}/data/${bad}.yaml"
                     --out "${CMAKE_CURRENT_BINARY_DIR}/cli/${bad}")
    set_tests_properties(cli_rejects_${bad} PROPERTIES LABELS cli WILL_FAIL TRUE)
  endforeach()
  # Exit codes: 2 bad input (with the precise reason), 3 nothing to plan.
  add_test(NAME cli_plan_exits_3_without_viewpoint
           COMMAND sh -c "\"$<TARGET_FILE:graphgain>\" plan --config \"${PROJECT_SOURCE_DIR}/configs/worlds/unit/box_room.yaml\" --floor frontier --out \"${CMAKE_CURRENT_BINARY_DIR}/cli/exit3\" >\"${CMAKE_CURRENT_BINARY_DIR}/cli/exit3.log\" 2>&1; test $? -eq 3 && grep -q '^planner: *attempt_guard (the graph stopped growing; OMPL status Timeout)' \"${CMAKE_CURRENT_BINARY_DIR}/cli/exit3.log\"")
  add_test(NAME cli_world_exits_2_on_start_in_wall
           COMMAND sh -c "\"$<TARGET_FILE:graphgain>\" world --config \"${CMAKE_CURRENT_SOURCE_DIR}/data/bad_world_start_in_wall.yaml\" --out \"${CMAKE_CURRENT_BINARY_DIR}/cli/exit2\" 2>&1 | grep -q 'inside an obstacle' && { \"$<TARGET_FILE:graphgain>\" world --config \"${CMAKE_CURRENT_SOURCE_DIR}/data/bad_world_start_in_wall.yaml\" --out \"${CMAKE_CURRENT_BINARY_DIR}/cli/exit2\" >/dev/null 2>&1; test $? -eq 2; }")
  set_tests_properties(cli_plan_exits_3_without_viewpoint cli_world_exits_2_on_start_in_wall
                       PROPERTIES LABELS cli TIMEOUT 300)
  # graphgain explore: outputs, byte-identical determinism, SIGINT, bad input.
  add_test(NAME cli_explore
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_explore_cli.sh $<TARGET_FILE:graphgain>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli/explore)
  set_tests_properties(cli_explore PROPERTIES LABELS cli TIMEOUT 600)
  # Issue #22's worlds at the shipped settings, both gains, explored out: the office's 0.9 m
  # doors and the 1.1 m passage.
  foreach(world office narrow_passage)
    add_test(NAME cli_explore_${world}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_explore_world_cli.sh
                     $<TARGET_FILE:graphgain> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/cli/${world} ${world})
    set_tests_properties(cli_explore_${world} PROPERTIES LABELS cli TIMEOUT 900)
  endforeach()
  # The 80 m x 80 m outdoor field on sloped, noisy ground, in short form: 150 s simulated, 35 %
  # observed (seed 1 has 46 % with Graph Gain, 44 % with Unknown Gain; both reach 100 % later).
  add_test(NAME cli_explore_outdoor
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_explore_world_cli.sh
                   $<TARGET_FILE:graphgain> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/cli/outdoor outdoor 150 0.35)
  set_tests_properties(cli_explore_outdoor PROPERTIES LABELS cli TIMEOUT 900)
  # graphgain bench: a tiny campaign through ompl_benchmark_statistics, schema, shards, report.
  add_test(NAME cli_bench
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_bench_cli.sh $<TARGET_FILE:graphgain>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli/bench)
  set_tests_properties(cli_bench PROPERTIES LABELS cli TIMEOUT 600)
  # graphgain bench planner: saved problems through OMPL's Benchmark into runtime.db.
  add_test(NAME cli_bench_planner
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_bench_planner_cli.sh
                   $<TARGET_FILE:graphgain> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/cli/bench_planner)
  set_tests_properties(cli_bench_planner PROPERTIES LABELS cli TIMEOUT 600)
  # metrics.json, the plotting fixture and plot_exploration against docs/metrics.schema.json.
  add_test(NAME metrics_schema
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_metrics_schema.sh
                   $<TARGET_FILE:graphgain> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/metrics_schema)
  set_tests_properties(metrics_schema PROPERTIES LABELS cli TIMEOUT 300)
  # The plotting script on a synthetic but complete exploration folder (77: no matplotlib).
  add_test(NAME plot_exploration
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_plot_exploration.sh
                   ${CMAKE_CURRENT_BINARY_DIR}/plot_test)
  set_tests_properties(plot_exploration PROPERTIES LABELS cli TIMEOUT 300 SKIP_RETURN_CODE 77)
  # The tool's planning iteration on floors at any height, ramps, real maps and far coordinates.
  gg_add_test(test_gg_real_input SOURCES integration/test_real_input.cpp DEPS gg_plan_session)
  # A world of three storeys in a short form: the loop runs on it and reports every storey.
  add_test(NAME cli_explore_garage
           COMMAND graphgain explore --config "${PROJECT_SOURCE_DIR}/configs/explore/garage.yaml"
                   --max-sim-time 40 --no-pictures --out "${CMAKE_CURRENT_BINARY_DIR}/cli/explore_garage")
  set_tests_properties(cli_explore_garage PROPERTIES LABELS cli TIMEOUT 600
                       PASS_REGULAR_EXPRESSION "storey 0: +observed [1-9][0-9]\\.[0-9]+ %, graph reach [0-9.]+ %, visited")
  # The whole loop on the storey --probe-z picks: the garage's middle deck.
  add_test(NAME cli_explore_garage_middle_deck
           COMMAND graphgain explore --config "${PROJECT_SOURCE_DIR}/configs/explore/garage.yaml"
                   --start 3,15 --probe-z 3.55 --max-sim-time 30 --no-pictures
                   --out "${CMAKE_CURRENT_BINARY_DIR}/cli/explore_garage_middle")
  set_tests_properties(cli_explore_garage_middle_deck PROPERTIES LABELS cli TIMEOUT 600
                       PASS_REGULAR_EXPRESSION "storey 1: +observed [1-9][0-9]\\.[0-9]+ %, graph reach [0-9.]+ %, visited")
  add_test(NAME cli_explore_rejects_a_bad_start
           COMMAND graphgain explore --config "${PROJECT_SOURCE_DIR}/configs/explore/garage.yaml"
                   --start 3,x --out "${CMAKE_CURRENT_BINARY_DIR}/cli/explore_bad_start")
  set_tests_properties(cli_explore_rejects_a_bad_start PROPERTIES LABELS cli WILL_FAIL TRUE)
  if(EXISTS "${GG_SHARED_DATA_DIR}/geb079.bt")
    add_test(NAME cli_world_geb079
             COMMAND graphgain world --config "${PROJECT_SOURCE_DIR}/configs/real_maps/geb079.yaml"
                     --probe-z 0.65 --out "${CMAKE_CURRENT_BINARY_DIR}/cli/geb079")
    set_tests_properties(cli_world_geb079 PROPERTIES LABELS cli TIMEOUT 300)
    # A minute of exploration on the real scan as ground truth, with the terrain evidence on the
    # scan floor model's floor (docs/decisions/0014-scan-floor-model.md): 99 % observed within
    # the minute (seed 1 has it after 22 s).
    add_test(NAME cli_explore_geb079
             COMMAND graphgain explore --config "${PROJECT_SOURCE_DIR}/configs/explore/geb079.yaml"
                     --max-sim-time 60 --no-pictures --out "${CMAKE_CURRENT_BINARY_DIR}/cli/explore_geb079")
    set_tests_properties(cli_explore_geb079 PROPERTIES LABELS cli TIMEOUT 600
                         PASS_REGULAR_EXPRESSION "coverage: +observed (99|100)\\.[0-9]+ %")
  endif()
endif()

include(${CMAKE_CURRENT_SOURCE_DIR}/hull_gain_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/planner_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/docs_tests.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/cluster_tests.cmake)
