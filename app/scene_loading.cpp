// Loading a scene for a command, and parsing its command-line values.
#include "app/scene_loading.hpp"

#include "engine/model/scene_io.hpp"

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

LevelOverrides uniformLevel(const FlatGraph& graph, Level level) {
  LevelOverrides out;
  for (const FlatModule& m : graph.modules) out[m.path] = level;
  return out;
}

}  // namespace rs::app
