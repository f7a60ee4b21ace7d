# The install as a C client sees it: `cmake --install` of the built tree into a scratch
# prefix (nothing is rebuilt), the files and SONAME there, then a C program built with
# `pkg-config --cflags --libs sgrl` and a C project with find_package(sgrl), both outside
# the source tree, each run on a baked level.
# Run by ctest with -DBUILD_DIR=<sgrl's build> -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch>
# -DCC=<C compiler> -DNAV=<level.nav> -DREADELF=<readelf> -DABI_VERSION=<n> -DLIBDIR=<lib dir name>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

include("${CMAKE_CURRENT_LIST_DIR}/../support/run_step.cmake")  # run(<what> <command>...)

run("install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
set(libdir "${prefix}/${LIBDIR}")
foreach(file IN ITEMS "include/sgrl/sgrl.h" "${LIBDIR}/libsgrl_plugin.so" "${LIBDIR}/libsgrl_plugin.so.${ABI_VERSION}"
                      "${LIBDIR}/pkgconfig/sgrl.pc" "${LIBDIR}/cmake/sgrl/sgrlConfig.cmake")
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "the install has no ${file}")
  endif()
endforeach()
run("readelf" "${READELF}" -d "${libdir}/libsgrl_plugin.so.${ABI_VERSION}")
if(NOT last_out MATCHES "\\(SONAME\\)[^\n]*\\[libsgrl_plugin\\.so\\.${ABI_VERSION}\\]")
  message(FATAL_ERROR "the installed library's SONAME is not libsgrl_plugin.so.${ABI_VERSION}:\n${last_out}")
endif()

# --- pkg-config ------------------------------------------------------------------------------
set(ENV{PKG_CONFIG_PATH} "${libdir}/pkgconfig")
run("pkg-config" pkg-config --cflags --libs sgrl)
string(STRIP "${last_out}" flags)
# sgrl.pc finds its prefix from its own place (${pcfiledir}/../..): compare resolved paths.
if(NOT flags MATCHES "-I([^ ]+)" OR NOT flags MATCHES "-lsgrl_plugin")
  message(FATAL_ERROR "pkg-config --cflags --libs sgrl gave '${flags}'")
endif()
string(REGEX MATCH "-I([^ ]+)" include_flag "${flags}")
string(REGEX MATCH "-L([^ ]+)" lib_flag "${flags}")
string(REGEX REPLACE "^-[IL]" "" include_path "${include_flag}")
string(REGEX REPLACE "^-[IL]" "" lib_path "${lib_flag}")
file(REAL_PATH "${include_path}" include_path)
file(REAL_PATH "${lib_path}" lib_path)
file(REAL_PATH "${prefix}/include" expected_include)
file(REAL_PATH "${libdir}" expected_lib)
if(NOT include_path STREQUAL expected_include OR NOT lib_path STREQUAL expected_lib)
  message(FATAL_ERROR "pkg-config --cflags --libs sgrl gave '${flags}', not the scratch prefix's paths")
endif()
separate_arguments(flag_list UNIX_COMMAND "${flags}")
run("cc (pkg-config)" "${CC}" -std=c99 -Wall -Werror -pedantic "${SOURCE_DIR}/tests/plugin/client/client.c"
    ${flag_list} "-Wl,-rpath,${libdir}" -o "${WORK_DIR}/client_pkg_config")
run("client (pkg-config)" "${WORK_DIR}/client_pkg_config" "${NAV}")
if(NOT last_out MATCHES "arrived")
  message(FATAL_ERROR "the pkg-config client printed: ${last_out}")
endif()

# --- find_package ------------------------------------------------------------------------------
run("configure (find_package)" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/tests/plugin/client" -B "${WORK_DIR}/cmake"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_C_COMPILER=${CC}" -DCMAKE_BUILD_TYPE=Release)
run("build (find_package)" "${CMAKE_COMMAND}" --build "${WORK_DIR}/cmake")
run("client (find_package)" "${WORK_DIR}/cmake/client" "${NAV}")
if(NOT last_out MATCHES "arrived")
  message(FATAL_ERROR "the find_package client printed: ${last_out}")
endif()
message(STATUS "installed sgrl: pkg-config (${flags}) and find_package clients both ran")
