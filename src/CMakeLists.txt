set(GG_CORE_INCLUDE "${PROJECT_SOURCE_DIR}/include")

# common: header-only types, errors and config checks.
add_library(gg_common INTERFACE)
add_library(gg::common ALIAS gg_common)
set_target_properties(gg_common PROPERTIES EXPORT_NAME common)
target_include_directories(gg_common INTERFACE $<BUILD_INTERFACE:${GG_CORE_INCLUDE}>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gg_common INTERFACE Eigen3::Eigen)
target_compile_features(gg_common INTERFACE cxx_std_17)
install(TARGETS gg_common EXPORT graphgainTargets)

gg_add_library(map
  SOURCES map/configs.cpp map/occupancy_map.cpp map/robot_collision.cpp map/state_classifier.cpp
          map/state_classifier_motion.cpp map/robot_footprint.cpp map/scan_integrator.cpp
          map/inner_updater.cpp
          map/terrain_evidence.cpp map/drop_evidence.cpp map/state_description.cpp
  INCLUDE_DIRS ${GG_CORE_INCLUDE}
  PUBLIC_DEPS gg::common gg_octomap
  PRIVATE_DEPS fcl)

gg_add_library(world
  SOURCES world/dense_grid.cpp world/world_spec.cpp world/world_builder.cpp
          world/ground_truth.cpp world/reachability.cpp world/storeys.cpp world/body_check.cpp world/mesh_voxelizer.cpp
          world/known_map.cpp world/scan_floor.cpp world/terrain.cpp
  INCLUDE_DIRS ${GG_CORE_INCLUDE}
  PUBLIC_DEPS gg::common gg::map
  PRIVATE_DEPS gg_octomap assimp::assimp)

gg_add_library(sensor
  SOURCES sensor/simulated_lidar.cpp
  INCLUDE_DIRS ${GG_CORE_INCLUDE}
  PUBLIC_DEPS gg::world)

gg_add_library(io
  SOURCES io/png_writer.cpp io/top_view.cpp io/canvas.cpp io/bitmap_font.cpp
  INCLUDE_DIRS ${GG_CORE_INCLUDE}
  PUBLIC_DEPS gg::common gg::world)

# bench: campaigns and OMPL's benchmark log format (no OMPL headers: the format is text).
gg_add_library(bench
  SOURCES bench/campaign.cpp bench/benchmark_log.cpp bench/planner_problem.cpp
          bench/planner_bench_config.cpp
  INCLUDE_DIRS ${GG_CORE_INCLUDE}
  PUBLIC_DEPS gg::common)

# config reads the YAML files with yaml-cpp (campaign, below, reads the run records with it).
gg_add_library(config
  SOURCES config/yaml_reader.cpp config/world_loader.cpp config/planner_loader.cpp
          config/explore_loader.cpp config/campaign_loader.cpp
          config/planner_bench_loader.cpp config/explore_printer.cpp
  INCLUDE_DIRS ${GG_CORE_INCLUDE}
  PUBLIC_DEPS gg::world gg::sensor gg::gain gg::hull gg::explore gg::bench
  PRIVATE_DEPS yaml-cpp)

# campaign: a campaign's runs as separate processes, their records, and the coverage database
# built from them (src/bench/, above config because it loads each run's exploration config).
gg_add_library(campaign
  SOURCES bench/campaign_runner.cpp bench/coverage_logs.cpp bench/spawn_process.cpp
  INCLUDE_DIRS ${GG_CORE_INCLUDE}
  PUBLIC_DEPS gg::bench
  PRIVATE_DEPS gg::config yaml-cpp)
target_compile_definitions(gg_campaign PRIVATE GG_VERSION="${PROJECT_VERSION}"
                                               GG_OMPL_VERSION="${ompl_VERSION}")

if(GG_BUILD_TOOLS)
  # The tools' planning iteration, a library of its own so that the tests run what the tool runs.
  add_library(gg_plan_session STATIC tools/plan_session.cpp)
  target_include_directories(gg_plan_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
  target_link_libraries(gg_plan_session PUBLIC gg::config gg::sensor gg::planners_gain)
  gg_set_target_properties(gg_plan_session)
  add_executable(graphgain tools/graphgain_main.cpp tools/world_command.cpp tools/scan_command.cpp
                           tools/plan_command.cpp tools/plan_picture.cpp tools/explore_command.cpp
                           tools/bench_command.cpp tools/planner_bench_command.cpp)
  target_link_libraries(graphgain PRIVATE gg_plan_session gg::config gg::io gg::sensor
                                          gg::planners_gain gg::explore gg::campaign CLI11::CLI11
                                          yaml-cpp)
  # Where `graphgain explore` finds scripts/plot_exploration: the source tree, or the install.
  target_compile_definitions(graphgain PRIVATE
    GG_SOURCE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts"
    GG_INSTALL_SCRIPTS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/graphgain/scripts"
    GG_VERSION="${PROJECT_VERSION}")
  install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_exploration ${PROJECT_SOURCE_DIR}/scripts/report
                   ${PROJECT_SOURCE_DIR}/scripts/slurm_campaign.sbatch
          DESTINATION ${CMAKE_INSTALL_DATADIR}/graphgain/scripts)
  gg_set_target_properties(graphgain)
  install(TARGETS graphgain RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The hull and gain modules (OMPL-free) have their own list file.
include(${CMAKE_CURRENT_SOURCE_DIR}/hull_gain.cmake)

# explore: the exploration loop (coverage metrics, robot, global graph, the loop). Its sources
# never include OMPL: the local stage's OMPL objects live behind planners/local_stage.h.
gg_add_library(explore
  SOURCES explore/coverage_meter.cpp explore/explore_config.cpp explore/global_graph.cpp
          explore/robot_driver.cpp explore/frontiers.cpp explore/floor_edges.cpp explore/explorer.cpp
          explore/explorer_run.cpp explore/explorer_frontiers.cpp explore/explorer_home.cpp
          explore/contact_sensing.cpp explore/frontier_target.cpp
          explore/relocation_attempts.cpp explore/explore_output.cpp explore/explore_rasters.cpp
          explore/graph_reach_meter.cpp
  INCLUDE_DIRS ${GG_CORE_INCLUDE}
  PUBLIC_DEPS gg::map gg::world gg::sensor gg::gain gg::planners_gain gg::io
  PRIVATE_DEPS gg_octomap)
