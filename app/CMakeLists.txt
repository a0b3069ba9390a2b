# The rstation executable: the command line (CLI11 lives in main.cpp only).
find_package(nlohmann_json 3 REQUIRED)
add_library(rstation_app STATIC
  commands.cpp
  render_commands.cpp
  render_scene.cpp
  dynamics_command.cpp
  limit_checks.cpp
  report_command.cpp
  report_document.cpp
  report_sections.cpp
  report_vibration.cpp
  gears_command.cpp
  exchange_command.cpp
  cad_command.cpp
  cad_meshes.cpp
  workspace_command.cpp
  collision_shapes.cpp
  interference_command.cpp
  atomic_file.cpp
  scene_loading.cpp
  text_format.cpp
  size_command.cpp
  simulate_command.cpp
  frequency_map_picture.cpp
)
target_include_directories(rstation_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rstation_app PUBLIC rstation_engine rstation_render rstation_cad PRIVATE rstation_mesh_conversion nlohmann_json::nlohmann_json)

# The editor (`rstation edit`): Dear ImGui with its GLFW backend (precompiled in libimgui.a,
# used under GLFW/GLX) and the OpenGL3 backend compiled against glad in rstation_render, which
# is linked before libimgui.a so that its copy is the one used.
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(rstation_editor STATIC
  editor/analysis_panel.cpp
  editor/sizing_panel.cpp
  editor/document.cpp
  editor/dynamics_panel.cpp
  editor/editor.cpp
  editor/ik_drag.cpp
  editor/inspector_fields.cpp
  editor/inspector_panel.cpp
  editor/main_menu.cpp
  editor/scene_view.cpp
  editor/status_bar.cpp
  editor/structure_actions.cpp
  editor/structure_dialogs.cpp
  editor/tree_panel.cpp
  editor/viewport.cpp
  editor/script.cpp
  edit_command.cpp
)
target_include_directories(rstation_editor PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE /usr/include/imgui/backends)
target_link_libraries(rstation_editor PUBLIC rstation_app rstation_render PRIVATE PkgConfig::IMGUI glfw)

add_executable(rstation main.cpp)
target_link_libraries(rstation PRIVATE rstation_editor rstation_app CLI11::CLI11)
# Compile cost (a clean CI run builds everything on 2 cores): the command line and the editor
# are glue between the engine and the renderer, whose numerics keep -O3; at -O2 commands.cpp
# compiles in 24 s instead of 30 (most of it is the front end: nlohmann::json and CLI11).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  foreach(glue rstation_app rstation_editor rstation)
    target_compile_options(${glue} PRIVATE -O2)
  endforeach()
endif()
rstation_unity_build(rstation_app)
rstation_unity_build(rstation_editor)
