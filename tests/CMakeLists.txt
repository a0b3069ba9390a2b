# Unit tests: tests/engine/x/y_test.cpp mirrors engine/x/y.cpp; one executable per file, run by CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Compile cost (a clean CI run builds everything on 2 cores): a test's own code is assertions
# and reference formulas, so it is compiled at -O1, and every test reuses one precompiled
# header of the system headers they all parse (GoogleTest, Eigen, the standard library); the
# libraries under test keep the build type's flags (-O3 in Release).
add_library(rstation_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/test_pch.cpp)
target_link_libraries(rstation_test_pch PRIVATE Eigen3::Eigen GTest::gtest)
target_precompile_headers(rstation_test_pch PRIVATE
  <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <Eigen/Dense>
  <algorithm> <cmath> <filesystem> <fstream> <map> <optional> <sstream> <string> <vector>)
function(rstation_test_compile_options target)
  target_compile_definitions(${target} PRIVATE
    RSTATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RSTATION_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT target STREQUAL "rstation_test_pch")
    target_precompile_headers(${target} REUSE_FROM rstation_test_pch)
  endif()
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${target} PRIVATE -O1)
  endif()
endfunction()
rstation_test_compile_options(rstation_test_pch)

file(GLOB_RECURSE RSTATION_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cpp)

# A test file grown past one topic keeps its executable: NAME_test.cpp and the .cpp files in
# NAME_test/ beside it are one executable (tests/engine/solve/forward_dynamics_test/).
foreach(src ${RSTATION_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  file(GLOB companions CONFIGURE_DEPENDS ${dir}/${name}/*.cpp)
  add_executable(${name} ${src} ${companions})
  target_link_libraries(${name} PRIVATE rstation_engine GTest::gtest_main)
  rstation_test_compile_options(${name})
  # LABELS engine: the subset tools/test-sanitize runs under ASan/UBSan (no OpenGL in it).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "RSTATION_SOURCE_DIR=${PROJECT_SOURCE_DIR}" LABELS engine)
endforeach()

# Render tests: tests/render/*_test.cpp, linked with the renderer and the app (they need an
# OSMesa context and skip themselves where none can be made).
# LABELS cli: the command-line tests (they run the rstation binary) that tools/test-sanitize
# also runs under ASan/UBSan; the editor's and the renderer's own tests are not among them.
set(RSTATION_CLI_TESTS cli_test check_command_test exchange_command_test limits_command_test
  size_command_test workspace_command_test interference_command_test)
file(GLOB RSTATION_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_test.cpp)
foreach(src ${RSTATION_RENDER_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rstation_app rstation_render GTest::gtest_main)
  rstation_test_compile_options(${name})
  if(name IN_LIST RSTATION_CLI_TESTS)
    add_dependencies(${name} rstation)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "RSTATION_SOURCE_DIR=${PROJECT_SOURCE_DIR}" LABELS cli)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "RSTATION_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endif()
endforeach()

# The editor's scripted tests drive `rstation edit` in-process and through the binary.
if(TARGET editor_test)
  target_link_libraries(editor_test PRIVATE rstation_editor)
  add_dependencies(editor_test rstation)
endif()
if(TARGET editor_structure_test)
  target_link_libraries(editor_structure_test PRIVATE rstation_editor)
endif()
if(TARGET editor_inspector_test)
  target_link_libraries(editor_inspector_test PRIVATE rstation_editor)
endif()
if(TARGET editor_analysis_test)
  target_link_libraries(editor_analysis_test PRIVATE rstation_editor)
endif()
if(TARGET editor_readonly_test)
  target_link_libraries(editor_readonly_test PRIVATE rstation_editor)
endif()
if(TARGET editor_save_test)
  target_link_libraries(editor_save_test PRIVATE rstation_editor)
endif()
if(TARGET editor_tree_test)
  target_link_libraries(editor_tree_test PRIVATE rstation_editor)
endif()

# CAD import (rstation_cad): the tests and benchmarks write their STEP and IGES files with
# OpenCASCADE's own writers (cad_fixtures.cpp, the one test source that includes OCCT's headers).
add_library(rstation_cad_fixtures STATIC ${CMAKE_CURRENT_SOURCE_DIR}/cad_fixtures.cpp)
target_include_directories(rstation_cad_fixtures SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(rstation_cad_fixtures PRIVATE TKSTEP TKXSBase TKIGES TKPrim TKBO TKTopAlgo TKBRep TKG3d TKMath TKernel)
if(TARGET cad_import_test)
  target_link_libraries(cad_import_test PRIVATE rstation_cad rstation_cad_fixtures)
endif()
# A STEP part in a scene (drawn, collided, the editor's inertia) and `rstation import-cad`.
if(TARGET cad_meshes_test)
  target_link_libraries(cad_meshes_test PRIVATE rstation_editor rstation_cad_fixtures)
endif()
if(TARGET cad_command_test)
  target_link_libraries(cad_command_test PRIVATE rstation_cad_fixtures)
  add_dependencies(cad_command_test rstation)
endif()

# The editor's Analyse › Size actuators.
if(TARGET editor_sizing_test)
  target_link_libraries(editor_sizing_test PRIVATE rstation_editor)
endif()

# The window test: a real GLFW window, run through xvfb-run where it is installed (the
# setup script installs it); without it the test skips itself with the reason.
add_executable(window_test ${CMAKE_CURRENT_SOURCE_DIR}/window/window_test.cpp)
target_include_directories(window_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/render)
target_link_libraries(window_test PRIVATE rstation_app rstation_render GTest::gtest_main)
rstation_test_compile_options(window_test)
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

# The editor in a real window (GLFW + the ImGui GLFW backend), its own process: GLX there,
# never OSMesa in the same process (PLATFORM.md).
add_executable(editor_window_test ${CMAKE_CURRENT_SOURCE_DIR}/window/editor_window_test.cpp)
target_link_libraries(editor_window_test PRIVATE rstation_editor GTest::gtest_main)
add_dependencies(editor_window_test rstation)  # its orbit test runs `rstation edit` in a window
rstation_test_compile_options(editor_window_test)
if(XVFB_RUN)
  add_test(NAME EditorWindow.UnderXvfb
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:editor_window_test>)
else()
  add_test(NAME EditorWindow.UnderXvfb COMMAND editor_window_test)
endif()
set_tests_properties(EditorWindow.UnderXvfb PROPERTIES
  SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
  ENVIRONMENT "RSTATION_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# Cross-validation against engines RStation did not write (tests/engine/exchange): MuJoCo and
# KDL are linked into their own test only, and the test skips itself when one is missing.
find_package(tinyxml2 REQUIRED)
# MuJoCo's CMake config names /usr/include/libqhull_r, which Debian's libmujoco-dev does not
# pull in: find the library and header directly.
find_library(MUJOCO_LIBRARY mujoco)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(TARGET mjcf_export_test)
  target_link_libraries(mjcf_export_test PRIVATE tinyxml2::tinyxml2 rstation_mesh_conversion)
  if(MUJOCO_LIBRARY AND MUJOCO_INCLUDE_DIR)
    target_include_directories(mjcf_export_test SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
    target_link_libraries(mjcf_export_test PRIVATE ${MUJOCO_LIBRARY})
    target_compile_definitions(mjcf_export_test PRIVATE RSTATION_HAVE_MUJOCO=1)
  else()
    message(STATUS "MuJoCo not found (libmujoco-dev): mjcf_export_test skips the cross-validation")
  endif()
endif()
find_library(OROCOS_KDL_LIBRARY orocos-kdl)
find_library(KDL_PARSER_LIBRARY kdl_parser)
find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
find_path(URDFDOM_HEADERS_DIR urdf_model/model.h PATH_SUFFIXES urdfdom_headers)
find_path(TINYXML_INCLUDE_DIR tinyxml.h)
set(RSTATION_HAVE_KDL OFF)
if(OROCOS_KDL_LIBRARY AND KDL_PARSER_LIBRARY AND KDL_PARSER_INCLUDE_DIR AND URDFDOM_HEADERS_DIR AND TINYXML_INCLUDE_DIR)
  set(RSTATION_HAVE_KDL ON)
endif()
if(TARGET urdf_export_test)
  target_link_libraries(urdf_export_test PRIVATE tinyxml2::tinyxml2)
  if(RSTATION_HAVE_KDL)
    target_include_directories(urdf_export_test SYSTEM PRIVATE ${KDL_PARSER_INCLUDE_DIR} ${URDFDOM_HEADERS_DIR} ${TINYXML_INCLUDE_DIR})
    target_link_libraries(urdf_export_test PRIVATE ${KDL_PARSER_LIBRARY} ${OROCOS_KDL_LIBRARY})
    target_compile_definitions(urdf_export_test PRIVATE RSTATION_HAVE_KDL=1)
  else()
    message(STATUS "KDL or kdl_parser not found (liborocos-kdl-dev, libkdl-parser-dev): urdf_export_test skips the cross-validation")
  endif()
endif()

# The fuzz regression corpus (tests/fuzz/TARGET/: every input that ever crashed, and a
# minimised sample): each tests/fuzz/TARGET_fuzz.cpp fed every file there by a plain driver, no
# fuzzing (tools/fuzz fuzzes with clang's libFuzzer). The script parser links the editor; the
# others the engine only (LABELS engine: tools/test-sanitize replays them under ASan too).
file(GLOB RSTATION_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*_fuzz.cpp)
foreach(src ${RSTATION_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" corpus ${name})
  add_executable(fuzz_replay_${corpus} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay_main.cpp)
  if(corpus STREQUAL "script")
    target_link_libraries(fuzz_replay_${corpus} PRIVATE rstation_editor)
    set(labels fuzz)
  else()
    target_link_libraries(fuzz_replay_${corpus} PRIVATE rstation_engine)
    set(labels fuzz engine)
  endif()
  add_test(NAME Fuzz.Replay.${corpus}
    COMMAND fuzz_replay_${corpus} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${corpus})
  set_tests_properties(Fuzz.Replay.${corpus} PROPERTIES LABELS "${labels}")
endforeach()

# rstation_tests: everything CTest runs (every target of this directory and the rstation
# binary the command-line tests call), not the benchmarks: what tools/test and CI build.
# tools/bench builds rstation_bench itself.
get_property(RSTATION_TEST_TARGETS DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY BUILDSYSTEM_TARGETS)
add_custom_target(rstation_tests)
add_dependencies(rstation_tests ${RSTATION_TEST_TARGETS} rstation)

if(RSTATION_BUILD_BENCH)
  add_subdirectory(bench)
endif()

