# rstation_engine: modeler, formatter and solvers. Knows nothing of OpenGL or ImGui.
add_library(rstation_engine STATIC
  lie/se3.cpp
  model/graph.cpp
  model/flatten.cpp
  model/flatten_transmission.cpp
  model/library_modules.cpp
  model/scene_load.cpp
  model/scene_load_links.cpp
  model/scene_load_dynamics.cpp
  model/scene_emit.cpp
  model/scene_save.cpp
  model/yaml_patch.cpp
  model/scene_edit.cpp
  model/scene_edit_group.cpp
  model/mesh_inertia.cpp
  model/yaml_util.cpp
  model/yaml_doc.cpp
  model/yaml_writer.cpp
  format/formatter.cpp
  format/gears.cpp
  format/dynamics_tree.cpp
  solve/kinematics.cpp
  solve/ik.cpp
  solve/loops.cpp
  solve/rnea.cpp
  solve/motion.cpp
  solve/dynamics.cpp
  solve/forces.cpp
  solve/limits.cpp
  solve/losses.cpp
  solve/workspace.cpp
  solve/singular_set.cpp
  solve/forward_dynamics.cpp
  solve/articulated_body.cpp
  solve/plant.cpp
  solve/simulate.cpp
  solve/stiff_integrator.cpp
  solve/modes.cpp
  solve/frequency_map.cpp
  collide/interference.cpp
  model/motion_io.cpp
  exchange/export_tree.cpp
  exchange/mjcf_export.cpp
  exchange/urdf_export.cpp
  exchange/urdf_import.cpp
  design/catalog.cpp
  design/catalog_figures.cpp
  design/sizing.cpp
  design/sizing_sampling.cpp
  design/sizing_axis.cpp
  design/drives.cpp
  design/mesh_loads.cpp
  design/elastic_drives.cpp
)
target_include_directories(rstation_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# Eigen and the standard library, parsed once for the library's sources (compile cost on 2 cores).
target_precompile_headers(rstation_engine PRIVATE
  <Eigen/Core> <Eigen/Geometry> <Eigen/Dense> <algorithm> <cmath> <map> <optional> <string> <vector>)
# The shipped component catalogue, found from the source tree when not beside the program (design/catalog.cpp).
set_source_files_properties(design/catalog.cpp PROPERTIES
  COMPILE_DEFINITIONS "RSTATION_CATALOG_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}/assets/catalog\"")
find_package(tinyxml2 REQUIRED)  # URDF and MJCF exchange (engine/exchange)
# FCL (collision, distance, broad phase): its CMake target, not its pkg-config file, which
# would add -std=c++11 (PLATFORM.md); only collide/interference.cpp includes it.
find_package(fcl 0.7 REQUIRED)
# libfyaml: every YAML file read (model/yaml_doc.cpp: scenes, motion profiles, catalogue, duty
# cycles) and the start and end marks of every node for comment-preserving saves (model/yaml_patch.cpp).
# Scenes are written by model/yaml_writer.cpp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBFYAML REQUIRED IMPORTED_TARGET libfyaml)
# SUNDIALS 6.4 (libsundials-dev): CVODE's BDF for stiff plants; only solve/stiff_integrator.cpp
# includes its headers. Its SUNDIALSConfig.cmake gives SUNDIALS::<component> targets (aliases of
# the _shared ones) and calls find_dependency(OpenMP); the MPI, PETSc and hypre targets it also
# declares are never linked here.
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
target_link_libraries(rstation_engine PUBLIC Eigen3::Eigen PRIVATE tinyxml2::tinyxml2 fcl PkgConfig::LIBFYAML
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)

# rstation_mesh_conversion: mesh files rewritten for an export's target (COLLADA to STL for
# MuJoCo) through assimp, apart from rstation_engine, which reads no mesh files.
find_package(assimp 5.2 REQUIRED)
add_library(rstation_mesh_conversion STATIC exchange/mesh_conversion.cpp)
target_include_directories(rstation_mesh_conversion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rstation_mesh_conversion PRIVATE assimp::assimp)

# rstation_cad: CAD parts (STEP, IGES) through OpenCASCADE 7.6 (found in the top CMakeLists.txt),
# apart from rstation_engine; only exchange/cad_import.cpp includes OCCT's headers. The toolkits
# used: TKSTEP (STEPControl_Reader, with TKXSBase and TKSTEPBase under it), TKIGES
# (IGESControl_Reader), TKMesh (BRepMesh_IncrementalMesh), TKTopAlgo (BRepGProp, BRepBndLib,
# sewing, BRepLib), TKBRep, TKG3d (GeomLProp), TKGeomBase, TKMath, TKernel.
add_library(rstation_cad STATIC exchange/cad_import.cpp)
target_include_directories(rstation_cad PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(rstation_cad SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(rstation_cad
  PUBLIC rstation_engine
  PRIVATE TKSTEP TKXSBase TKSTEPBase TKIGES TKMesh TKTopAlgo TKBRep TKG3d TKGeomBase TKMath TKernel)
rstation_unity_build(rstation_engine)
