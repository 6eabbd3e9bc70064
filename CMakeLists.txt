cmake_minimum_required(VERSION 3.16)
project(graphgain VERSION 0.1.0 DESCRIPTION "Graph Gain exploration for the OMPL ecosystem"
        LANGUAGES CXX)

option(GG_BUILD_TESTS "Build the GoogleTest unit tests" ON)
option(GG_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(GG_BUILD_TOOLS "Build the graphgain command-line tool" ON)
option(GG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GG_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Release with assertions kept on is the default: this code is ~100x slower in Debug.
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(GGTargetProperties)
include(GGDependencies)

add_subdirectory(src)
add_subdirectory(planners)

if(GG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GG_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Package export: find_package(graphgain) gives gg::<module> targets to consumers.
include(CMakePackageConfigHelpers)
set(GG_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/graphgain")
install(DIRECTORY include/ planners/include/ DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(EXPORT graphgainTargets NAMESPACE gg:: DESTINATION "${GG_INSTALL_CMAKEDIR}")
configure_package_config_file(cmake/graphgainConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/graphgainConfig.cmake" INSTALL_DESTINATION "${GG_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/graphgainConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/graphgainConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/graphgainConfigVersion.cmake"
              cmake/GGOmplTarget.cmake
        DESTINATION "${GG_INSTALL_CMAKEDIR}")
