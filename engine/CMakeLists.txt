# rstation_engine: modeler, formatter and solvers. Knows nothing of OpenGL or ImGui.
add_library(rstation_engine STATIC
  lie/se3.cpp
  model/graph.cpp
  model/library_modules.cpp
  model/scene_io.cpp
  model/yaml_util.cpp
  format/formatter.cpp
  format/gears.cpp
  solve/kinematics.cpp
  solve/ik.cpp
  solve/loops.cpp
  solve/rnea.cpp
  solve/motion.cpp
  solve/dynamics.cpp
  solve/forces.cpp
  model/motion_io.cpp
)
target_include_directories(rstation_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rstation_engine PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)
