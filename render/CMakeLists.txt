# rstation_render: the OpenGL 3.3 core renderer and plots. Knows nothing of the engine.
#
# GL functions come through glad2, generated at build time (offline, from the Khronos XML
# that python3-glad ships) into the build tree, core 3.3 without extensions; nothing is
# vendored. The contexts are OSMesa's (headless) and GLFW's (a window); libGL/libOpenGL are
# never linked (PLATFORM.md): GLFW opens libGL itself when a window is made.
find_package(assimp 5.2 REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# libspng writes the PNGs (render/image.cpp): four times faster than stb_image_write, smaller files.
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
find_program(GLAD_EXECUTABLE glad REQUIRED)

set(RSTATION_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${RSTATION_GLAD_DIR}/src/gl.c ${RSTATION_GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=3.3 --extensions= --out-path ${RSTATION_GLAD_DIR} --reproducible --quiet c
  COMMENT "Generating the glad GL 3.3 core loader"
  VERBATIM)
# glad's loader is C that also compiles as C++; compiling it as C++ keeps the project CXX-only.
set_source_files_properties(${RSTATION_GLAD_DIR}/src/gl.c PROPERTIES LANGUAGE CXX GENERATED TRUE
  COMPILE_OPTIONS "-w")

# The ImGui OpenGL3 backend, from the source Debian ships, built against glad: the copy
# precompiled in libimgui.a brings its own gl3w loader, which fails under OSMesa. Ours is
# linked first, so the archive's member is never pulled in.
set(RSTATION_IMGUI_GL3_SOURCE /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
if(NOT EXISTS ${RSTATION_IMGUI_GL3_SOURCE})
  message(FATAL_ERROR "ImGui's OpenGL3 backend source not found at ${RSTATION_IMGUI_GL3_SOURCE} (package libimgui-dev)")
endif()
set_source_files_properties(${RSTATION_IMGUI_GL3_SOURCE} PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-include;glad/gl.h;-w")

add_library(rstation_render STATIC
  camera.cpp
  context_glfw.cpp
  context_osmesa.cpp
  image.cpp
  math.cpp
  mesh_loader.cpp
  mesh_topology.cpp
  overlay.cpp
  ground_shadow.cpp
  pick.cpp
  plot.cpp
  post_process.cpp
  procedural.cpp
  renderer.cpp
  scene.cpp
  shader_program.cpp
  texture_target.cpp
  ${RSTATION_GLAD_DIR}/src/gl.c
  ${RSTATION_GLAD_DIR}/include/glad/gl.h
  ${RSTATION_IMGUI_GL3_SOURCE}
)
target_include_directories(rstation_render
  PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${RSTATION_GLAD_DIR}/include /usr/include/imgui/backends)
target_link_libraries(rstation_render PRIVATE assimp::assimp PkgConfig::OSMESA PkgConfig::IMGUI PkgConfig::STB PkgConfig::SPNG glfw)
rstation_unity_build(rstation_render)
