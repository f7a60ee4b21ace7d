# The runtime a game links. Each folder under src/ is one module, built as its own
# static library so that modules stay independent; sgrl::runtime bundles them all.
# Dependencies: Box2D, zlib (CRC-32 of baked assets), the standard library and its threads only
# (never editor_tools/).

set(SGRL_RUNTIME_MODULES "")

# sgrl_runtime_module(<name> [DEPS <module>...] [LIBS <target>...])
# Builds src/<name>/*.cpp into sgrl_runtime_<name>; skipped while the folder has no sources.
function(sgrl_runtime_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;LIBS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp")
  if(NOT sources)
    return()
  endif()
  set(target sgrl_runtime_${name})
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:sgrl_warnings>)
  # The public headers are C++17 (tests/headers checks it), so that is all a consumer is
  # asked for; the module's own sources are C++20. Position-independent so that the
  # plugin's shared library can hold them.
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
    POSITION_INDEPENDENT_CODE ON)
  foreach(dep IN LISTS ARG_DEPS)
    if(TARGET sgrl_runtime_${dep})
      target_link_libraries(${target} PUBLIC sgrl_runtime_${dep})
    endif()
  endforeach()
  target_link_libraries(${target} PUBLIC ${ARG_LIBS})
  set_target_properties(${target} PROPERTIES EXPORT_NAME runtime_${name})
  set(SGRL_RUNTIME_MODULES ${SGRL_RUNTIME_MODULES} ${target} PARENT_SCOPE)
endfunction()

# Order matters: a module is listed after the modules it depends on.
sgrl_runtime_module(math)
sgrl_runtime_module(grid)
sgrl_runtime_module(distance DEPS grid)
sgrl_runtime_module(search DEPS grid)
sgrl_runtime_module(subgoal DEPS grid distance search)
sgrl_runtime_module(physics DEPS math grid LIBS box2d::box2d)
sgrl_runtime_module(robot DEPS math grid physics)
sgrl_runtime_module(policy DEPS robot)
sgrl_runtime_module(asset DEPS grid distance subgoal policy LIBS ZLIB::ZLIB)
sgrl_runtime_module(world DEPS distance subgoal asset policy robot physics LIBS Threads::Threads)

add_library(sgrl_runtime INTERFACE)
add_library(sgrl::runtime ALIAS sgrl_runtime)
target_link_libraries(sgrl_runtime INTERFACE ${SGRL_RUNTIME_MODULES})
set_target_properties(sgrl_runtime PROPERTIES EXPORT_NAME runtime)

install(TARGETS sgrl_runtime ${SGRL_RUNTIME_MODULES} EXPORT sgrlTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
