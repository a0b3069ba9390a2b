// Motion files: CSV samples and YAML point-to-point profiles.
#include "engine/model/motion_io.hpp"

#include "engine/model/yaml_util.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace rs {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  const auto b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

/// Splits a CSV line, recording where each cell starts (1-based column).
std::vector<std::pair<std::string, int>> cells(const std::string& line) {
  std::vector<std::pair<std::string, int>> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.emplace_back(trim(line.substr(start, comma - start)), static_cast<int>(start) + 1);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

Motion loadMotionCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError({Diagnostic{{path, 0, 0}, "", "cannot open the motion file"}});
  std::vector<Diagnostic> errors;
  auto fail = [&](int line, int col, const std::string& element, const std::string& message) {
    errors.push_back(Diagnostic{{path, line, col}, element, message});
  };
  std::vector<std::string> names;
  std::vector<double> scale;
  std::vector<double> times;
  std::vector<std::vector<double>> columns;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto row = cells(line);
    if (names.empty() && scale.empty()) {
      if (row[0].first != "t") fail(line_no, row[0].second, "", "the first column must be 't' (time in s), got '" + row[0].first + "'");
      for (size_t c = 1; c < row.size(); ++c) {
        std::string name = row[c].first;
        const bool deg = endsWith(name, "_deg");
        if (deg) name = name.substr(0, name.size() - 4);
        if (name.empty()) fail(line_no, row[c].second, "", "empty column name");
        names.push_back(name);
        scale.push_back(deg ? yamlutil::degToRad(1.0) : 1.0);
      }
      if (names.empty()) fail(line_no, 1, "", "no joint columns after 't'");
      columns.assign(names.size(), {});
      if (!errors.empty()) throw SceneError(errors);
      continue;
    }
    if (row.size() != names.size() + 1) {
      fail(line_no, 1, "", "row has " + std::to_string(row.size()) + " cells, the header " + std::to_string(names.size() + 1));
      continue;
    }
    for (size_t c = 0; c < row.size(); ++c) {
      const auto v = yamlutil::parseNumber(row[c].first);
      const std::string element = c == 0 ? "t" : "column '" + names[c - 1] + "'";
      if (!v || !std::isfinite(*v)) {
        fail(line_no, row[c].second, element, "'" + row[c].first + "' is not a finite number");
        continue;
      }
      if (c == 0) {
        if (!times.empty() && !(*v > times.back()))
          fail(line_no, row[c].second, "t", "time must increase strictly (" + row[c].first + " after " + std::to_string(times.back()) + ")");
        times.push_back(*v);
      } else {
        columns[c - 1].push_back(*v * scale[c - 1]);
      }
    }
  }
  if (names.empty()) fail(line_no, 0, "", "no header line");
  else if (errors.empty() && times.size() < 2) fail(line_no, 0, "", "a motion needs at least two samples");
  if (!errors.empty()) throw SceneError(errors);
  return Motion::fromSamples(names, times, columns);
}

Motion loadMotionProfile(const std::string& path) {
  std::vector<Diagnostic> errors;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw SceneError({Diagnostic{{path, 0, 0}, "", "cannot open the motion profile"}});
  } catch (const YAML::ParserException& e) {
    throw SceneError({Diagnostic{{path, e.mark.line + 1, e.mark.column + 1}, "", "malformed YAML: " + e.msg}});
  }
  yamlutil::Reader reader(path, errors);
  yamlutil::MapView top(reader, root, {"joints", "start", "start_deg", "segments"}, "motion profile", "");
  if (!top.ok()) throw SceneError(errors);
  std::vector<std::string> joints;
  if (const auto* j = top.find("joints"); j && j->IsSequence()) {
    for (const auto& n : *j)
      if (auto s = reader.string(n, "a joint name", "joints")) joints.push_back(*s);
  } else {
    reader.error(top.node(), "joints", "the profile needs 'joints: [NAME, ...]'");
  }
  if (!errors.empty()) throw SceneError(errors);
  const size_t n = joints.size();
  auto vectorOf = [&](const YAML::Node* node, bool deg, const std::string& element) -> std::optional<Eigen::VectorXd> {
    auto v = reader.numbers(*node, n, "positions (one per joint)", element);
    if (!v) return std::nullopt;
    Eigen::VectorXd out(n);
    for (size_t i = 0; i < n; ++i) out[i] = deg ? yamlutil::degToRad((*v)[i]) : (*v)[i];
    return out;
  };
  Eigen::VectorXd start = Eigen::VectorXd::Zero(n);
  if (const auto* s = top.find("start")) {
    if (auto v = vectorOf(s, false, "start")) start = *v;
  } else if (const auto* sd = top.find("start_deg")) {
    if (auto v = vectorOf(sd, true, "start_deg")) start = *v;
  }
  std::vector<MotionSegment> segments;
  const auto* segs = top.find("segments");
  if (!segs || !segs->IsSequence() || segs->size() == 0) {
    reader.error(top.node(), "segments", "the profile needs a non-empty list 'segments'");
    throw SceneError(errors);
  }
  int index = 0;
  for (const auto& node : *segs) {
    const std::string element = "segment " + std::to_string(++index);
    yamlutil::MapView seg(reader, node, {"to", "to_deg", "duration"}, element, element);
    if (!seg.ok()) continue;
    MotionSegment s;
    if (const auto* to = seg.find("to")) {
      if (auto v = vectorOf(to, false, element)) s.target = *v;
    } else if (const auto* td = seg.find("to_deg")) {
      if (auto v = vectorOf(td, true, element)) s.target = *v;
    } else {
      reader.error(node, element, "a segment needs 'to' or 'to_deg'");
    }
    if (const auto* d = seg.find("duration")) {
      if (auto v = reader.number(*d, "duration", element)) {
        if (*v > 0) s.duration = *v;
        else reader.error(*d, element, "duration must be positive");
      }
    } else {
      reader.error(node, element, "a segment needs 'duration' (s)");
    }
    segments.push_back(s);
  }
  if (!errors.empty()) throw SceneError(errors);
  return Motion::fromSegments(joints, start, segments);
}

Motion loadMotionFile(const std::string& path) {
  return endsWith(path, ".csv") ? loadMotionCsv(path) : loadMotionProfile(path);
}

Motion loadSceneMotion(const Scene& scene, const std::string& name) {
  std::vector<std::string> names;
  for (const auto& m : scene.motions) {
    if (name.empty() || m.name == name) return loadMotionFile(m.resolved);
    names.push_back(m.name);
  }
  std::string message = name.empty() ? "the scene names no motion (add `motions: [{name, file}]`)"
                                     : "the scene names no motion '" + name + "'";
  if (!name.empty()) {
    const std::string hint = didYouMean(name, names);
    if (!hint.empty()) message += " (did you mean '" + hint + "'?)";
  }
  if (!names.empty()) {
    message += "; its motions:";
    for (const auto& n : names) message += " " + n;
  }
  throw SceneError({Diagnostic{{scene.path, 0, 0}, "", message}});
}

}  // namespace rs
