// URDF import (see urdf_import.hpp).
#include "engine/exchange/urdf_import.hpp"

#include "engine/model/text_check.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace rs {
namespace {

using tinyxml2::XMLElement;

/// One pass over a URDF document, collecting every problem before throwing.
class UrdfReader {
 public:
  UrdfReader(std::string file, const UrdfImportOptions& options) : file_(std::move(file)), options_(options) {}

  Scene read() {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(file_.c_str()) != tinyxml2::XML_SUCCESS) {
      const int line = doc.ErrorLineNum();
      throw SceneError({{{file_, line, line > 0 ? 1 : 0}, "", std::string("cannot read URDF: ") + doc.ErrorStr()}});
    }
    checkUtf8();
    const XMLElement* robot = doc.RootElement();
    if (!robot || std::string(robot->Name()) != "robot")
      throw SceneError({{mark(robot), "", "the root element must be <robot>"}});
    Scene scene;
    scene.path = file_;
    Module& top = scene.top;
    top.name = top.declared_name = sanitized(attr(robot, "name", "robot"), robot, "robot");
    top.source_path = file_;
    top.level = Level::High;
    top.mark = mark(robot);

    for (const XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "link") readLink(e, top);
      else if (tag == "joint") readJoint(e, top);
      else if (tag == "material") continue;  // colours: nothing of the model
      else if (tag == "transmission" || tag == "gazebo")
        warn(e, "<" + tag + ">", "not imported (RStation's transmissions are gear trains written in the scene)");
      else
        warn(e, "<" + tag + ">", "unknown URDF tag, ignored");
    }
    connectTree(robot, scene);
    if (errors_.empty()) coupleMimics(top);
    else checkMimicNames();  // an unknown leader is reported with the other errors
    if (!errors_.empty()) throw SceneError(errors_);
    scene.warnings = warnings_;
    (void)flatten(scene);  // the whole scene or a SceneError naming the URDF's lines
    return scene;
  }

 private:
  struct JointInfo {
    std::string parent, child;
    const XMLElement* e = nullptr;
  };

  /// A <mimic joint="leader" multiplier="k" offset="c"/>: q_follower = k q_leader + c.
  struct Mimic {
    std::string follower, leader;
    double multiplier = 1.0, offset = 0.0;
    const XMLElement* e = nullptr;
  };

  SourceMark mark(const XMLElement* e) const { return {file_, e ? e->GetLineNum() : 0, e ? 1 : 0}; }
  void error(const XMLElement* e, const std::string& element, const std::string& message) {
    errors_.push_back({mark(e), element, message});
  }
  void warn(const XMLElement* e, const std::string& element, const std::string& message) {
    warnings_.push_back({mark(e), element, message});
  }

  static std::string attr(const XMLElement* e, const char* name, const std::string& fallback = "") {
    const char* v = e ? e->Attribute(name) : nullptr;
    return v ? std::string(v) : fallback;
  }

  /// A name usable in RStation references: '.' and '/' separate ports and modules there.
  std::string sanitized(const std::string& name, const XMLElement* e, const std::string& what) {
    std::string out = name;
    for (char& c : out)
      if (c == '.' || c == '/') c = '_';
    if (out != name) warn(e, what + " '" + name + "'", "renamed '" + out + "' ('.' and '/' separate ports and modules in scenes)");
    return out;
  }

  /// Parses a number attribute; false (with an error) when present but not a number.
  bool number(const XMLElement* e, const char* name, const std::string& element, double& out) {
    const char* v = e->Attribute(name);
    if (!v) return false;
    std::istringstream in(v);
    in.imbue(std::locale::classic());
    if (!(in >> out) || !(in >> std::ws).eof() || !std::isfinite(out)) {
      error(e, element, std::string("attribute ") + name + "=\"" + v + "\" is not a number");
      return false;
    }
    return true;
  }

  /// Parses "x y z"; `fallback` when absent.
  Vec3 vector(const XMLElement* e, const char* name, const std::string& element, const Vec3& fallback) {
    const char* v = e ? e->Attribute(name) : nullptr;
    if (!v) return fallback;
    std::istringstream in(v);
    in.imbue(std::locale::classic());
    Vec3 out;
    if (!(in >> out.x() >> out.y() >> out.z()) || !(in >> std::ws).eof() || !out.allFinite()) {
      error(e, element, std::string("attribute ") + name + "=\"" + v + "\" is not three numbers");
      return fallback;
    }
    return out;
  }

  /// Every name read reaches JSON output and messages: a URDF tinyxml2 accepted must still be
  /// UTF-8 (it does not check). Throws SceneError at the first invalid byte.
  void checkUtf8() const {
    std::ifstream in(file_, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t bad = firstInvalidUtf8(text);
    if (bad == std::string::npos) return;
    const TextPosition at = positionOf(text, bad);
    throw SceneError({{{file_, at.line, at.column}, "",
                       "invalid UTF-8 (" + describeByte(static_cast<unsigned char>(text[bad])) + "): a URDF must be UTF-8 text"}});
  }

  /// The pose of an element's <origin xyz rpy> (identity when absent); |x| ≤ kMaxCoordinate.
  SE3 origin(const XMLElement* parent, const std::string& element) {
    const XMLElement* o = parent->FirstChildElement("origin");
    if (!o) return SE3();
    const Vec3 xyz = vector(o, "xyz", element, Vec3::Zero());
    if (xyz.cwiseAbs().maxCoeff() > kMaxCoordinate) {
      error(o, element, std::string("<origin xyz=\"") + attr(o, "xyz") + "\"> is out of range: each coordinate must lie within ±" +
                            formatShort(kMaxCoordinate) + " m");
      return SE3();
    }
    return poseFromXyzRpy(xyz, vector(o, "rpy", element, Vec3::Zero()));
  }

  /// Warns about children other than `known`.
  void onlyChildren(const XMLElement* e, std::initializer_list<const char*> known, const std::string& element) {
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      bool ok = false;
      for (const char* k : known) ok |= std::string(c->Name()) == k;
      if (!ok) warn(c, element, "unknown tag <" + std::string(c->Name()) + "> in <" + e->Name() + ">, ignored");
    }
  }

  /// Resolves a mesh filename: package://PKG/PATH on the search path, relative paths next to
  /// the URDF then on the search path. Empty when not found.
  std::string resolveMesh(const std::string& filename) const {
    std::vector<fs::path> candidates;
    const fs::path here = fs::path(file_).parent_path();
    if (filename.rfind("package://", 0) == 0) {
      const std::string rest = filename.substr(10);
      const auto slash = rest.find('/');
      const std::string pkg = rest.substr(0, slash), sub = slash == std::string::npos ? "" : rest.substr(slash + 1);
      for (const std::string& dir : options_.search_path) {
        candidates.push_back(fs::path(dir) / pkg / sub);
        candidates.push_back(fs::path(dir) / sub);
      }
      candidates.push_back(here / sub);
    } else {
      const std::string path = filename.rfind("file://", 0) == 0 ? filename.substr(7) : filename;
      if (fs::path(path).is_absolute()) {
        candidates.push_back(path);
      } else {
        candidates.push_back(here / path);
        for (const std::string& dir : options_.search_path) candidates.push_back(fs::path(dir) / path);
      }
    }
    for (const fs::path& c : candidates) {
      std::error_code ec;
      if (fs::is_regular_file(c, ec)) return fs::absolute(c).lexically_normal().generic_string();
    }
    return "";
  }

  /// The shape of a <visual> or <collision> at its origin: a mesh file, or a box, cylinder or
  /// sphere primitive (kept as such). Nothing (with an error or warning) when it has none.
  std::optional<MeshRef> shapeOf(const XMLElement* v, const std::string& element) {
    const XMLElement* g = v->FirstChildElement("geometry");
    if (!g) {
      error(v, element, std::string("<") + v->Name() + "> without <geometry>");
      return std::nullopt;
    }
    const XMLElement* shape = g->FirstChildElement();
    if (!shape) {
      error(g, element, "<geometry> without a shape (mesh, box, cylinder or sphere)");
      return std::nullopt;
    }
    const std::string kind = shape->Name();
    MeshRef ref;
    ref.offset = origin(v, element);
    double a = 0.0, b = 0.0;
    if (kind == "box") {
      ref.kind = ShapeKind::Box;
      ref.size = vector(shape, "size", element, Vec3::Zero());  // full edges x y z
    } else if (kind == "cylinder") {
      ref.kind = ShapeKind::Cylinder;  // along z, centred on the origin
      const bool ok = number(shape, "radius", element, a) & number(shape, "length", element, b);
      if (!ok) a = 0.0;
      ref.size = Vec3(a, b, 0.0);
    } else if (kind == "sphere") {
      ref.kind = ShapeKind::Sphere;
      number(shape, "radius", element, a);
      ref.size = Vec3(a, 0.0, 0.0);
    } else if (kind != "mesh") {
      warn(shape, element, "<" + kind + "> shapes are not imported (mesh, box, cylinder, sphere)");
      return std::nullopt;
    }
    if (ref.kind != ShapeKind::File) {
      const int dims = ref.kind == ShapeKind::Box ? 3 : ref.kind == ShapeKind::Cylinder ? 2 : 1;
      if (!(ref.size.head(dims).minCoeff() > 0.0)) {
        error(shape, element, "<" + kind + "> needs positive " +
                                  (kind == "box" ? "size=\"x y z\"" : kind == "cylinder" ? "radius and length" : "radius"));
        return std::nullopt;
      }
      return ref;
    }
    const XMLElement* m = shape;
    const std::string filename = attr(m, "filename");
    if (filename.empty()) {
      error(m, element, "<mesh> without a filename");
      return std::nullopt;
    }
    ref.resolved = resolveMesh(filename);
    if (ref.resolved.empty()) {
      std::string where = "next to the URDF";
      for (const std::string& d : options_.search_path) where += ", in " + d;
      if (options_.missing_mesh_is_warning) {
        warn(m, element, "mesh '" + filename + "' not found (looked " + where + "); left out");
        return std::nullopt;
      }
      error(m, element, "mesh '" + filename + "' not found (looked " + where + "; add a directory with --package-path)");
      return std::nullopt;
    }
    ref.file = "";  // saveScene writes it relative to the scene file
    ref.scale = vector(m, "scale", element, Vec3::Ones());
    return ref;
  }

  static bool sameShape(const MeshRef& x, const MeshRef& y) {
    return x.kind == y.kind && x.resolved == y.resolved && x.scale == y.scale && x.size == y.size &&
           x.offset.isApprox(y.offset, 0.0);
  }

  void readLink(const XMLElement* e, Module& top) {
    const std::string raw = attr(e, "name");
    if (raw.empty()) {
      error(e, "<link>", "a link needs a name");
      return;
    }
    Link l;
    l.name = sanitized(raw, e, "link");
    const std::string element = "link '" + l.name + "'";
    l.mark = mark(e);
    if (link_line_.count(l.name)) {
      error(e, element, "a second link of this name (the first is at line " + std::to_string(link_line_[l.name]) + ")");
      return;
    }
    link_line_[l.name] = e->GetLineNum();
    onlyChildren(e, {"inertial", "visual", "collision"}, element);
    if (const XMLElement* in = e->FirstChildElement("inertial")) {
      onlyChildren(in, {"origin", "mass", "inertia"}, element);
      const SE3 frame = origin(in, element);
      double mass = 0.0;
      const XMLElement* me = in->FirstChildElement("mass");
      if (!me || !number(me, "value", element, mass)) error(me ? me : in, element, "<inertial> needs <mass value=\"...\"/>");
      Mat3 I = Mat3::Zero();
      if (const XMLElement* ie = in->FirstChildElement("inertia")) {
        const char* names[6] = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
        double v[6] = {0, 0, 0, 0, 0, 0};
        for (int i = 0; i < 6; ++i)
          if (!number(ie, names[i], element, v[i]) && !ie->Attribute(names[i]))
            error(ie, element, std::string("<inertia> needs ") + names[i]);
        I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
      } else {
        error(in, element, "<inertial> needs <inertia .../>");
      }
      // The tensor is given in the inertial frame: in link axes I = R I' Rᵀ.
      l.inertia.mass = mass;
      l.inertia.com = frame.p;
      l.inertia.I_com = frame.R * I * frame.R.transpose();
      const bool massless = mass == 0.0 && I.cwiseAbs().maxCoeff() == 0.0;
      l.has_inertia = !massless;
      if (!massless) {
        const std::string problem = inertiaProblem(l.inertia);
        if (!problem.empty() && options_.unphysical_inertia_is_warning) {
          l.inertia_check_warn = true;  // kept as written, as the scene's `inertia_check: warn`
          warn(in, element, "inertia is not physical: " + problem + " (accepted as published)");
        } else if (!problem.empty()) {
          error(in, element, "inertia is not physical: " + problem + " (--accept-unphysical-inertia imports it as published, with a warning)");
        }
      }
    }
    // Every <visual> and every <collision>, each at its origin. Collision shapes identical to
    // the visuals are not repeated: a link without collision shapes collides with its visuals.
    for (const XMLElement* v = e->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
      if (auto m = shapeOf(v, element)) l.visuals.push_back(std::move(*m));
    for (const XMLElement* c = e->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision"))
      if (auto m = shapeOf(c, element)) l.collisions.push_back(std::move(*m));
    if (l.collisions.size() == l.visuals.size() &&
        std::equal(l.collisions.begin(), l.collisions.end(), l.visuals.begin(), sameShape))
      l.collisions.clear();
    top.links.push_back(std::move(l));
  }

  void readJoint(const XMLElement* e, Module& top) {
    const std::string raw = attr(e, "name");
    if (raw.empty()) {
      error(e, "<joint>", "a joint needs a name");
      return;
    }
    Joint j;
    j.name = sanitized(raw, e, "joint");
    const std::string element = "joint '" + j.name + "'";
    j.mark = mark(e);
    if (joints_.count(j.name)) {
      error(e, element, "a second joint of this name (the first is at line " + std::to_string(joints_[j.name].e->GetLineNum()) + ")");
      return;
    }
    onlyChildren(e, {"origin", "parent", "child", "axis", "limit", "mimic", "dynamics", "safety_controller", "calibration"}, element);
    const std::string type = attr(e, "type");
    if (type == "revolute" || type == "continuous") j.type = JointType::Revolute;
    else if (type == "prismatic") j.type = JointType::Prismatic;
    else if (type == "fixed") j.type = JointType::Fixed;
    else {
      // Kept in the tree as fixed so that the one error is not followed by "not connected".
      error(e, element, "joint type '" + type + "' is not imported (revolute, continuous, prismatic or fixed)");
      j.type = JointType::Fixed;
    }
    const XMLElement* pe = e->FirstChildElement("parent");
    const XMLElement* ce = e->FirstChildElement("child");
    JointInfo info;
    info.e = e;
    info.parent = pe ? sanitized(attr(pe, "link"), pe, "link") : "";
    info.child = ce ? sanitized(attr(ce, "link"), ce, "link") : "";
    if (info.parent.empty() || info.child.empty()) {
      error(e, element, "a joint needs <parent link=\"...\"/> and <child link=\"...\"/>");
      return;
    }
    if (j.type != JointType::Fixed) {
      const XMLElement* ae = e->FirstChildElement("axis");
      const Vec3 axis = vector(ae, "xyz", element, Vec3::UnitX());
      if (!(axis.norm() > 1e-12))
        error(ae ? ae : e, element, "axis " + std::string(attr(ae, "xyz")) + " has zero length");
      else
        j.axis = axis.normalized();
      const XMLElement* le = e->FirstChildElement("limit");
      if (le) {
        double v = 0.0;
        if (type != "continuous") {
          if (number(le, "lower", element, v)) j.limits.lower = v;
          if (number(le, "upper", element, v)) j.limits.upper = v;
          if (j.limits.lower > j.limits.upper) error(le, element, "limit lower > upper");
        }
        // 0 (as exporters write when the value is unknown) reads as not given.
        if (number(le, "effort", element, v) && v > 0.0) j.limits.effort = v;
        if (number(le, "velocity", element, v) && v > 0.0) j.limits.velocity = v;
      } else if (type != "continuous") {
        warn(e, element, type + " joint without <limit>: imported without position limits");
      }
    }
    if (const XMLElement* me = e->FirstChildElement("mimic")) {
      Mimic mimic;
      mimic.follower = j.name;
      mimic.e = me;
      mimic.leader = attr(me, "joint");
      if (mimic.leader.empty()) {
        error(me, element, "<mimic> needs joint=\"...\" (the joint it follows)");
      } else {
        mimic.leader = sanitized(mimic.leader, me, "joint");
        number(me, "multiplier", element, mimic.multiplier);
        number(me, "offset", element, mimic.offset);
        mimics_.push_back(mimic);
      }
    }
    if (const XMLElement* de = e->FirstChildElement("dynamics")) {
      double d = 0.0, f = 0.0;
      number(de, "damping", element, d);
      number(de, "friction", element, f);
      if (d != 0.0 || f != 0.0) warn(de, element, "<dynamics> damping and friction are not imported");
    }
    // The joint's origin is a port on the parent link; the child link's origin is the child port.
    const std::string port = j.name;
    pending_ports_.push_back({info.parent, {port, origin(e, element), mark(e)}});
    j.parent = info.parent + "." + port;
    j.child = info.child;
    joints_[j.name] = info;
    joint_order_.push_back(j.name);
    top.joints.push_back(std::move(j));
  }

  /// Checks the tree (one parent per link, one root, no cycle), places the ports, picks the
  /// ground and the gateways.
  void connectTree(const XMLElement* robot, Scene& scene) {
    Module& top = scene.top;
    std::map<std::string, Link*> links;
    for (Link& l : top.links) links[l.name] = &l;
    std::map<std::string, std::string> parent_joint;  // child link → joint
    std::vector<std::string> link_names;
    for (const Link& l : top.links) link_names.push_back(l.name);
    for (const std::string& name : joint_order_) {
      const JointInfo& j = joints_[name];
      const std::string element = "joint '" + name + "'";
      bool ok = true;
      for (const std::string* side : {&j.parent, &j.child})
        if (!links.count(*side)) {
          const std::string hint = didYouMean(*side, link_names);
          error(j.e, element, "no link '" + *side + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
          ok = false;
        }
      if (!ok) continue;
      if (parent_joint.count(j.child)) {
        const JointInfo& first = joints_[parent_joint[j.child]];
        error(j.e, element,
              "link '" + j.child + "' already has a parent joint, '" + parent_joint[j.child] + "' at line " +
                  std::to_string(first.e->GetLineNum()) + ": a URDF is a tree, so this closes a loop (write loops in the scene)");
        continue;
      }
      parent_joint[j.child] = name;
    }
    for (auto& [link, port] : pending_ports_)
      if (links.count(link)) links[link]->ports.push_back(port);
    std::vector<std::string> roots;
    for (const Link& l : top.links)
      if (!parent_joint.count(l.name)) roots.push_back(l.name);
    if (top.links.empty()) {
      error(robot, "robot '" + top.name + "'", "no links");
      return;
    }
    if (roots.empty()) {
      error(robot, "robot '" + top.name + "'", "every link has a parent: the joints form a loop, and there is no root link");
      return;
    }
    if (roots.size() > 1) {
      std::string list;
      for (const std::string& r : roots) list += (list.empty() ? "'" : ", '") + r + "'";
      error(robot, "robot '" + top.name + "'", "more than one root link (" + list + "): the links are not connected into one tree");
      return;
    }
    // Depth of every link from the root; links never reached sit on a cycle.
    std::map<std::string, std::vector<std::string>> children;
    for (const auto& [child, joint] : parent_joint) children[joints_[joint].parent].push_back(child);
    // Iteratively, with a stack of (link, depth): a chain as long as the URDF would overflow
    // the call stack if walked recursively (100,000 links).
    std::map<std::string, int> depth;
    std::vector<std::pair<std::string, int>> to_visit{{roots[0], 0}};
    while (!to_visit.empty()) {
      auto [l, d] = std::move(to_visit.back());
      to_visit.pop_back();
      depth[l] = d;
      for (const std::string& c : children[l]) to_visit.emplace_back(c, d + 1);
    }
    for (const Link& l : top.links)
      if (!depth.count(l.name))
        error(joints_[parent_joint[l.name]].e, "link '" + l.name + "'",
              "on a cycle of joints not reachable from the root '" + roots[0] + "': a URDF is a tree");
    scene.ground = roots[0];
    scene.ground_mark = links[roots[0]]->mark;
    top.gateways.push_back({"base", roots[0], links[roots[0]]->mark});
    if (!errors_.empty()) return;
    const std::string tip = chooseFlange(robot, top, roots[0], parent_joint, children, depth);
    if (!tip.empty() && tip != roots[0]) top.gateways.push_back({"flange", tip, links[tip]->mark});
  }

  static bool named(const std::string& name, const char* word) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    return lower.find(word) != std::string::npos;
  }

  /// The flange: the link asked for, else the deepest link not reached through a gripper joint
  /// (see the header comment), else the deepest link. Says which and why in notes_.
  std::string chooseFlange(const XMLElement* robot, const Module& top, const std::string& root,
                           const std::map<std::string, std::string>& parent_joint,
                           const std::map<std::string, std::vector<std::string>>& children,
                           const std::map<std::string, int>& depth) {
    std::vector<std::string> names;
    for (const Link& l : top.links) names.push_back(l.name);
    if (!options_.flange.empty()) {
      const std::string element = "robot '" + top.name + "'";
      if (!depth.count(options_.flange)) {
        const std::string hint = didYouMean(options_.flange, names);
        error(robot, element, "the flange asked for, '" + options_.flange + "', is not a link of this URDF" +
                                  (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
        return "";
      }
      if (options_.flange == root) {
        error(robot, element, "the flange asked for, '" + options_.flange + "', is the root link (the ground)");
        return "";
      }
      notes_.flange = options_.flange;
      notes_.flange_reason = "as asked";
      return options_.flange;
    }
    std::set<std::string> mimic_joints;
    for (const Mimic& mm : mimics_) mimic_joints.insert(mm.follower), mimic_joints.insert(mm.leader);
    auto type = [&](const std::string& joint) { return attr(joints_.at(joint).e, "type"); };
    // Why the joint into `link` starts a gripper ("" : it does not).
    auto gripperJoint = [&](const std::string& link, bool parent_is_gripper) -> std::string {
      const std::string& joint = parent_joint.at(link);
      const std::string& parent = joints_.at(joint).parent;
      const bool movable = type(joint) != "fixed";
      if (parent_is_gripper) return "beyond a gripper";
      if (mimic_joints.count(joint)) return "joint '" + joint + "' is a mimic joint";
      if (named(joint, "finger") || named(joint, "gripper")) return "joint '" + joint + "' is named as a gripper's";
      if (named(link, "finger") || named(link, "gripper")) return "link '" + link + "' is named as a gripper's";
      if (movable && named(parent, "hand")) return "joint '" + joint + "' moves on the hand '" + parent + "'";
      if (type(joint) == "prismatic") {
        int slides = 0;  // a finger slide: its link carries another slide (two fingers)
        for (const std::string& c : children.count(parent) ? children.at(parent) : std::vector<std::string>{})
          slides += type(parent_joint.at(c)) == "prismatic";
        if (slides >= 2) return "joint '" + joint + "' is one of the finger slides on '" + parent + "'";
      }
      return "";
    };
    std::map<std::string, std::string> gripper;  // link → why it is on a gripper
    // From the root down, a link before its children (iteratively: a chain can be as long as
    // the URDF); a link's mark depends only on its parent's, so sibling order does not matter.
    std::vector<std::string> to_mark{root};
    while (!to_mark.empty()) {
      const std::string l = std::move(to_mark.back());
      to_mark.pop_back();
      if (!children.count(l)) continue;
      for (const std::string& c : children.at(l)) {
        const std::string why = gripperJoint(c, gripper.count(l) > 0);
        if (!why.empty()) gripper[c] = why == "beyond a gripper" ? gripper[l] : why;
        to_mark.push_back(c);
      }
    }
    std::string longest = root, arm = root;
    for (const Link& l : top.links) {
      if (!depth.count(l.name)) continue;
      if (depth.at(l.name) >= depth.at(longest)) longest = l.name;
      if (!gripper.count(l.name) && depth.at(l.name) >= depth.at(arm)) arm = l.name;
    }
    notes_.flange = arm != root ? arm : longest;
    if (arm == root) {
      notes_.flange_reason = "the end of the longest chain (every chain end is on a gripper)";
    } else if (arm == longest) {
      notes_.flange_reason = "the end of the longest chain";
    } else {
      notes_.flange_reason = "the end of the longest chain not on a gripper ('" + longest + "' is not: " + gripper[longest] + ")";
    }
    return notes_.flange;
  }

  /// Errors for mimics that name no joint of the URDF, or their own joint.
  bool checkMimicNames() {
    bool ok = true;
    for (const Mimic& mm : mimics_) {
      const std::string element = "joint '" + mm.follower + "'";
      if (!joints_.count(mm.leader)) {
        const std::string hint = didYouMean(mm.leader, joint_order_);
        error(mm.e, element,
              "<mimic> names joint '" + mm.leader + "', which this URDF does not have" +
                  (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
        ok = false;
      } else if (mm.leader == mm.follower) {
        error(mm.e, element, "<mimic> names the joint itself");
        ok = false;
      }
    }
    return ok;
  }

  /// Mimic joints as belts (see the header comment): q_f = k q_l + c becomes a belt between
  /// pulleys on the two child links, open or crossed for the sign of k, pitch radii r_f = r_l/|k|;
  /// c is the follower's `initial`, where the belt engages. What cannot map is warned about.
  void coupleMimics(Module& top) {
    if (mimics_.empty() || !checkMimicNames()) return;
    std::map<std::string, Joint*> joints;
    for (Joint& j : top.joints) joints[j.name] = &j;
    std::map<std::string, Link*> links;
    for (Link& l : top.links) links[l.name] = &l;
    std::map<std::string, Port> ports;  // joint → its port on the parent link (T_parent,joint)
    for (const auto& [link, port] : pending_ports_) ports[port.name] = port;

    struct Coupling {
      const Mimic* mimic = nullptr;
      double distance = 0.0;  ///< between the two axes [m]
      bool crossed = false;
    };
    std::map<std::string, Coupling> accepted;  // follower → coupling
    for (const Mimic& mm : mimics_) {
      const std::string element = "joint '" + mm.follower + "'";
      const Joint& f = *joints[mm.follower];
      const Joint& l = *joints[mm.leader];
      const std::string what = "mimic of joint '" + mm.leader + "' (q = " + formatShort(mm.multiplier) + " q_" + mm.leader +
                               (mm.offset != 0.0 ? " + " + formatShort(mm.offset) : "") + ") not coupled, the joint is driven on its own: ";
      auto reject = [&](const std::string& why) { warn(mm.e, element, what + why); };
      if (f.type == JointType::Fixed || l.type == JointType::Fixed) {
        reject("a fixed joint has no coordinate to couple");
        continue;
      }
      if (f.type != JointType::Revolute || l.type != JointType::Revolute) {
        reject("prismatic mimics are not mapped (a belt or gear pair couples two turns; RStation couples a slide "
               "to a turn only by rack and pinion, and two slides not at all)");
        continue;
      }
      if (mm.multiplier == 0.0) {
        reject("multiplier 0 holds the joint at its offset, which no pulley ratio gives (r = r_leader / |k|)");
        continue;
      }
      const std::string& pf = joints_[mm.follower].parent;
      const std::string& pl = joints_[mm.leader].parent;
      if (pf != pl) {
        reject("it and joint '" + mm.leader + "' do not share a parent link ('" + pf + "' and '" + pl +
               "'): a belt couples two joints through its carrier, the link holding both pulley axes, so only two "
               "joints on one parent link are coupled");
        continue;
      }
      // Both axes in the parent link's frame: u = R_port a, through the port's origin.
      const Port& port_f = ports[mm.follower];
      const Port& port_l = ports[mm.leader];
      const Vec3 uf = port_f.pose.R * f.axis, ul = port_l.pose.R * l.axis;
      const double sine = uf.cross(ul).norm();
      if (sine > 1e-9) {
        reject("its axis and that of joint '" + mm.leader + "' are not parallel (at " +
               formatShort(std::asin(std::min(1.0, sine)) * 180.0 / M_PI) +
               "° in '" + pf + "'): a belt needs parallel axes (bevel pairs are not mapped)");
        continue;
      }
      Vec3 d = port_f.pose.p - port_l.pose.p;
      d -= ul * ul.dot(d);
      if (d.norm() <= 1e-9) {
        reject("it turns on the same axis as joint '" + mm.leader + "': no belt runs between two pulleys on one axis");
        continue;
      }
      // Walk the leaders already coupled: a cycle of mimics would constrain the joints twice.
      bool cycle = false;
      for (std::string x = mm.leader; accepted.count(x); x = accepted[x].mimic->leader) cycle |= x == mm.follower;
      if (cycle) {
        reject("joint '" + mm.leader + "' follows this joint through other mimics (a cycle)");
        continue;
      }
      // Open belt: ε = +1 when the axes point the same way; crossed turns it over. ε must be sign k.
      accepted[mm.follower] = {&mm, d.norm(), (mm.multiplier > 0.0) != (uf.dot(ul) > 0.0)};
    }
    if (accepted.empty()) return;

    // Pitch radii: along each tree of mimics from its root leader (factor 1), r_f = r_l / |k|, all
    // scaled by R per tree so that every pair's radii sum to half its centre distance (no overlap,
    // open or crossed). Offsets: initial_f = k initial_l + c.
    // root(j), factor(j) and initial(j) along j's chain of leaders, evaluated from the root
    // leader down (factor_f = factor_l / |k|, initial_f = k initial_l + c, as the recursion
    // would) without recursion, and memoised: each joint of a chain as long as the URDF once.
    struct ChainValue {
      std::string root;
      double factor = 1.0;
      double initial = 0.0;
    };
    std::map<std::string, ChainValue> chain_values;
    auto chainValue = [&](const std::string& j) -> const ChainValue& {
      std::vector<std::string> pending;  // j, its leader, ... up to a known or a root joint
      std::string x = j;
      while (!chain_values.count(x) && accepted.count(x)) {
        pending.push_back(x);
        x = accepted[x].mimic->leader;
      }
      if (!chain_values.count(x)) chain_values[x] = {x, 1.0, joints[x]->initial};
      for (auto it = pending.rbegin(); it != pending.rend(); ++it) {
        const ChainValue leader = chain_values[accepted[*it].mimic->leader];
        const Mimic& mm = *accepted[*it].mimic;
        chain_values[*it] = {leader.root, leader.factor / std::abs(mm.multiplier), mm.multiplier * leader.initial + mm.offset};
      }
      return chain_values[j];
    };
    auto root = [&](const std::string& j) { return chainValue(j).root; };
    auto factor = [&](const std::string& j) { return chainValue(j).factor; };
    auto initial = [&](const std::string& j) { return chainValue(j).initial; };
    std::map<std::string, double> scale;  // root joint → R
    for (const auto& [follower, c] : accepted) {
      const double R = c.distance / (2.0 * (factor(c.mimic->leader) + factor(follower)));
      auto [it, fresh] = scale.try_emplace(root(follower), R);
      if (!fresh) it->second = std::min(it->second, R);
    }
    auto pulley = [&](const std::string& joint) {
      Link& link = *links[joints_[joint].child];
      GearSpec g;
      g.pitch_radius = scale[root(joint)] * factor(joint);
      link.gear = g;  // its axis: the revolute joint whose child it is
    };
    for (const auto& [follower, c] : accepted) {
      pulley(follower);
      pulley(c.mimic->leader);
      Joint& f = *joints[follower];
      f.actuation = Actuation::Transmission;  // follows the belt at the low level
      f.initial = initial(follower);
      Mesh mesh;
      mesh.name = follower + "_mimic";
      mesh.type = MeshType::Belt;
      mesh.a = joints_[c.mimic->leader].child;  // side a (±1): the leader
      mesh.b = joints_[follower].child;         // side b (±r): the follower
      mesh.crossed = c.crossed;
      mesh.center_distance = c.distance;
      mesh.mark = mark(c.mimic->e);
      top.meshes.push_back(mesh);
    }
    std::sort(top.meshes.begin(), top.meshes.end(), [](const Mesh& x, const Mesh& y) { return x.mark.line < y.mark.line; });
    top.level = Level::Low;  // a mesh is a transmission element: present at the low level
  }

  static std::string formatShort(double x) {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s.precision(6);
    s << x;
    return s.str();
  }

  std::string file_;
  const UrdfImportOptions& options_;
  std::vector<Diagnostic> errors_, warnings_;
  std::map<std::string, int> link_line_;
  std::map<std::string, JointInfo> joints_;
  std::vector<std::string> joint_order_;
  std::vector<std::pair<std::string, Port>> pending_ports_;
  std::vector<Mimic> mimics_;
 public:
  UrdfImportNotes notes_;  ///< what was chosen, and why
};

}  // namespace

Scene importUrdf(const std::string& path, const UrdfImportOptions& options, UrdfImportNotes* notes) {
  UrdfReader reader(path, options);
  Scene scene = reader.read();
  if (notes) *notes = reader.notes_;
  return scene;
}

}  // namespace rs
