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
                                             GG_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
  gg_set_target_properties(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

gg_add_test(test_gg_map SOURCES map/test_occupancy_map.cpp map/test_state_classifier.cpp DEPS gg::map)
gg_add_test(test_gg_world SOURCES world/test_world.cpp world/test_mesh_voxelizer.cpp
            DEPS gg::world gg::config gg_octomap)
gg_add_test(test_gg_io SOURCES io/test_png_writer.cpp DEPS gg::io)
gg_add_test(test_gg_sensor SOURCES sensor/test_lidar.cpp DEPS gg::sensor gg::config gg_octomap)
