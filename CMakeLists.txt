# RStation: a C++ workbench for designing robots (see README.md, shared DESIGN.md).
cmake_minimum_required(VERSION 3.25)
project(rstation VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RSTATION_BUILD_TESTS "Build the unit tests" ON)
option(RSTATION_BUILD_BENCH "Build the benchmarks" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
# OpenCASCADE (CAD import: engine/exchange/cad_import.cpp, and the tests' CAD fixtures). Debian's
# OpenCASCADEConfig.cmake checks its version exactly (asking for 7.6 fails on 7.6.3) and refuses
# a component list whose targets name toolkits of components left out: every component is
# imported (that links nothing) and the version checked here.
find_package(OpenCASCADE REQUIRED
  COMPONENTS FoundationClasses ModelingData ModelingAlgorithms Visualization ApplicationFramework DataExchange)
if(OpenCASCADE_VERSION VERSION_LESS 7.6)
  message(FATAL_ERROR "OpenCASCADE ${OpenCASCADE_VERSION} found; the CAD import needs 7.6 (libocct-data-exchange-dev)")
endif()

# -fno-math-errno: nothing reads errno after a math call, and it lets sin and cos of one
# angle become one sincos call on the kinematics hot path.
add_compile_options(-Wall -Wextra -Wno-unused-parameter -fno-math-errno)

# AddressSanitizer and UndefinedBehaviorSanitizer (tools/test-sanitize builds build-asan with
# it, RelWithDebInfo): any undefined behaviour stops the program instead of printing and going on.
option(RSTATION_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(RSTATION_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer (clang only; tools/fuzz builds build-fuzz with it): every library instrumented for
# coverage, the fuzz targets of tests/fuzz linked with the fuzzer's main.
option(RSTATION_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(RSTATION_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Unity builds of the libraries (compile cost: a clean CI run builds everything twice on 2 cores,
# Release and the sanitizer variant): their sources are compiled eight to a translation unit, so
# that Eigen's templates are parsed, instantiated and optimised once per eight files instead of
# once per file (the engine under clang -O0 and ASan: 151 s of CPU instead of 350 s). A name private
# to one source must therefore not be private to another one too (share it in a header).
# -DRSTATION_UNITY_BUILD=OFF compiles file by file, for quicker rebuilds of one file while editing.
option(RSTATION_UNITY_BUILD "Compile the libraries' sources eight to a translation unit" ON)
function(rstation_unity_build target)
  if(RSTATION_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    # gcc warns when a class uses a type of an anonymous namespace in a file it takes for a
    # header: in a unity build every source is included, so the warning says nothing there.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
    endif()
  endif()
endfunction()

add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(app)
# The shipped robots' mesh generator (not in `all`: tools/make-meshes builds and runs it).
add_subdirectory(assets/meshes/source)

if(RSTATION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RSTATION_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
