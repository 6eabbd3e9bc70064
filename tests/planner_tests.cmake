gg_add_test(test_gg_planners
  SOURCES planners/test_conformance.cpp planners/test_exploration_rrg.cpp planners/test_node_grid.cpp
          planners/test_goal_mode.cpp planners/test_bounded_iterations.cpp
          planners/test_vch_carry.cpp planners/test_parameters.cpp planners/test_vch_memory.cpp
          planners/test_gain_ranker.cpp planners/test_reach_planner.cpp
          config/test_planner_loader.cpp
  DEPS gg::planners_gain gg::config)
