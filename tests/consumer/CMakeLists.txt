# A downstream OMPL-based project that uses an installed graphgain through find_package.
cmake_minimum_required(VERSION 3.16)
project(gg_consumer LANGUAGES CXX)
find_package(graphgain 0.1 REQUIRED)
add_executable(gg_consumer main.cpp)
target_link_libraries(gg_consumer PRIVATE gg::planners gg::map)
target_compile_features(gg_consumer PRIVATE cxx_std_17)
