// Motion files: CSV samples and YAML point-to-point profiles.
#include "engine/model/motion_io.hpp"

#include "engine/model/yaml_util.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <fstream>
#include <sstream>

namespace rs {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The last component of a full name ("U" of "base/arm/U").
std::string leafOf(const std::string& name) { return name.substr(name.rfind('/') + 1); }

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

/// The whole file, or nullopt when it cannot be opened.
std::optional<std::string> readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Motion parseMotionCsv(const std::string& text, const std::string& path) {
  std::istringstream in(text);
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

/// The profile's YAML document. Throws SceneError at a syntax error.
yamlutil::Document parseProfileYaml(const std::string& text, const std::string& path) {
  try {
    return yamlutil::Document::parse(text);
  } catch (const yamlutil::ParseError& e) {
    throw SceneError({Diagnostic{{path, e.line, e.column}, "", std::string("malformed YAML: ") + e.what()}});
  }
}

Motion parseMotionProfile(const std::string& text, const std::string& path) {
  std::vector<Diagnostic> errors;
  const yamlutil::Document doc = parseProfileYaml(text, path);
  const yamlutil::Node root = doc.root();
  yamlutil::Reader reader(path, errors);
  yamlutil::MapView top(reader, root, {"joints", "start", "start_deg", "segments", "payload"}, "motion profile", "");
  if (!top.ok()) throw SceneError(errors);
  std::vector<std::string> joints;
  if (const auto* j = top.find("joints"); j && j->isSequence()) {
    for (size_t i = 0; i < j->size(); ++i)
      if (auto s = reader.string((*j)[i], "a joint name", "joints")) joints.push_back(*s);
  } else {
    reader.error(top.node(), "joints", "the profile needs 'joints: [NAME, ...]'");
  }
  if (!errors.empty()) throw SceneError(errors);
  const size_t n = joints.size();
  auto vectorOf = [&](const yamlutil::Node* node, bool deg, const std::string& element) -> std::optional<Eigen::VectorXd> {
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
  // What it carries: `payload: NAME | none` for the whole profile, a segment's own over that segment.
  struct Carried {
    std::string name;  // "" : none
    SourceMark mark;
  };
  auto payloadOf = [&](const yamlutil::Node& node, const std::string& element) -> std::optional<Carried> {
    auto name = reader.string(node, "payload (a payload's name, or none)", element);
    if (!name) return std::nullopt;
    return Carried{*name == "none" ? std::string() : *name, reader.mark(node)};
  };
  Carried whole;
  if (const auto* p = top.find("payload"))
    if (auto c = payloadOf(*p, "payload")) whole = *c;
  std::vector<Carried> carried;
  std::vector<MotionSegment> segments;
  const auto* segs = top.find("segments");
  if (!segs || !segs->isSequence() || segs->size() == 0) {
    reader.error(top.node(), "segments", "the profile needs a non-empty list 'segments'");
    throw SceneError(errors);
  }
  int index = 0;
  for (size_t i = 0; i < segs->size(); ++i) {
    const yamlutil::Node node = (*segs)[i];
    const std::string element = "segment " + std::to_string(++index);
    yamlutil::MapView seg(reader, node, {"to", "to_deg", "duration", "payload"}, element, element);
    if (!seg.ok()) continue;
    MotionSegment s;
    carried.push_back(whole);
    if (const auto* p = seg.find("payload"))
      if (auto c = payloadOf(*p, element)) carried.back() = *c;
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
  Motion motion = Motion::fromSegments(joints, start, segments);
  // Spans of consecutive segments carrying the same payload.
  std::vector<PayloadSpan> spans;
  double t = 0.0;
  for (size_t k = 0; k < segments.size(); ++k) {
    const double end = t + segments[k].duration;
    if (!carried[k].name.empty()) {
      if (!spans.empty() && spans.back().payload == carried[k].name && spans.back().end == t)
        spans.back().end = end;
      else
        spans.push_back({t, end, carried[k].name, carried[k].mark});
    }
    t = end;
  }
  motion.setPayloads(std::move(spans));
  return motion;
}

/// The CSV header: the first line that is neither blank nor a `#` comment. Its bytes
/// [begin, end) without the line break, its 1-based number; nullopt when there is none.
struct TextLine {
  std::size_t begin = 0, end = 0;
  int number = 0;
};
std::optional<TextLine> csvHeaderLine(const std::string& text) {
  std::size_t begin = 0;
  for (int number = 1; begin < text.size(); ++number) {
    const std::size_t newline = text.find('\n', begin);
    const std::size_t end = newline == std::string::npos ? text.size() : newline;
    const std::string line = text.substr(begin, end - begin);
    if (!trim(line).empty() && trim(line)[0] != '#') return TextLine{begin, end, number};
    begin = end + 1;
  }
  return std::nullopt;
}

/// A name as a plain YAML scalar in a flow or block sequence reads back as itself.
bool plainYamlSafe(const std::string& name) {
  if (name.empty() || name.front() == ' ' || name.back() == ' ') return false;
  if (std::string("-?!&*|>%@`\"'").find(name.front()) != std::string::npos) return false;
  return name.find_first_of(",[]{}#:\"'\\\t") == std::string::npos;
}

/// `name` as a double-quoted YAML scalar.
std::string doubleQuoted(const std::string& name) {
  std::string out = "\"";
  for (char ch : name) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

}  // namespace

Motion loadMotionCsv(const std::string& path) {
  const auto text = readWholeFile(path);
  if (!text) throw SceneError({Diagnostic{{path, 0, 0}, "", "cannot open the motion file"}});
  return parseMotionText(*text, true, path);
}

Motion loadMotionProfile(const std::string& path) {
  const auto text = readWholeFile(path);
  if (!text) throw SceneError({Diagnostic{{path, 0, 0}, "", "cannot open the motion profile"}});
  return parseMotionText(*text, false, path);
}

Motion loadMotionFile(const std::string& path) { return isMotionCsv(path) ? loadMotionCsv(path) : loadMotionProfile(path); }

bool isMotionCsv(const std::string& path) { return endsWith(path, ".csv"); }

Motion parseMotionText(const std::string& text, bool is_csv, const std::string& path) {
  Motion motion = is_csv ? parseMotionCsv(text, path) : parseMotionProfile(text, path);
  std::vector<SourceMark> marks;
  for (const MotionJointName& j : motionJointNames(text, is_csv, path)) marks.push_back(j.mark);
  motion.setJointMarks(std::move(marks));
  return motion;
}

std::vector<MotionJointName> motionJointNames(const std::string& text, bool is_csv, const std::string& path) {
  std::vector<MotionJointName> out;
  if (is_csv) {
    const auto header = csvHeaderLine(text);
    if (!header) throw SceneError({Diagnostic{{path, 0, 0}, "", "no header line"}});
    const std::string line = text.substr(header->begin, header->end - header->begin);
    const auto row = cells(line);
    for (std::size_t c = 1; c < row.size(); ++c) {
      std::string name = row[c].first;
      if (endsWith(name, "_deg")) name.resize(name.size() - 4);
      // The trimmed cell starts after the cell's leading blanks.
      const std::size_t cell = static_cast<std::size_t>(row[c].second - 1);
      const std::size_t at = line.find_first_not_of(" \t\r", cell);
      out.push_back({name, {path, header->number, static_cast<int>(at) + 1}, header->begin + at, name.size()});
    }
    return out;
  }
  const yamlutil::Document doc = parseProfileYaml(text, path);
  const yamlutil::Node root = doc.root();
  const yamlutil::Node joints = root.isMap() ? root["joints"] : yamlutil::Node();
  if (!joints || !joints.isSequence())
    throw SceneError({Diagnostic{{path, 1, 1}, "joints", "the profile needs 'joints: [NAME, ...]'"}});
  for (size_t i = 0; i < joints.size(); ++i) {
    const yamlutil::Node n = joints[i];
    const SourceMark mark{path, n.line(), n.column()};
    if (!n.isScalar()) throw SceneError({Diagnostic{mark, "joints", "a joint name must be a string"}});
    const std::string name = n.scalar();
    // A quoted name's mark is at its opening quote.
    out.push_back({name, mark, n.offset() + (n.quoted() ? 1 : 0), name.size()});
  }
  return out;
}

std::string renameJointsInMotionText(const std::string& text, bool is_csv,
                                     const std::map<std::string, std::string>& renames, const std::string& path) {
  std::string out = text;
  const std::vector<MotionJointName> names = motionJointNames(text, is_csv, path);
  // From the last name to the first, so that earlier offsets stay valid.
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    const auto found = renames.find(it->name);
    if (found == renames.end()) continue;
    const std::string& to = found->second;
    auto refuse = [&](const std::string& why) {
      throw SceneError({Diagnostic{it->mark, "joint '" + it->name + "'", "cannot rename it to '" + to + "': " + why}});
    };
    if (text.compare(it->offset, it->length, it->name) != 0)
      refuse("the name is written with escapes; rename it in the file by hand");
    std::string written = to;
    if (is_csv) {
      if (to.find_first_of(",\r\n") != std::string::npos) refuse("a CSV column name cannot hold a comma or a line break");
    } else {
      const bool quoted = it->offset > 0 && (text[it->offset - 1] == '"' || text[it->offset - 1] == '\'');
      if (quoted) {
        const char quote = text[it->offset - 1];
        const bool clean = quote == '"' ? to.find_first_of("\"\\") == std::string::npos : to.find('\'') == std::string::npos;
        if (!clean) refuse(std::string("the new name holds the quote ") + quote + " the file writes the name in");
      } else if (!plainYamlSafe(to)) {
        written = doubleQuoted(to);
      }
    }
    out.replace(it->offset, it->length, written);
  }
  return out;
}

std::string sceneMotionText(const Scene::NamedMotion& motion) {
  if (motion.edited_text) return *motion.edited_text;
  const auto text = readWholeFile(motion.resolved);
  if (!text) throw SceneError({Diagnostic{{motion.resolved, 0, 0}, "motion '" + motion.name + "'", "cannot open the motion file"}});
  return *text;
}

Motion loadSceneMotion(const Scene& scene, const std::string& name) {
  std::vector<std::string> names;
  for (const auto& m : scene.motions) {
    if (!name.empty() && m.name != name) {
      names.push_back(m.name);
      continue;
    }
    Motion motion = parseMotionText(sceneMotionText(m), isMotionCsv(m.resolved), m.resolved);
    // The entry's payload, for a motion whose file names none; every payload one of the scene's.
    if (!m.payload.empty()) {
      if (!motion.payloads().empty())
        throw SceneError({Diagnostic{m.payload_mark, "motion '" + m.name + "'",
                                     "the motion file names its payloads itself; give `payload` in one place"}});
      motion.carryThroughout(m.payload, m.payload_mark);
    }
    std::vector<std::string> payload_names;
    for (const Payload& p : scene.payloads) payload_names.push_back(p.name);
    std::vector<Diagnostic> unknown_payloads;
    for (const PayloadSpan& span : motion.payloads())
      if (std::find(payload_names.begin(), payload_names.end(), span.payload) == payload_names.end()) {
        const std::string hint = didYouMean(span.payload, payload_names);
        unknown_payloads.push_back({span.mark, "motion '" + m.name + "'",
                                    "no payload '" + span.payload + "' in scene '" + scene.path + "'" +
                                        (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)")});
      }
    if (!unknown_payloads.empty()) throw SceneError(unknown_payloads);
    // Every joint it names must be a joint of the scene (at any level: flattening keeps every
    // joint). A scene that does not flatten is reported by whoever flattens it.
    std::vector<std::string> scene_joints;
    try {
      for (const FlatJoint& j : flatten(scene).joints) scene_joints.push_back(j.name);
    } catch (const SceneError&) {
      return motion;
    }
    std::vector<Diagnostic> unknown;
    for (std::size_t c = 0; c < motion.joints().size(); ++c) {
      const std::string& j = motion.joints()[c];
      if (std::find(scene_joints.begin(), scene_joints.end(), j) != scene_joints.end()) continue;
      std::string hint = didYouMean(j, scene_joints);
      if (hint.empty()) {  // moved into or out of a module: the one joint of the same own name
        std::vector<std::string> same_leaf;
        for (const std::string& s : scene_joints)
          if (leafOf(s) == leafOf(j)) same_leaf.push_back(s);
        if (same_leaf.size() == 1) hint = same_leaf.front();
      }
      unknown.push_back({motion.jointMark(c), "motion '" + m.name + "'",
                         "no joint '" + j + "' in scene '" + scene.path + "'" +
                             (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)")});
    }
    if (!unknown.empty()) throw SceneError(unknown);
    return motion;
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
