# The rstation executable: the command line (CLI11 lives in main.cpp only).
find_package(nlohmann_json 3 REQUIRED)
add_library(rstation_app STATIC
  commands.cpp
  render_commands.cpp
  render_scene.cpp
  dynamics_command.cpp
  report_command.cpp
  gears_command.cpp
  exchange_command.cpp
  workspace_command.cpp
  collision_shapes.cpp
  interference_command.cpp
  atomic_file.cpp
  scene_loading.cpp
  text_format.cpp
)
target_include_directories(rstation_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rstation_app PUBLIC rstation_engine rstation_render PRIVATE nlohmann_json::nlohmann_json)

add_executable(rstation main.cpp)
target_link_libraries(rstation PRIVATE rstation_app CLI11::CLI11)
