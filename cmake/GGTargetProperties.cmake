# gg_set_target_properties(<target>) applies the project-wide compile settings: C++17 without
# extensions, the warning set every target must be clean under, and the sanitizer option.
function(gg_set_target_properties target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(GG_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(GG_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# gg_add_library(<name> SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...) creates gg_<name> with the
# alias gg::<name>, the include directories of the source tree and the install rules.
function(gg_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS;INCLUDE_DIRS" ${ARGN})
  add_library(gg_${name} STATIC ${ARG_SOURCES})
  add_library(gg::${name} ALIAS gg_${name})
  set_target_properties(gg_${name} PROPERTIES EXPORT_NAME ${name})
  foreach(dir ${ARG_INCLUDE_DIRS})
    target_include_directories(gg_${name} PUBLIC $<BUILD_INTERFACE:${dir}>)
  endforeach()
  target_include_directories(gg_${name} PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(gg_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  gg_set_target_properties(gg_${name})
  install(TARGETS gg_${name} EXPORT graphgainTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()
