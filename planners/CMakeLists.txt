# All OMPL-facing code lives here; the core (map, sensor, hull, gain) never includes OMPL.
gg_add_library(planners
  SOURCES src/map_validity_checker.cpp src/classifying_motion_validator.cpp
          src/exploration_rrg.cpp src/exploration_rrg_extend.cpp src/exploration_rrg_solve.cpp
          # ExplorationRRG's helpers (as OMPL's planner-family subfolders, e.g. eitstar/).
          src/support/state_adapter.cpp src/support/failure_cell_filter.cpp
          src/support/vch_pruning.cpp src/support/node_grid.cpp
          src/support/vch_memory.cpp src/reach_planner.cpp
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include
  PUBLIC_DEPS gg::map gg::ompl)

# The bridge from the planner's ranking interface to the gain module.
gg_add_library(planners_gain
  SOURCES src/gain_ranker.cpp src/local_stage.cpp src/problem_benchmark.cpp
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include
  PUBLIC_DEPS gg::planners gg::gain gg::bench)
