cmake_minimum_required(VERSION 3.25)
project(sgrl VERSION 0.1.0 LANGUAGES C CXX)

# Layers (see docs/architecture.md): runtime <- plugin, editor_tools <- samples, tests.
#
# Embedding: a game that pulls sgrl in with add_subdirectory (or FetchContent) gets the
# runtime (sgrl::runtime) and the C plugin, and nothing else: no tools, tests, samples or
# benchmarks (and so none of their dependencies), no global flags, no output folders.
# Those belong to sgrl's own build, when it is the top-level project.
option(SGRL_BUILD_TOOLS "Build editor tools, samples and the sgrl command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(SGRL_BUILD_TESTS "Build unit tests and benchmarks (needs SGRL_BUILD_TOOLS)" ${PROJECT_IS_TOP_LEVEL})
option(SGRL_WERROR "Treat compiler warnings as errors in sgrl's own targets" OFF)
option(SGRL_SANITIZE "Build sgrl's own targets with AddressSanitizer and UBSan" OFF)
set(SGRL_SHARED_MAPS_DIR "${PROJECT_SOURCE_DIR}/../shared/maps" CACHE PATH
    "Folder with the shared benchmark maps (movingai/, ros/); tests fall back to tests/data if absent")

if(PROJECT_IS_TOP_LEVEL)
  # sgrl's own build only: the C++ standard of its tools and tests (the runtime's targets
  # state their own), a default build type, and one folder for its programs.
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
endif()

# Compiler options of sgrl's own targets (warnings, optionally -Werror and sanitizers,
# and no fused multiply-add contraction, so that a build for a CPU with FMA rounds as
# every other: docs/determinism.md), linked privately by each of them, so they never
# reach a consumer's targets. MSVC's equivalents are written out; nothing here runs
# MSVC, so they are untested.
add_library(sgrl_warnings INTERFACE)
if(MSVC)
  target_compile_options(sgrl_warnings INTERFACE /W4 /permissive- /fp:precise /fp:contract- $<$<BOOL:${SGRL_WERROR}>:/WX>)
else()
  target_compile_options(sgrl_warnings INTERFACE -Wall -Wextra -ffp-contract=off $<$<BOOL:${SGRL_WERROR}>:-Werror>)
endif()
if(SGRL_SANITIZE)
  if(MSVC)
    target_compile_options(sgrl_warnings INTERFACE /fsanitize=address)
  else()
    target_compile_options(sgrl_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                           -fno-sanitize-recover=undefined)
    target_link_options(sgrl_warnings INTERFACE -fsanitize=address,undefined)
  endif()
endif()

find_package(box2d 2.4 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)  # NavWorld's decision workers (std::thread)

include(GNUInstallDirs)
add_subdirectory(runtime)
add_subdirectory(plugin)
if(SGRL_BUILD_TESTS)
  if(NOT SGRL_BUILD_TOOLS)
    message(FATAL_ERROR "SGRL_BUILD_TESTS needs SGRL_BUILD_TOOLS (the tests use the importers); turn both on")
  endif()
  enable_testing()  # before samples/, which registers its runs as tests too
endif()
if(SGRL_BUILD_TOOLS)
  add_subdirectory(editor_tools)
  add_subdirectory(samples)
endif()
if(SGRL_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Exported package: find_package(sgrl) then link sgrl::runtime.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/sgrlConfig.cmake.in
  "${PROJECT_BINARY_DIR}/sgrlConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sgrl)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/sgrlConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(EXPORT sgrlTargets NAMESPACE sgrl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sgrl)
install(FILES "${PROJECT_BINARY_DIR}/sgrlConfig.cmake" "${PROJECT_BINARY_DIR}/sgrlConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sgrl)
