// `rstation gears`: gear loops and the actuated-to-main coupling of a compiled scene.
#include "app/gears_command.hpp"

#include "app/scene_loading.hpp"
#include "app/text_format.hpp"
#include "engine/solve/loops.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace rs::app {

namespace {

using nlohmann::json;

const char* actuatedName(Actuated a) {
  switch (a) {
    case Actuated::Exact: return "exact";
    case Actuated::Under: return "under-actuated";
    case Actuated::Redundant: return "redundant";
  }
  return "?";
}

/// "z 24, r 0.024 m" / "rack" for a gear body.
std::string gearText(const GearBody& g) {
  if (g.rack) return g.name + " (rack)";
  std::string s = g.name + " (";
  if (g.teeth > 0) s += std::to_string(g.teeth) + " teeth, ";
  return s + "r " + number(g.radius) + " m)";
}

json gearJson(const GearBody& g) {
  json j = {{"name", g.name}, {"rack", g.rack}, {"radius", g.radius}};
  if (g.teeth > 0) j["teeth"] = g.teeth;
  if (g.module > 0) j["module"] = g.module;
  return j;
}

int run(const SceneOptions& o, std::ostream& out, std::ostream& err) {
  const LoadedScene s = loadCompiled(o.scene, parseLevelSets(o.sets));
  const Model& m = s.model;
  printWarnings(s.graph.warnings, err);
  Data data(m);
  std::vector<int> rows;
  const MatX C = mainCoupling(m, data, m.q_init, &rows);

  if (o.json) {
    json loops = json::array();
    for (const GearLoop& gl : m.gear_loops) {
      json joints = json::array();
      for (size_t n = 0; n < gl.q.size(); ++n)
        joints.push_back({{"joint", m.q_name[gl.q[n]]}, {"side", gl.side[n] == 0 ? "a" : "b"}, {"coefficient", gl.k[n]}});
      loops.push_back({{"mesh", gl.name},
                       {"type", toString(gl.type)},
                       {"gear_a", gearJson(m.gears[gl.gear_a])},
                       {"gear_b", gearJson(m.gears[gl.gear_b])},
                       {"carrier", m.link_name[gl.carrier]},
                       {"ratio", gl.ratio},
                       {"sense", gl.sense},
                       {"joints", joints},
                       {"offset", gl.offset}});
    }
    json matrix = json::array();
    for (int r = 0; r < C.rows(); ++r) {
      json row = json::array();
      for (int c = 0; c < C.cols(); ++c) row.push_back(C(r, c));
      matrix.push_back(row);
    }
    json row_names = json::array(), col_names = json::array();
    for (int i : rows) row_names.push_back(m.q_name[i]);
    for (int i : m.independent) col_names.push_back(m.q_name[i]);
    out << json{{"scene", o.scene},
                {"gear_loops", loops},
                {"meshes_in_scene", s.graph.meshes.size()},
                {"coupling", {{"rows", row_names}, {"columns", col_names}, {"matrix", matrix}}},
                {"dof", m.dof},
                {"constraint_rank", m.rank},
                {"actuation", actuatedName(m.actuated)}}
               .dump(2)
        << "\n";
    return kDone;
  }

  out << "scene: " << o.scene << "\n";
  if (m.gear_loops.empty()) {
    out << "no gear loops at the levels in force";
    if (!s.graph.meshes.empty())
      out << " (the scene has " << s.graph.meshes.size()
          << " meshes; gears are present at the low level: --set MODULE=low)";
    out << "\n";
  } else {
    out << "gear loops: " << m.gear_loops.size() << "   (k·q = const; a: ±1 side, b: ±r side)\n";
  }
  for (const GearLoop& gl : m.gear_loops) {
    out << "\n  " << gl.name << " (" << toString(gl.type) << "): a = " << gearText(m.gears[gl.gear_a])
        << ", b = " << gearText(m.gears[gl.gear_b]) << "\n";
    out << "    carrier " << m.link_name[gl.carrier] << ", r = " << number(gl.ratio, 9) << ", axes "
        << (gl.sense > 0 ? "turn the same way" : "turn opposite ways") << " about the pitch point\n";
    std::vector<std::vector<std::string>> t{{"    joint", "side", "k"}};
    for (size_t n = 0; n < gl.q.size(); ++n)
      t.push_back({"    " + m.q_name[gl.q[n]], gl.side[n] == 0 ? "a" : "b", number(gl.k[n], 9)});
    out << table(t);
  }
  out << "\ncoupling q̇_main = C q̇_u at the assembly configuration:\n";
  std::vector<std::vector<std::string>> t{{"  main \\ actuated"}};
  for (int i : m.independent) t[0].push_back(m.q_name[i]);
  for (int r = 0; r < C.rows(); ++r) {
    t.push_back({"  " + m.q_name[rows[r]]});
    for (int c = 0; c < C.cols(); ++c) t.back().push_back(number(C(r, c), 9));
  }
  out << table(t);
  out << "degrees of freedom: " << m.dof << "; actuation: " << actuatedName(m.actuated);
  if (m.actuated == Actuated::Under) out << " (the actuated coordinates do not determine the motion)";
  if (m.actuated == Actuated::Redundant)
    out << " (the actuated coordinates over-determine the motion; dynamics takes the minimum-norm torques)";
  out << "\n";
  return kDone;
}

}  // namespace

int runGears(const SceneOptions& o, std::ostream& out, std::ostream& err) {
  try {
    return run(o, out, err);
  } catch (const SceneError& e) {
    for (const Diagnostic& d : e.diagnostics()) err << "rstation: error: " << d.str() << "\n";
  } catch (const std::exception& e) {
    err << "rstation: error: " << e.what() << "\n";
  }
  return kBadInput;
}

}  // namespace rs::app
