// Scenes and steps the forward-dynamics tests share (forward_dynamics_test.cpp and the files
// beside it in forward_dynamics_test/, one executable).
#pragma once

#include "engine/format/model.hpp"
#include "engine/model/graph.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/plant.hpp"
#include "tests/test_util.hpp"

#include <string>

namespace rs {

/// One arm on a vertical axis (no gravity torque about it), driven at the intermediate level by a
/// motor rotor through a 10:1 mesh: its reflected rotor inertia is N² J_m. Made elastic at the
/// joint with stiffness k, it is two inertias on a torsional spring.
inline const char* const kGearedArm = R"(
module: arm
ground: base
links:
  - name: base
    ports:
      - {name: m, xyz: [0.132, 0, 0]}
  - {name: rotor, role: transmission, host: base, mass: 1.0, com: [0, 0, 0], inertia: [0.001, 0.001, 0.001, 0, 0, 0],
     gear: {teeth: 12, module: 0.002}, motor: {rotor_inertia: 0.002}}
  - {name: arm, mass: 4.0, com: [0.5, 0, 0], inertia: [0.01, 0.1, 0.1, 0, 0, 0], gear: {teeth: 120, module: 0.002}}
joints:
  - {name: motor, type: revolute, role: transmission, host: base, actuation: motor, parent: base.m, child: rotor, axis: [0, 0, 1]}
  - {name: q, type: revolute, parent: base, child: arm, axis: [0, 0, 1], actuation: transmission}
meshes:
  - {name: mesh, type: spur, a: rotor, b: arm}
)";

/// scenes/NAME compiled at the given levels.
inline Model sceneModel(const std::string& name, const LevelOverrides& levels = {}) {
  return compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name), levels));
}

/// The HR120's modules (and the top) at one level.
inline LevelOverrides everyModule(Level level) { return {{"", level}, {"base", level}, {"wrist", level}}; }

/// The scene read from a file of the running test's own (CTest runs the tests of one file at once).
inline Scene sceneFromText(const std::string& text) {
  test::TempDir dir("rstation_forward_dynamics_");
  return loadScene(dir.write("arm.yaml", text));
}

/// Every module of scenes/NAME at `level`.
inline Model sceneAtLevel(const std::string& name, Level level) {
  const Scene scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name);
  LevelOverrides all;
  for (const FlatModule& m : flatten(scene).modules) all[m.path] = level;
  return compile(flatten(scene, all));
}

/// The model without friction and with its springs undamped: a conservative system.
inline Model conservative(Model m) {
  for (Friction& f : m.q_friction) f = Friction{};
  m.reflected_friction.clear();
  for (SpringDamper& s : m.springs) s.damping = 0.0;
  return m;
}

/// One classical Runge–Kutta step of the plant at actuator torques tau:
/// k1 = f(y), k2 = f(y + h/2 k1), k3 = f(y + h/2 k2), k4 = f(y + h k3), y += h/6 (k1 + 2k2 + 2k3 + k4).
inline void rk4Step(Plant& plant, const VecX& tau, double h, VecX& y, VecX& yd, VecX& q, VecX& qd) {
  VecX a1, a2, a3, a4;
  plant.accelerations(y, yd, tau, q, qd, a1);
  const VecX v2 = yd + 0.5 * h * a1;
  plant.accelerations(y + 0.5 * h * yd, v2, tau, q, qd, a2);
  const VecX v3 = yd + 0.5 * h * a2;
  plant.accelerations(y + 0.5 * h * v2, v3, tau, q, qd, a3);
  const VecX v4 = yd + h * a3;
  plant.accelerations(y + h * v3, v4, tau, q, qd, a4);
  y += (h / 6.0) * (yd + 2.0 * v2 + 2.0 * v3 + v4);
  yd += (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
}

}  // namespace rs
