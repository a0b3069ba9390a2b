// flatten() (graph.hpp), its transmission elements: the gear bodies (the axis and centre of each
// gear or rack, from the joint that carries it when not written), the gear meshes (both bodies
// resolved, of the kind the mesh needs, efficiencies) and the springs (ends resolved like joint
// ports, torsional ones on a joint of their module). Members of the Flattener (flatten_detail.hpp).
#include "engine/model/flatten_detail.hpp"

namespace rs::detail {

// ---- gear bodies: the axis from the joint that carries the gear, when not written
void Flattener::gearBodies() {
  for (size_t l = 0; l < graph_.links.size(); ++l) {
    FlatLink& link = graph_.links[l];
    const std::string who = "link '" + link.name + "'";
    if (link.motor) {
      // A rotor turns on a revolute joint driven as a motor.
      bool driven = false;
      for (const FlatJoint& j : graph_.joints)
        driven = driven || ((j.parent_link == static_cast<int>(l) || j.child_link == static_cast<int>(l)) &&
                            j.type == JointType::Revolute && j.actuation == Actuation::Motor);
      if (!driven)
        error(link.mark, "link " + link.name,
              who + " is a motor rotor but no revolute joint with actuation 'motor' turns it");
    }
    if (!link.gear) continue;
    const GearSpec& gs = *link.gear;
    const JointType kind = gs.rack ? JointType::Prismatic : JointType::Revolute;
    const char* kind_name = gs.rack ? "prismatic" : "revolute";
    Vec3 center = gs.center.value_or(Vec3::Zero());
    if (gs.axis) {
      link.gear_axis = *gs.axis;
      link.gear_center = center;
      continue;
    }
    // The carrying joint: the one of the right kind whose child is this link, else the only
    // one of that kind touching it. Its axis runs through the port's origin.
    std::vector<const FlatJoint*> as_child, touching;
    for (const FlatJoint& j : graph_.joints) {
      if (j.type != kind) continue;
      if (j.child_link == static_cast<int>(l)) as_child.push_back(&j);
      if (j.child_link == static_cast<int>(l) || j.parent_link == static_cast<int>(l)) touching.push_back(&j);
    }
    const FlatJoint* carrier = as_child.size() == 1 ? as_child[0] : touching.size() == 1 ? touching[0] : nullptr;
    if (!carrier) {
      std::string names;
      for (const FlatJoint* j : touching) names += (names.empty() ? "'" : ", '") + j->name + "'";
      error(link.mark, "link " + link.name,
            who + (gs.rack ? " is a rack" : " is a gear") + " without `axis`, and " +
                (touching.empty() ? std::string("no ") + kind_name + " joint carries it"
                                  : "several " + std::string(kind_name) + " joints could carry it (" + names + ")") +
                "; give gear.axis in the link frame");
      continue;
    }
    const bool child = carrier->child_link == static_cast<int>(l);
    const SE3& port = child ? carrier->child_port : carrier->parent_port;
    // At q = 0 the child port coincides with the parent port, and the axis (given in the
    // parent port frame) is invariant under the joint's own motion: in the link frame it is
    // R_port · axis through the port origin.
    link.gear_axis = port.R * carrier->axis;
    if (gs.rack) {
      link.gear_center = center;  // a rack's pitch line runs along its travel through `center`
    } else {
      const Vec3 o = port.p;
      link.gear_center = o + link.gear_axis * link.gear_axis.dot(center - o);  // `center` projected on the axis
    }
  }
}

// ---- meshes: both gear bodies resolved, of the kind the mesh needs
void Flattener::flattenMeshes(int s) {
  const Scope& sc = scopes_[s];
  std::set<std::string> names;
  for (const Mesh& mesh : sc.module->meshes) {
    const std::string full = sc.prefix + mesh.name;
    const std::string el = "mesh " + full;
    const std::string who = "mesh '" + full + "'";
    if (!validName(mesh.name)) {
      error(mesh.mark, el, "mesh name '" + mesh.name + "' in module '" + sc.display + "' must be non-empty without '.' or '/'");
      continue;
    }
    if (!names.insert(mesh.name).second) {
      error(mesh.mark, el, "duplicate mesh name '" + mesh.name + "' in module '" + sc.display + "'");
      continue;
    }
    const std::optional<Resolved> a = resolveRef(s, mesh.a, who, "gear a", mesh.mark, el);
    const std::optional<Resolved> b = resolveRef(s, mesh.b, who, "gear b", mesh.mark, el);
    if (!a || !b) continue;
    bool ok = true;
    for (const auto& [r, key] : {std::pair{&*a, "a"}, std::pair{&*b, "b"}}) {
      const FlatLink& l = graph_.links[r->link];
      if (!l.gear) {
        error(mesh.mark, el,
              who + " gear " + key + " '" + l.name + "' is not a gear body; give the link `gear: {teeth: Z, module: M}` "
              "or `gear: {pitch_radius: R}`");
        ok = false;
      }
    }
    if (!ok) continue;
    if (a->link == b->link) {
      error(mesh.mark, el, who + " meshes gear '" + graph_.links[a->link].name + "' with itself");
      continue;
    }
    const bool rack_a = graph_.links[a->link].gear->rack, rack_b = graph_.links[b->link].gear->rack;
    if (mesh.type == MeshType::Rack && rack_a == rack_b) {
      error(mesh.mark, el,
            who + " is a rack mesh: one of its bodies must be a rack (gear: {rack: true}) and the other a pinion");
      continue;
    }
    if (mesh.type != MeshType::Rack && (rack_a || rack_b)) {
      error(mesh.mark, el,
            who + " meshes the rack '" + graph_.links[rack_a ? a->link : b->link].name + "'; write type: rack");
      continue;
    }
    FlatMesh fm;
    fm.name = full;
    fm.module = s;
    fm.type = mesh.type;
    fm.a = a->link;
    fm.b = b->link;
    fm.crossed = mesh.crossed;
    fm.center_distance = mesh.center_distance;
    fm.efficiency = mesh.efficiency.value_or(1.0);
    fm.reverse_efficiency = mesh.reverse_efficiency.value_or(fm.efficiency);
    if (!(fm.efficiency > 0.0 && fm.efficiency <= 1.0 && fm.reverse_efficiency > 0.0 && fm.reverse_efficiency <= 1.0)) {
      error(mesh.mark, el, who + " efficiencies must lie in (0, 1]");
      continue;
    }
    fm.mark = mesh.mark;
    graph_.meshes.push_back(fm);
  }
}

// ---- springs: ends resolved like joint ports, torsional ones on a joint of the same module
void Flattener::flattenSprings(int s) {
  const Scope& sc = scopes_[s];
  std::set<std::string> names;
  for (const Spring& sp : sc.module->springs) {
    const std::string full = sc.prefix + sp.name;
    const std::string el = "spring " + full;
    const std::string who = "spring '" + full + "'";
    if (!validName(sp.name)) {
      error(sp.mark, el, "spring name '" + sp.name + "' in module '" + sc.display + "' must be non-empty without '.' or '/'");
      continue;
    }
    if (!names.insert(sp.name).second) {
      error(sp.mark, el, "duplicate spring name '" + sp.name + "' in module '" + sc.display + "'");
      continue;
    }
    FlatSpring fs;
    fs.name = full;
    fs.module = s;
    fs.type = sp.type;
    fs.stiffness = sp.stiffness;
    fs.damping = sp.damping;
    fs.rest = sp.rest;
    fs.preload = sp.preload;
    fs.table_length = sp.table_length;
    fs.table_force = sp.table_force;
    fs.mark = sp.mark;
    if (sp.type == SpringType::Torsional) {
      const std::string joint = sc.prefix + sp.joint;
      for (size_t j = 0; j < graph_.joints.size(); ++j)
        if (graph_.joints[j].name == joint) fs.joint = static_cast<int>(j);
      if (fs.joint < 0) {
        std::vector<std::string> local;
        for (const Joint& j : sc.module->joints) local.push_back(j.name);
        error(sp.mark, el, who + " names joint '" + sp.joint + "', which module '" + sc.display + "' does not have" +
                               hint(sp.joint, local));
        continue;
      }
      if (graph_.joints[fs.joint].type == JointType::Fixed) {
        error(sp.mark, el, who + " is on joint '" + joint + "', which is fixed");
        continue;
      }
    } else {
      const std::optional<Resolved> a = resolveRef(s, sp.a, who, "end a", sp.mark, el);
      const std::optional<Resolved> b = resolveRef(s, sp.b, who, "end b", sp.mark, el);
      if (!a || !b) continue;
      if (a->link == b->link) {
        error(sp.mark, el, who + " has both ends on link '" + graph_.links[a->link].name + "': it would do nothing");
        continue;
      }
      fs.link_a = a->link;
      fs.point_a = a->pose.p;
      fs.link_b = b->link;
      fs.point_b = b->pose.p;
    }
    graph_.springs.push_back(fs);
  }
}

}  // namespace rs::detail
