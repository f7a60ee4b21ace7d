# Headless sample scenes. Each sample is a folder with its data and a run.sh (make
# sample-building, sample-dynamic, sample-crowd, sample-dungeon; make demo is the office).

# HelloWorld: the whole host set-up (load a level, add an NPC, step to its goal), run by
# ctest on the office level that `sgrl bake` makes first.
add_executable(hello_world hello_world.cpp)
target_link_libraries(hello_world PRIVATE sgrl::runtime sgrl_warnings)
# The game loop of docs/tutorial-game-loop.md.
add_executable(game_loop game_loop.cpp)
target_link_libraries(game_loop PRIVATE sgrl::runtime sgrl_warnings)
if(TARGET sgrl AND SGRL_BUILD_TESTS)
  set(office_nav "${CMAKE_CURRENT_BINARY_DIR}/office.nav")
  set(SGRL_OFFICE_NAV "${office_nav}" PARENT_SCOPE)  # for the plugin's tests (fixture office_nav)
  add_test(NAME samples.bake_office COMMAND sgrl bake "${CMAKE_CURRENT_SOURCE_DIR}/office/office.tmj"
    -o "${office_nav}" --quiet)
  set_tests_properties(samples.bake_office PROPERTIES FIXTURES_SETUP office_nav)
  add_test(NAME samples.hello_world COMMAND hello_world "${office_nav}")
  set_tests_properties(samples.hello_world PROPERTIES FIXTURES_REQUIRED office_nav
    PASS_REGULAR_EXPRESSION "arrived after")
  add_test(NAME samples.game_loop COMMAND game_loop "${office_nav}")
  set_tests_properties(samples.game_loop PROPERTIES FIXTURES_REQUIRED office_nav)
endif()

# The SDL2 game (issue 15): a window, the level, NPCs driven by a NavWorld. `make deps`
# installs libsdl2-dev; without it, configure with -DSGRL_SDL_GAME=OFF.
option(SGRL_SDL_GAME "Build samples/sdl_game (needs SDL2)" ON)
if(SGRL_SDL_GAME)
  find_package(SDL2 CONFIG QUIET)
  if(NOT SDL2_FOUND)
    message(FATAL_ERROR "samples/sdl_game needs SDL2: install Debian's libsdl2-dev (make deps does), or configure "
                        "with -DSGRL_SDL_GAME=OFF")
  endif()
  add_executable(sdl_game sdl_game/main.cpp sdl_game/view.cpp sdl_game/screenshot.cpp)
  target_link_libraries(sdl_game PRIVATE sgrl::runtime sgrl_warnings SDL2::SDL2)
  if(TARGET sgrl AND SGRL_BUILD_TESTS)
    # 900 frames (30 s) headless on the office: the screenshot is checked by its pixels and
    # the log for an arrival and no overlap (samples/check_game.py).
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
    set(shot "${CMAKE_CURRENT_BINARY_DIR}/games/sdl_game.png")
    add_test(NAME samples.sdl_game COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_game.py" "${shot}"
      -- $<TARGET_FILE:sdl_game> ${office_nav} --frames 900 --screenshot "${shot}")
    set_tests_properties(samples.sdl_game PROPERTIES FIXTURES_REQUIRED office_nav LABELS sample TIMEOUT 300)
  endif()
endif()

# The LÖVE game (issue 15): Lua through the C plugin and LuaJIT's FFI, run under xvfb-run
# for 900 frames and checked as the SDL game. `make deps` installs love and xvfb.
option(SGRL_LOVE_GAME "Test samples/love (needs Debian's love and xvfb)" ON)
if(SGRL_LOVE_GAME AND TARGET sgrl AND SGRL_BUILD_TESTS)
  find_program(LOVE_PROGRAM love)
  find_program(XVFB_RUN xvfb-run)
  if(NOT LOVE_PROGRAM OR NOT XVFB_RUN)
    message(FATAL_ERROR "samples/love's test needs love and xvfb-run: install Debian's love and xvfb (make deps "
                        "does), or configure with -DSGRL_LOVE_GAME=OFF")
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(shot "${CMAKE_CURRENT_BINARY_DIR}/games/love.png")
  add_test(NAME samples.love COMMAND Python3::Interpreter "${CMAKE_CURRENT_SOURCE_DIR}/check_game.py" "${shot}"
    -- ${XVFB_RUN} -a -s "-screen 0 1024x1024x24" ${LOVE_PROGRAM} "${CMAKE_CURRENT_SOURCE_DIR}/love" ${office_nav}
    --frames 900 --screenshot "${shot}")
  # Label "sample": not under the sanitizers (love itself is not instrumented).
  set_tests_properties(samples.love PROPERTIES FIXTURES_REQUIRED office_nav TIMEOUT 300 LABELS sample
    ENVIRONMENT "SGRL_PLUGIN_LIBRARY=$<TARGET_FILE:sgrl_plugin>")
endif()

# The building sample, quick (3 routes), when the shared maps are there: in the paper's
# regime every route must arrive with 0 blocked moves (Tables 3-4), so the script fails
# otherwise. Label "sample": the sanitizer and clang runs leave it out (a Debug ASan build
# drives the 1165 x 945 building too slowly).
if(TARGET sgrl AND SGRL_BUILD_TESTS AND EXISTS "${SGRL_SHARED_MAPS_DIR}/ros/willow-full-0.05.yaml")
  add_test(NAME samples.building_quick COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/building/run.sh" "${PROJECT_BINARY_DIR}")
  set_tests_properties(samples.building_quick PROPERTIES LABELS sample TIMEOUT 600
    ENVIRONMENT "SGRL_SAMPLE_PAIRS=3;SGRL_MAPS=${SGRL_SHARED_MAPS_DIR}" PASS_REGULAR_EXPRESSION "arrived +3 of 3")
endif()

# The dungeon sample (a game tilemap at tile scale, no shared maps needed): the script fails
# unless --agent tight brings at least 95 % of the NPCs home with 0 blocked moves, and unless
# `sgrl generate dungeon --seed 7` still makes the committed map byte for byte.
if(TARGET sgrl AND SGRL_BUILD_TESTS)
  add_test(NAME samples.dungeon COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/dungeon/run.sh" "${PROJECT_BINARY_DIR}")
  set_tests_properties(samples.dungeon PROPERTIES LABELS sample TIMEOUT 300
    PASS_REGULAR_EXPRESSION "tight agent: [0-9]+ of [0-9]+ arrived, 0 blocked moves")
endif()
