# Finds every third-party dependency (Debian 12 packages only; none is GPL) and checks the
# properties the project relies on.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(octomap 1.9 REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
include(GGOmplTarget)

# fcl::OcTree exists only when FCL was built with OctoMap; fail here rather than at compile time.
get_target_property(_gg_fcl_includes fcl INTERFACE_INCLUDE_DIRECTORIES)
set(_gg_fcl_has_octomap FALSE)
foreach(dir ${_gg_fcl_includes})
  if(EXISTS "${dir}/fcl/config.h")
    file(STRINGS "${dir}/fcl/config.h" _gg_line REGEX "#define FCL_HAVE_OCTOMAP 1")
    if(_gg_line)
      set(_gg_fcl_has_octomap TRUE)
    endif()
  endif()
endforeach()
if(NOT _gg_fcl_has_octomap)
  message(FATAL_ERROR "FCL was built without OctoMap support (FCL_HAVE_OCTOMAP is not 1 in "
                      "fcl/config.h); graphgain needs fcl::OcTree. Install Debian's libfcl-dev.")
endif()

# OctoMap's config sets variables and un-namespaced targets; wrap it so SYSTEM includes apply.
if(NOT TARGET gg_octomap)
  add_library(gg_octomap INTERFACE)
  target_include_directories(gg_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(gg_octomap INTERFACE octomap octomath)
  install(TARGETS gg_octomap EXPORT graphgainTargets)
  set_target_properties(gg_octomap PROPERTIES EXPORT_NAME octomap_deps)
endif()
