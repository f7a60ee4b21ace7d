# A small game that embeds sgrl the two ways games do: add_subdirectory of the source
# tree (SGRL_SOURCE_DIR set) or find_package of an installed sgrl (CMAKE_PREFIX_PATH).
# Built by tests/embed/embed.cmake; it is the check that sgrl drops into a game's build.
cmake_minimum_required(VERSION 3.25)
project(embedding_game LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)  # many games and engines still build as C++17
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(SGRL_SOURCE_DIR)
  add_subdirectory("${SGRL_SOURCE_DIR}" sgrl)
else()
  find_package(sgrl REQUIRED)
endif()
add_executable(game main.cpp)
target_link_libraries(game PRIVATE sgrl::runtime)
