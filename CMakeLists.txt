cmake_minimum_required(VERSION 3.25)
project(sgrl VERSION 0.1.0 LANGUAGES C CXX)

# Layers (see docs/architecture.md): runtime <- plugin, editor_tools <- samples, tests.
option(SGRL_WERROR "Treat compiler warnings as errors" OFF)
option(SGRL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SGRL_BUILD_TESTS "Build unit tests and benchmarks" ON)
option(SGRL_BUILD_TOOLS "Build editor tools and the sgrl command-line tool" ON)
set(SGRL_SHARED_MAPS_DIR "${PROJECT_SOURCE_DIR}/../shared/maps" CACHE PATH
    "Folder with the shared benchmark maps (movingai/, ros/); tests fall back to tests/data if absent")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")

# Warnings are set per target (sgrl_warnings) so they never leak into a consumer's build.
add_library(sgrl_warnings INTERFACE)
target_compile_options(sgrl_warnings INTERFACE -Wall -Wextra $<$<BOOL:${SGRL_WERROR}>:-Werror>)
if(SGRL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)

include(GNUInstallDirs)
add_subdirectory(runtime)
add_subdirectory(plugin)
if(SGRL_BUILD_TOOLS)
  add_subdirectory(editor_tools)
  add_subdirectory(samples)
endif()
if(SGRL_BUILD_TESTS)
  enable_testing()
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
