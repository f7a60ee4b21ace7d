# Headless sample scenes. Each sample is a folder with its data; runners come with the product issue.

# HelloWorld: the whole host set-up (load a level, add an NPC, step to its goal), run by
# ctest on the office level that `sgrl bake` makes first.
add_executable(hello_world hello_world.cpp)
target_link_libraries(hello_world PRIVATE sgrl::runtime sgrl_warnings)
if(TARGET sgrl AND SGRL_BUILD_TESTS)
  set(office_nav "${CMAKE_CURRENT_BINARY_DIR}/office.nav")
  add_test(NAME samples.bake_office COMMAND sgrl bake "${CMAKE_CURRENT_SOURCE_DIR}/office/office.tmj"
    -o "${office_nav}" --quiet)
  set_tests_properties(samples.bake_office PROPERTIES FIXTURES_SETUP office_nav)
  add_test(NAME samples.hello_world COMMAND hello_world "${office_nav}")
  set_tests_properties(samples.hello_world PROPERTIES FIXTURES_REQUIRED office_nav
    PASS_REGULAR_EXPRESSION "arrived after")
endif()
