# Provides gg::ompl, an imported target for OMPL. OMPL 1.5.2 (Debian 12) exports only variables,
# so this wraps them: include directories become SYSTEM (OMPL's headers are not -Wpedantic clean)
# and library entries whose absolute path does not exist are dropped (libompl-dev names the
# unversioned libboost_filesystem.so, which only libboost-filesystem-dev provides; libompl.so's
# own DT_NEEDED entries pull the versioned Boost runtimes in anyway). A newer OMPL that exports
# ompl::ompl is used directly.
if(TARGET gg::ompl)
  return()
endif()
find_package(ompl 1.5 REQUIRED)
find_package(Threads REQUIRED)
add_library(gg::ompl INTERFACE IMPORTED)
if(TARGET ompl::ompl)
  target_link_libraries(gg::ompl INTERFACE ompl::ompl)
else()
  set(_gg_ompl_includes "")
  foreach(dir ${OMPL_INCLUDE_DIRS})
    if(EXISTS "${dir}")
      list(APPEND _gg_ompl_includes "${dir}")
    endif()
  endforeach()
  set(_gg_ompl_libs "")
  foreach(lib ${OMPL_LIBRARIES})
    if(NOT IS_ABSOLUTE "${lib}" OR EXISTS "${lib}")
      list(APPEND _gg_ompl_libs "${lib}")
    endif()
  endforeach()
  set_target_properties(gg::ompl PROPERTIES
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_gg_ompl_includes}"
    INTERFACE_INCLUDE_DIRECTORIES "${_gg_ompl_includes}")
  target_link_libraries(gg::ompl INTERFACE ${_gg_ompl_libs} Threads::Threads)
endif()
