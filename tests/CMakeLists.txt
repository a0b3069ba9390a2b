# Unit tests: tests/engine/x/y_test.cpp mirrors engine/x/y.cpp; one executable per file, run by CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE RSTATION_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cpp)

foreach(src ${RSTATION_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rstation_engine GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RSTATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RSTATION_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "RSTATION_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()

# Render tests: tests/render/*_test.cpp, linked with the renderer and the app (they need an
# OSMesa context and skip themselves where none can be made).
file(GLOB RSTATION_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cpp)
foreach(src ${RSTATION_RENDER_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rstation_app rstation_render GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    RSTATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RSTATION_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "RSTATION_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()

# The window test: a real GLFW window, run through xvfb-run where it is installed (the
# setup script installs it); without it the test skips itself with the reason.
add_executable(window_test ${CMAKE_CURRENT_SOURCE_DIR}/window/window_test.cpp)
target_include_directories(window_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(window_test PRIVATE rstation_app rstation_render GTest::gtest_main)
target_compile_definitions(window_test PRIVATE
  RSTATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RSTATION_BINARY_DIR="${PROJECT_BINARY_DIR}")
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME Window.UnderXvfb
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:window_test>)
else()
  add_test(NAME Window.UnderXvfb COMMAND window_test)
endif()
set_tests_properties(Window.UnderXvfb PROPERTIES
  SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
  ENVIRONMENT "RSTATION_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

if(RSTATION_BUILD_BENCH)
  add_subdirectory(bench)
endif()
