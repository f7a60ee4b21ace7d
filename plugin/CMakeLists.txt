# The C ABI over runtime/: one shared library, one plain C header (docs/c-api.md).
# The ABI version lives in the header alone; the SONAME is named after it
# (libsgrl_plugin.so.<abi>) and the file after the library version.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/sgrl/sgrl.h" abi_line REGEX "^#define SGRL_ABI_VERSION [0-9]+")
string(REGEX REPLACE "^#define SGRL_ABI_VERSION ([0-9]+).*" "\\1" SGRL_ABI_VERSION "${abi_line}")
set(SGRL_ABI_VERSION "${SGRL_ABI_VERSION}" PARENT_SCOPE)

file(GLOB plugin_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(sgrl_plugin SHARED ${plugin_sources})
add_library(sgrl::plugin ALIAS sgrl_plugin)
target_include_directories(sgrl_plugin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(sgrl_plugin PRIVATE SGRL_PLUGIN_BUILDING
  SGRL_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(sgrl_plugin PROPERTIES C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
  VERSION ${PROJECT_VERSION} SOVERSION ${SGRL_ABI_VERSION} EXPORT_NAME plugin)
target_link_libraries(sgrl_plugin PRIVATE sgrl::runtime sgrl_warnings)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE AND NOT WIN32)
  # Only sgrl_* leave the library: the static runtime inside it stays local.
  set(exports_map "${CMAKE_CURRENT_SOURCE_DIR}/src/exports.map")
  target_link_options(sgrl_plugin PRIVATE "LINKER:--version-script=${exports_map}")
  set_property(TARGET sgrl_plugin APPEND PROPERTY LINK_DEPENDS "${exports_map}")
endif()

install(TARGETS sgrl_plugin EXPORT sgrlTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/sgrl/sgrl.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sgrl)

# pkg-config: `pkg-config --cflags --libs sgrl` gives the C plugin (a C client needs nothing else).
# Relocatable: the prefix is found from the .pc file's own place (cmake --install --prefix
# picks it at install time, after this configure).
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(SGRL_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(SGRL_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
else()
  file(RELATIVE_PATH pc_to_prefix "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
  string(REGEX REPLACE "/$" "" pc_to_prefix "${pc_to_prefix}")  # "../..", not "../../"
  set(SGRL_PC_PREFIX "\${pcfiledir}/${pc_to_prefix}")
  set(SGRL_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(SGRL_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(SGRL_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(sgrl.pc.in "${PROJECT_BINARY_DIR}/sgrl.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/sgrl.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
