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
  INCLUDE_DIRS ${GG_CORE_INCLUDE}
  PUBLIC_DEPS gg::common gg_octomap
  PRIVATE_DEPS fcl)
