# Editor tools: importers, rendering, training and the `sgrl` command-line tool.
# They depend on runtime/; the runtime never depends on them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # LSTDQ solves (training only)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(zstd REQUIRED)
find_package(tinyxml2 REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)   # Debian's libstb holds the implementations
add_library(sgrl_stb INTERFACE)
target_include_directories(sgrl_stb SYSTEM INTERFACE ${STB_INCLUDE_DIR})
target_link_libraries(sgrl_stb INTERFACE ${STB_LIBRARY})

set(SGRL_TOOL_LIBRARIES "")
# sgrl_tool_part(<folder> LIBS <target>...): builds <folder>/*.cpp into sgrl_tools_<folder>.
function(sgrl_tool_part name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  if(NOT sources)
    return()
  endif()
  add_library(sgrl_tools_${name} STATIC ${sources})
  target_include_directories(sgrl_tools_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  set(libs "")
  foreach(lib IN LISTS ARG_LIBS)
    if(TARGET ${lib})
      list(APPEND libs ${lib})
    endif()
  endforeach()
  target_link_libraries(sgrl_tools_${name} PUBLIC ${libs} PRIVATE sgrl_warnings)
  set(SGRL_TOOL_LIBRARIES ${SGRL_TOOL_LIBRARIES} sgrl_tools_${name} PARENT_SCOPE)
endfunction()

sgrl_tool_part(import LIBS sgrl::runtime nlohmann_json::nlohmann_json ZLIB::ZLIB zstd::libzstd_shared tinyxml2::tinyxml2 sgrl_stb)
sgrl_tool_part(render LIBS sgrl::runtime sgrl_stb)
sgrl_tool_part(train LIBS sgrl::runtime Eigen3::Eigen nlohmann_json::nlohmann_json sgrl_tools_import sgrl_tools_render)
# Eigen sizes the blocks of its matrix products (and so the order of their sums) from the
# CPU's cache sizes, read at run time: trained weights would differ in the 14th digit
# between machines. Fixed sizes instead (those of the machine that trained the bundled
# policies, which they reproduce bit for bit); PUBLIC so the tests run the same Eigen code.
target_compile_definitions(sgrl_tools_train PUBLIC EIGEN_NO_CPUID EIGEN_DEFAULT_L1_CACHE_SIZE=49152
  EIGEN_DEFAULT_L2_CACHE_SIZE=2097152 EIGEN_DEFAULT_L3_CACHE_SIZE=2097152)
# Baking levels: needs SHA-256 (OpenSSL's libcrypto) and the bundled policies as data.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
sgrl_tool_part(bake LIBS sgrl::runtime nlohmann_json::nlohmann_json sgrl_tools_import sgrl_tools_train OpenSSL::Crypto)
set(bundled_policy_header "${CMAKE_CURRENT_BINARY_DIR}/generated/bundled_policy_data.h")
add_custom_command(OUTPUT "${bundled_policy_header}"
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${bundled_policy_header}
    -DSA=${PROJECT_SOURCE_DIR}/samples/policies/sa.json -DOA=${PROJECT_SOURCE_DIR}/samples/policies/oa.json
    -P "${PROJECT_SOURCE_DIR}/cmake/embed_policies.cmake"
  DEPENDS "${PROJECT_SOURCE_DIR}/samples/policies/sa.json" "${PROJECT_SOURCE_DIR}/samples/policies/oa.json"
    "${PROJECT_SOURCE_DIR}/cmake/embed_policies.cmake" "${PROJECT_SOURCE_DIR}/cmake/embed_bytes.cmake"
  COMMENT "Embedding the bundled policies")
target_sources(sgrl_tools_bake PRIVATE "${bundled_policy_header}")
target_include_directories(sgrl_tools_bake PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
# The live viewer of `sgrl serve` (and the HTML replays of `sgrl run --html`): an HTTP
# server on cpp-httplib (Debian builds it as a library; its pkg-config flags match that
# build) and the page of serve/web compiled in.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
sgrl_tool_part(serve LIBS sgrl::runtime nlohmann_json::nlohmann_json PkgConfig::CPP_HTTPLIB Threads::Threads
  sgrl_tools_import sgrl_tools_render)
set(viewer_web_header "${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_web_files.h")
set(viewer_web_files "${CMAKE_CURRENT_SOURCE_DIR}/serve/web/viewer.html" "${CMAKE_CURRENT_SOURCE_DIR}/serve/web/viewer.css"
  "${CMAKE_CURRENT_SOURCE_DIR}/serve/web/viewer.js")
add_custom_command(OUTPUT "${viewer_web_header}"
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${viewer_web_header} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/serve/web
    -P "${PROJECT_SOURCE_DIR}/cmake/embed_web.cmake"
  DEPENDS ${viewer_web_files} "${PROJECT_SOURCE_DIR}/cmake/embed_web.cmake" "${PROJECT_SOURCE_DIR}/cmake/embed_bytes.cmake"
  COMMENT "Embedding the viewer page")
target_sources(sgrl_tools_serve PRIVATE "${viewer_web_header}")
target_include_directories(sgrl_tools_serve PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(SGRL_TOOL_LIBRARIES ${SGRL_TOOL_LIBRARIES} PARENT_SCOPE)

# The `sgrl` command-line tool: one file per subcommand under cli/.
file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(sgrl ${cli_sources})
target_link_libraries(sgrl PRIVATE ${SGRL_TOOL_LIBRARIES} sgrl::runtime CLI11::CLI11
  nlohmann_json::nlohmann_json sgrl_warnings)
install(TARGETS sgrl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
