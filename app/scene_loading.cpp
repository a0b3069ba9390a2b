// Loading a scene for a command, and parsing its command-line values.
#include "app/scene_loading.hpp"

#include "app/text_format.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/loops.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>
#include <sstream>

namespace rs::app {

LoadedScene loadCompiled(const std::string& path, const LevelOverrides& overrides, const LoadOptions& options) {
  LoadedScene out{loadScene(path, options), {}, {}};
  out.graph = flatten(out.scene, overrides);
  out.model = compile(out.graph);
  return out;
}

void printWarnings(const std::vector<Diagnostic>& warnings, std::ostream& err, size_t shown_each) {
  std::map<std::string, size_t> seen;  // message -> warnings with it so far
  std::map<std::string, std::pair<size_t, std::string>> more;  // message -> (not shown, first not shown)
  std::vector<std::string> order;  // messages with warnings not shown, in the order first met
  for (const Diagnostic& d : warnings) {
    if (++seen[d.message] <= shown_each) {
      err << "rstation: warning: " << d.str() << "\n";
      continue;
    }
    auto& [count, first] = more[d.message];
    if (count++ == 0) {
      first = d.element.empty() ? d.mark.file + ":" + std::to_string(d.mark.line) : d.element;
      order.push_back(d.message);
    }
  }
  for (const std::string& message : order) {
    const auto& [count, first] = more.at(message);
    err << "rstation: warning: " << count << " more the same (from " << first << "): " << message << "\n";
  }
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

namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

/// True when `full` is `name`, or ends with "/" + name (a path's trailing parts).
bool namesCoordinate(const std::string& full, const std::string& name) {
  return full == name || (full.size() > name.size() && full.compare(full.size() - name.size(), name.size(), name) == 0 &&
                          full[full.size() - name.size() - 1] == '/');
}

/// The coordinate a "--q NAME=VALUE" name stands for: a full joint name, or its trailing
/// path parts when they name one coordinate only.
int coordinateByName(const Model& m, const std::string& name, const std::string& option) {
  if (const int i = m.findCoordinate(name); i >= 0) return i;
  std::vector<std::string> matches;
  int found = -1;
  for (int i = 0; i < m.nq; ++i)
    if (namesCoordinate(m.q_name[i], name)) matches.push_back(m.q_name[i]), found = i;
  if (matches.size() == 1) return found;
  if (matches.size() > 1)
    throw UsageError(option + ": '" + name + "' names several coordinates (" + joinNames(matches) +
                     "); give the full name");
  std::vector<std::string> candidates = m.q_name;
  for (const std::string& n : m.q_name) candidates.push_back(n.substr(n.rfind('/') + 1));
  const std::string hint = didYouMean(name, candidates);
  throw UsageError(option + ": no coordinate '" + name + "' at the levels in force" +
                   (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; coordinates: " + joinNames(m.q_name));
}

/// The text's items, split at whitespace and commas, "NAME = VALUE" joined to "NAME=VALUE".
std::vector<std::string> configurationItems(const std::string& text) {
  std::string joined;
  for (char c : text) {
    if (c == ',' || c == '\t' || c == '\r' || c == '\n') c = ' ';
    if (c == ' ' && !joined.empty() && joined.back() == '=') continue;
    if (c == '=') while (!joined.empty() && joined.back() == ' ') joined.pop_back();
    joined += c;
  }
  std::istringstream in(joined);
  std::vector<std::string> items;
  for (std::string item; in >> item;) items.push_back(item);
  return items;
}

double parseValue(const std::string& token, const std::string& what, const std::string& option) {
  try {
    size_t used = 0;
    const double v = std::stod(token, &used);
    if (used == token.size()) return v;
  } catch (const std::exception&) {
  }
  throw UsageError(option + ": '" + token + "' is not a number" + what);
}

/// A main joint driven at every level (directly, or through its module's transmission at the
/// low level): what a designer poses the arm by.
bool drivenMainJoint(const Model& m, int i) {
  return m.q_role[i] == Role::Main &&
         (m.q_actuation[i] == Actuation::Direct || m.q_actuation[i] == Actuation::Transmission);
}

/// When a named coordinate is dependent (a main joint that follows its motors at the low
/// level): moves the independent coordinates not named so that the named dependent ones take
/// their values and the other driven main joints keep their assembly values, Newton on
/// r = target − q_v,rows with Δq_u,free = Γ_rows,free⁺ r (least squares), loops re-closed.
/// Throws when a named value is not reached.
void reachNamedDependent(const Model& m, Data& data, VecX& q, const std::vector<std::pair<int, double>>& named) {
  auto isNamed = [&](int i) { return std::any_of(named.begin(), named.end(), [&](const auto& n) { return n.first == i; }); };
  std::vector<int> rows;        // index into m.dependent
  std::vector<double> targets;  // [rad or m]
  size_t named_rows = 0;        // the first rows are the named ones
  for (const auto& [i, value] : named) {
    const auto it = std::find(m.dependent.begin(), m.dependent.end(), i);
    if (it != m.dependent.end()) rows.push_back(static_cast<int>(it - m.dependent.begin())), targets.push_back(value);
  }
  named_rows = rows.size();
  if (named_rows == 0) return;  // every named coordinate is independent: set as given
  for (size_t r = 0; r < m.dependent.size(); ++r)
    if (drivenMainJoint(m, m.dependent[r]) && !isNamed(m.dependent[r]))
      rows.push_back(static_cast<int>(r)), targets.push_back(m.q_init[m.dependent[r]]);
  std::vector<int> free_columns;  // index into m.independent
  for (size_t c = 0; c < m.independent.size(); ++c)
    if (!isNamed(m.independent[c])) free_columns.push_back(static_cast<int>(c));
  VecX r(rows.size());
  auto namedMiss = [&] {
    for (size_t k = 0; k < rows.size(); ++k) r[k] = targets[k] - q[m.dependent[rows[k]]];
    return r.head(named_rows).cwiseAbs().maxCoeff();
  };
  constexpr double kTolerance = 1e-12;  // rad or m, as the loop solver's
  for (int it = 0; it < 50 && !free_columns.empty(); ++it) {
    if (namedMiss() <= kTolerance && r.cwiseAbs().maxCoeff() <= kTolerance) break;
    loopVelocityMap(m, data, q);
    MatX A(rows.size(), free_columns.size());
    for (size_t k = 0; k < rows.size(); ++k)
      for (size_t c = 0; c < free_columns.size(); ++c) A(k, c) = data.gamma(rows[k], free_columns[c]);
    const VecX step = A.completeOrthogonalDecomposition().solve(r);
    if (step.cwiseAbs().maxCoeff() <= kTolerance) break;  // as close as the free coordinates go
    for (size_t c = 0; c < free_columns.size(); ++c) q[m.independent[free_columns[c]]] += step[c];
    const LoopSolveResult closed = solveLoops(m, data, q);
    if (!closed.converged)
      throw std::runtime_error("the loops do not close on the way to the named coordinates (residual " +
                               number(closed.residual) + ")");
  }
  if (namedMiss() > 1e-9) {
    std::vector<std::string> missed;
    for (size_t k = 0; k < named_rows; ++k)
      if (std::abs(r[k]) > 1e-9) missed.push_back(m.q_name[m.dependent[rows[k]]]);
    throw std::runtime_error("the named values cannot all be reached: " + joinNames(missed) +
                             " follow the loops from the other coordinates, and moving the " +
                             std::to_string(free_columns.size()) + " independent ones not named leaves them " +
                             number(r.head(named_rows).cwiseAbs().maxCoeff()) + " away");
  }
}

/// Every gateway as spelled on the command line ("tool", "wrist.flange") with the full port
/// name it resolves to ("wrist/L6.flange"), module by module.
void collectGateways(const Module& module, const std::string& path, const FlatGraph& graph,
                     std::vector<std::pair<std::string, std::string>>& out) {
  for (const FlatModule& fm : graph.modules) {
    if (fm.path != path) continue;
    for (size_t g = 0; g < module.gateways.size() && g < fm.gateways.size(); ++g)
      out.emplace_back(path.empty() ? module.gateways[g].name : path + "." + module.gateways[g].name, fm.gateways[g]);
  }
  for (const Module& sub : module.modules) collectGateways(sub, path.empty() ? sub.name : path + "/" + sub.name, graph, out);
}

}  // namespace

VecX parseConfiguration(const Model& m, Data& data, const std::string& text, bool deg, const std::string& option) {
  VecX q = m.q_init;
  auto scale = [&](int i) { return deg && m.q_type[i] != JointType::Prismatic ? M_PI / 180.0 : 1.0; };
  const std::vector<std::string> items = configurationItems(text);
  const auto named_count = std::count_if(items.begin(), items.end(),
                                         [](const std::string& s) { return s.find('=') != std::string::npos; });
  std::vector<std::pair<int, double>> named;  // coordinate, value [rad or m]
  if (named_count > 0 && named_count != static_cast<long>(items.size())) {
    throw UsageError(option + " mixes NAME=VALUE items and bare numbers ('" + text +
                     "'); give every value by name, or all of them by position");
  } else if (named_count > 0) {
    for (const std::string& item : items) {
      const auto eq = item.find('=');
      const std::string name = item.substr(0, eq);
      if (name.empty()) throw UsageError(option + ": '" + item + "' has no coordinate name before '='");
      const int i = coordinateByName(m, name, option);
      for (const auto& [j, v] : named)
        if (j == i) throw UsageError(option + ": " + m.q_name[i] + " is given twice");
      q[i] = parseValue(item.substr(eq + 1), " (the value of " + m.q_name[i] + ")", option) * scale(i);
      named.emplace_back(i, q[i]);
    }
  } else if (!items.empty()) {
    std::vector<double> v;
    for (const std::string& item : items) v.push_back(parseValue(item, "", option));
    const PositionalOrder order = positionalOrder(m);
    const int nu = static_cast<int>(m.independent.size());
    if (static_cast<int>(v.size()) == m.nq) {
      for (int i = 0; i < m.nq; ++i) q[i] = v[i] * scale(i);
    } else if (static_cast<int>(v.size()) == nu) {
      for (int c = 0; c < nu; ++c) q[m.independent[c]] = v[c] * scale(m.independent[c]);
    } else {
      throw UsageError(option + " has " + std::to_string(v.size()) + " values; expected " + std::to_string(m.nq) +
                       " (every coordinate: " + joinNames(order.all) + ") or " + std::to_string(nu) +
                       " (the independent ones: " + joinNames(order.independent) + "), or NAME=VALUE items");
    }
  }
  if (m.nc > 0) {
    const LoopSolveResult r = solveLoops(m, data, q);
    if (!r.converged)
      throw std::runtime_error("the loops do not close for these coordinates (residual " + number(r.residual) + ")");
    if (!named.empty()) reachNamedDependent(m, data, q, named);
  }
  return q;
}

PositionalOrder positionalOrder(const Model& m) {
  PositionalOrder o;
  o.all = m.q_name;
  for (int i : m.independent) o.independent.push_back(m.q_name[i]);
  return o;
}

int resolveFrame(const LoadedScene& s, const std::string& name, const std::string& option) {
  const Model& m = s.model;
  if (const int f = m.findFrame(name); f >= 0) return f;
  std::vector<std::pair<std::string, std::string>> gateways;
  collectGateways(s.scene.top, "", s.graph, gateways);
  for (const auto& [spelled, port] : gateways) {
    if (spelled != name) continue;
    if (const int f = m.findFrame(port); f >= 0) return f;
    throw UsageError(option + ": gateway '" + name + "' is the port '" + port + "', which is not a frame at the levels in force");
  }
  std::vector<std::string> candidates = m.frame_name;
  for (const auto& g : gateways) candidates.push_back(g.first);
  const std::string hint = didYouMean(name, candidates);
  throw UsageError(option + ": no frame or gateway '" + name + "' in the model" +
                   (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
}

LevelOverrides uniformLevel(const FlatGraph& graph, Level level) {
  LevelOverrides out;
  for (const FlatModule& m : graph.modules) out[m.path] = level;
  return out;
}

}  // namespace rs::app
