// Loading a scene for a command, and parsing its command-line values.
#include "app/scene_loading.hpp"

#include "app/text_format.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/loops.hpp"

#include <cmath>
#include <ostream>
#include <sstream>

namespace rs::app {

LoadedScene loadCompiled(const std::string& path, const LevelOverrides& overrides, const LoadOptions& options) {
  LoadedScene out{loadScene(path, options), {}, {}};
  out.graph = flatten(out.scene, overrides);
  out.model = compile(out.graph);
  return out;
}

LevelOverrides parseLevelSets(const std::vector<std::string>& sets) {
  LevelOverrides out;
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--set expects MODULE=LEVEL, got '" + s + "'");
    const std::string name = s.substr(0, eq);
    const auto level = parseLevel(s.substr(eq + 1));
    if (!level)
      throw UsageError("--set " + s + ": unknown level '" + s.substr(eq + 1) +
                       "' (one of kinematic, high, intermediate, low)");
    out[name] = *level;
  }
  return out;
}

std::vector<double> parseNumbers(const std::string& text, const std::string& option) {
  std::string spaced = text;
  for (char& c : spaced)
    if (c == ',') c = ' ';
  std::istringstream in(spaced);
  std::vector<double> out;
  std::string token;
  while (in >> token) {
    try {
      size_t used = 0;
      out.push_back(std::stod(token, &used));
      if (used != token.size()) throw std::invalid_argument(token);
    } catch (const std::exception&) {
      throw UsageError(option + ": '" + token + "' is not a number");
    }
  }
  return out;
}

int runReportingErrors(std::ostream& err, const std::function<int()>& body, int otherwise) {
  try {
    return body();
  } catch (const SceneError& e) {
    for (const Diagnostic& d : e.diagnostics()) err << "rstation: error: " << d.str() << "\n";
    return 2;
  } catch (const UsageError& e) {
    err << "rstation: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "rstation: error: " << e.what() << "\n";
    return otherwise;
  }
}

VecX parseConfiguration(const Model& m, Data& data, const std::string& text, bool deg) {
  VecX q = m.q_init;
  auto scale = [&](int i) { return deg && m.q_type[i] != JointType::Prismatic ? M_PI / 180.0 : 1.0; };
  if (text.find_first_not_of(" \t\r") != std::string::npos) {
    const std::vector<double> v = parseNumbers(text, "--q");
    const int nu = static_cast<int>(m.independent.size());
    if (static_cast<int>(v.size()) == m.nq) {
      for (int i = 0; i < m.nq; ++i) q[i] = v[i] * scale(i);
    } else if (static_cast<int>(v.size()) == nu) {
      for (int c = 0; c < nu; ++c) q[m.independent[c]] = v[c] * scale(m.independent[c]);
    } else {
      throw UsageError("--q has " + std::to_string(v.size()) + " values; expected " + std::to_string(m.nq) +
                       " (every coordinate) or " + std::to_string(nu) + " (the independent ones)");
    }
  }
  if (m.nc > 0) {
    const LoopSolveResult r = solveLoops(m, data, q);
    if (!r.converged)
      throw std::runtime_error("the loops do not close for these coordinates (residual " + number(r.residual) + ")");
  }
  return q;
}

LevelOverrides uniformLevel(const FlatGraph& graph, Level level) {
  LevelOverrides out;
  for (const FlatModule& m : graph.modules) out[m.path] = level;
  return out;
}

}  // namespace rs::app
