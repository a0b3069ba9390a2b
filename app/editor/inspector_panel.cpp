// The editor's inspector (see inspector_panel.hpp).
#include "app/editor/inspector_panel.hpp"
#include "app/editor/imgui_helpers.hpp"

#include "app/cad_meshes.hpp"
#include "app/editor/scene_view.hpp"
#include "engine/model/mesh_inertia.hpp"
#include "engine/solve/loops.hpp"
#include "render/mesh_loader.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace rs::app::editor {

namespace {


/// "" when finite, else the reason.
std::string finiteProblem(double v) { return std::isfinite(v) ? std::string() : std::string("must be finite"); }
/// "" when finite and not negative, else the reason.
std::string nonNegativeProblem(double v) {
  return std::isfinite(v) && v >= 0 ? std::string() : "must not be negative (got " + formatNumber(v) + ")";
}
/// The scene's own path for a file written in module `path` (MeshRef::resolved).
std::string resolveInModule(const Scene& s, const std::string& module, const std::string& doc_path,
                            const std::string& file) {
  namespace fs = std::filesystem;
  const Module* m = findModule(s, module);
  const fs::path dir = m && !m->source_path.empty() ? fs::path(m->source_path).parent_path() : fs::path(doc_path).parent_path();
  return fs::path(file).is_absolute() ? file : (dir / file).lexically_normal().string();
}

}  // namespace

InspectorPanel::InspectorPanel(InspectorHost host)
    : host_(std::move(host)), fields_(host_.record, host_.status) {}

bool InspectorPanel::button(const char* label, const std::string& name) {
  const bool clicked = ImGui::Button(label);
  record(name, label);
  return clicked;
}

std::string InspectorPanel::readOnlyReason() const {
  const Selection& s = selection();
  if (s.kind == Selection::Kind::None || s.kind == Selection::Kind::Module) return "";
  const std::string element = prefixOf(s.module) + s.name + (s.kind == Selection::Kind::Port ? "." + s.port : std::string());
  return host_.structure.readOnlyReason(s.module, element);
}

/// Applies an edit only when the edited scene still flattens and compiles (when the scene
/// compiled before): otherwise nothing changes and the reason is given.
void InspectorPanel::applyChecked(const std::string& what, const std::function<void(Scene&)>& change) {
  if (const std::string why = readOnlyReason(); !why.empty()) {  // the fields are disabled: a safeguard
    fields_.refuse(why);
    return setStatus(why, true);
  }
  const bool compiled = host_.doc.compileErrors().empty();
  fields_.refuse(host_.apply_edit(what, [change, compiled](Scene& sc) {
    change(sc);
    if (!compiled) return;
    try {
      (void)compile(flatten(sc));
    } catch (const SceneError& e) {
      throw std::invalid_argument(e.diagnostics().empty() ? std::string(e.what()) : e.diagnostics().front().message);
    }
  }));
}

void InspectorPanel::draw(float x, float y, float w, float h) {
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::Begin("Inspector", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const Scene* s = host_.doc.scene();
  if (!s) {
    ImGui::TextDisabled("no scene open");
  } else if (selection().kind == Selection::Kind::None) {
    ImGui::TextDisabled("select an element in the tree or the viewport");
    record("Inspector/title", "");
  } else if (const Module* m = findModule(*s, selection().module)) {
    // Inside a module included from a file: read-only until opened (tree › right-click). The
    // fields are drawn disabled; a click on them says why, with the way to open the module.
    const std::string read_only = readOnlyReason();
    if (!read_only.empty()) {
      ImGui::PushTextWrapPos(0.0f);  // wrapped at the panel's edge
      ImGui::TextDisabled("%s", read_only.c_str());
      ImGui::PopTextWrapPos();
      record("Inspector/readonly", read_only);
    }
    ImGui::BeginGroup();
    ImGui::BeginDisabled(!read_only.empty());
    switch (selection().kind) {
      case Selection::Kind::Module: inspectModule(*s, *m); break;
      case Selection::Kind::Link:
      case Selection::Kind::Port:
        for (const Link& l : m->links)
          if (l.name == selection().name) inspectLink(*s, l);
        break;
      case Selection::Kind::Joint:
        for (const Joint& j : m->joints)
          if (j.name == selection().name) inspectJoint(j);
        break;
      case Selection::Kind::Mesh:
        for (const Mesh& me : m->meshes)
          if (me.name == selection().name) inspectMesh(me);
        break;
      case Selection::Kind::Spring:
        for (const Spring& sp : m->springs)
          if (sp.name == selection().name) inspectSpring(sp);
        break;
      case Selection::Kind::None: break;
    }
    ImGui::EndDisabled();
    ImGui::EndGroup();
    if (!read_only.empty() && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && ImGui::IsWindowHovered() &&
        ImGui::IsMouseHoveringRect(ImGui::GetItemRectMin(), ImGui::GetItemRectMax()))
      setStatus(read_only, true);  // an edit refused before it starts
  }
  ImGui::Spacing();
  if (ImGui::CollapsingHeader("Pose (joint sliders)", ImGuiTreeNodeFlags_DefaultOpen)) posePanel();
  ImGui::End();
}

void InspectorPanel::inspectModule(const Scene& s, const Module& m) {
  const std::string key = moduleKey(s, selection().module);
  ImGui::Text("module %s", key.c_str());
  record("Inspector/title", key);
  if (!m.file.empty()) ImGui::Text("file: %s", m.file.c_str());
  ImGui::Text("level: %s", m.level ? toString(*m.level) : (std::string("inherited, ") + toString(levelInForce(s, selection().module))).c_str());
  ImGui::Text("%zu links, %zu joints, %zu gear meshes, %zu sub-modules", m.links.size(), m.joints.size(),
              m.meshes.size(), m.modules.size());
  for (const Gateway& g : m.gateways) ImGui::BulletText("gateway %s → %s", g.name.c_str(), g.port.c_str());
}

void InspectorPanel::inspectLink(const Scene& s, const Link& link) {
  const std::string full = prefixOf(selection().module) + link.name;
  const std::string module = selection().module, name = link.name;
  auto editLink = [this, module, name](const std::string& what, std::function<void(Link&)> change) {
    applyChecked(what, [module, name, change](Scene& sc) {
      Module* m = findModule(sc, module);
      if (!m) throw std::runtime_error("module '" + module + "' is gone");
      for (Link& l : m->links)
        if (l.name == name) return change(l);
      throw std::runtime_error("link '" + name + "' is gone");
    });
  };
  if (selection().kind == Selection::Kind::Port)
    for (const Port& p : link.ports)
      if (p.name == selection().port) {
        inspectPort(link, p);
        ImGui::Separator();
      }
  ImGui::Text("link %s", full.c_str());
  if (selection().kind == Selection::Kind::Link) record("Inspector/title", full);
  fields_.comboField("role", "Inspector/role", {"main", "transmission"}, link.role == Role::Main ? 0 : 1, [&](int i) {
    editLink("set the role of " + full + " to " + (i == 0 ? "main" : "transmission"), [i](Link& l) {
      l.role = i == 0 ? Role::Main : Role::Transmission;
      if (l.role == Role::Main) l.host.clear();
    });
  });
  if (link.role == Role::Transmission)
    fields_.textEdit("host", "Inspector/host", link.host, "", [](const std::string&) { return std::string(); },
                     [&](const std::string& v) { editLink("set the host of " + full + " to '" + v + "'", [v](Link& l) { l.host = v; }); });
  ImGui::Separator();
  if (!link.has_inertia) {
    ImGui::TextDisabled("massless (kinematic-only) link");
    if (button("Give it mass", "Inspector/add_mass"))
      editLink("give " + full + " a mass", [](Link& l) {
        l.has_inertia = true;
        l.inertia.mass = 1.0;
        l.inertia.I_com = Mat3::Identity() * 1e-3;
      });
  } else {
    const RigidInertia in = link.inertia;
    const bool warn_only = link.inertia_check_warn;
    fields_.numberField("mass", "Inspector/mass", in.mass, "kg",
                        [](double v) {
                          if (!std::isfinite(v) || v <= 0)
                            return std::string("mass must be positive (got ") + formatNumber(v) + " kg)";
                          return std::string();
                        },
                        [&](double v) {
                          editLink("set the mass of " + full + " to " + formatNumber(v) + " kg",
                                   [v](Link& l) { l.inertia.mass = v; });
                        });
    const char* com_names[] = {"com x", "com y", "com z"};
    const char* com_ids[] = {"Inspector/com_x", "Inspector/com_y", "Inspector/com_z"};
    for (int i = 0; i < 3; ++i)
      fields_.numberField(com_names[i], com_ids[i], in.com[i], "m", finiteProblem, [&, i](double v) {
        editLink("set " + std::string(com_names[i]) + " of " + full + " to " + formatNumber(v) + " m",
                 [v, i](Link& l) { l.inertia.com[i] = v; });
      });
    const char* inertia_names[] = {"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"};
    const int rows[] = {0, 1, 2, 0, 0, 1}, cols[] = {0, 1, 2, 1, 2, 2};
    for (int k = 0; k < 6; ++k) {
      const int r = rows[k], c = cols[k];
      fields_.numberField(inertia_names[k], std::string("Inspector/") + inertia_names[k], in.I_com(r, c), "kg·m²",
                          [in, r, c, warn_only](double v) {
                            if (!std::isfinite(v)) return std::string("must be finite");
                            RigidInertia t = in;
                            t.I_com(r, c) = t.I_com(c, r) = v;
                            return warn_only ? std::string() : inertiaProblem(t);
                          },
                          [&, r, c, k](double v) {
                            editLink("set " + std::string(inertia_names[k]) + " of " + full + " to " + formatNumber(v),
                                     [v, r, c](Link& l) { l.inertia.I_com(r, c) = l.inertia.I_com(c, r) = v; });
                          });
    }
    fields_.checkField("unphysical inertia only warns (inertia_check: warn)", "Inspector/inertia_check", warn_only, [&](bool v) {
      editLink(std::string(v ? "let " : "stop letting ") + full + "'s inertia only warn",
               [v](Link& l) { l.inertia_check_warn = v; });
    });
  }
  // Shapes: the first visual's file, scale, offset (the others as written); inertia from it.
  ImGui::Separator();
  if (!link.visuals.empty()) {
    // "2 visuals, 0 collision shapes (collides with its visuals)": the fields edit the first visual.
    const std::string count = std::to_string(link.visuals.size()) + (link.visuals.size() == 1 ? " visual, " : " visuals, ") +
                              std::to_string(link.collisions.size()) + " collision shape(s)" +
                              (link.collisions.empty() ? " (collides with its visuals)" : "");
    ImGui::TextDisabled("%s", count.c_str());
    record("Inspector/mesh_count", count);
  }
  if (!link.visuals.empty() && link.visuals.front().kind != ShapeKind::File) {
    const MeshRef& first = link.visuals.front();
    ImGui::Text("visual 1: %s %.4g %.4g %.4g m", toString(first.kind), first.size.x(), first.size.y(), first.size.z());
  } else if (!link.visuals.empty()) {
    const MeshRef mesh = link.visuals.front();
    const std::string doc_path = host_.doc.path();
    fields_.textEdit("mesh file", "Inspector/mesh_file", mesh.file, "",
                     [&](const std::string& v) {
                       std::error_code ec;
                       const std::string r = resolveInModule(s, module, doc_path, v);
                       return !v.empty() && std::filesystem::is_regular_file(r, ec) ? std::string()
                                                                                     : "no file '" + v + "' (looked for " + r + ")";
                     },
                     [&](const std::string& v) {
                       const std::string r = resolveInModule(s, module, doc_path, v);
                       editLink("set the mesh of " + full + " to '" + v + "'", [v, r](Link& l) {
                         l.visuals.front().file = v;
                         l.visuals.front().resolved = r;
                       });
                     });
    fields_.vectorField("mesh scale", "Inspector/mesh_scale", mesh.scale, "",
                        [](const Vec3& v) { return v.cwiseAbs().minCoeff() > 0 ? std::string() : std::string("a scale must not be zero"); },
                        [&](const Vec3& v) { editLink("set the mesh scale of " + full, [v](Link& l) { l.visuals.front().scale = v; }); });
    fields_.vectorField("mesh xyz", "Inspector/mesh_xyz", mesh.offset.p, "m", [](const Vec3&) { return std::string(); },
                        [&](const Vec3& v) { editLink("move the mesh of " + full, [v](Link& l) { l.visuals.front().offset.p = v; }); });
    fields_.vectorField("mesh rpy", "Inspector/mesh_rpy", rpyFromRotation(mesh.offset.R) * (180.0 / kPi), "deg",
                        [](const Vec3&) { return std::string(); },
                        [&](const Vec3& v) {
                          editLink("turn the mesh of " + full,
                                   [v](Link& l) { l.visuals.front().offset.R = rotationFromRpy(v * (kPi / 180.0)); });
                        });
    meshInertiaTool(link, editLink);
  } else {
    ImGui::TextDisabled("no mesh (drawn as a procedural shape)");
  }
  // Gear and motor specs.
  if (link.gear) {
    ImGui::Separator();
    const GearSpec g = *link.gear;
    ImGui::Text("gear body: pitch radius %.4g m%s", g.radius(), g.rack ? " (rack)" : "");
    fields_.numberField("teeth", "Inspector/gear_teeth", g.teeth, "",
                        [](double v) { return v >= 0 && v == std::floor(v) ? std::string() : std::string("teeth must be a whole number ≥ 0"); },
                        [&](double v) { editLink("set the teeth of " + full, [v](Link& l) { l.gear->teeth = int(v); }); });
    fields_.numberField("gear module", "Inspector/gear_module", g.module, "m", nonNegativeProblem,
                        [&](double v) { editLink("set the gear module of " + full, [v](Link& l) { l.gear->module = v; }); });
    fields_.numberField("pitch radius", "Inspector/gear_pitch_radius", g.pitch_radius, "m", nonNegativeProblem,
                        [&](double v) { editLink("set the pitch radius of " + full, [v](Link& l) { l.gear->pitch_radius = v; }); });
    fields_.vectorField("gear axis", "Inspector/gear_axis", g.axis.value_or(Vec3::Zero()), "",
                        [](const Vec3&) { return std::string(); },
                        [&](const Vec3& v) {
                          editLink("set the gear axis of " + full, [v](Link& l) {
                            if (v.norm() > 0) l.gear->axis = v.normalized();
                            else l.gear->axis.reset();  // zero: the axis of its joint
                          });
                        });
    ImGui::TextDisabled("gear axis 0, 0, 0: the axis of the joint that carries it");
    if (button("Remove gear", "Inspector/remove_gear"))
      editLink("remove the gear of " + full, [](Link& l) { l.gear.reset(); });
  }
  if (link.motor) {
    ImGui::Separator();
    fields_.numberField("rotor inertia", "Inspector/rotor_inertia", link.motor->rotor_inertia, "kg·m²", nonNegativeProblem,
                        [&](double v) { editLink("set the rotor inertia of " + full, [v](Link& l) { l.motor->rotor_inertia = v; }); });
    if (button("Remove motor", "Inspector/remove_motor"))
      editLink("remove the motor of " + full, [](Link& l) { l.motor.reset(); });
  }
  ImGui::Separator();
  ImGui::Text("ports (%zu)", link.ports.size());
  for (const Port& p : link.ports) {
    const Vec3 t = p.pose.p;
    const bool sel = selection().kind == Selection::Kind::Port && selection().port == p.name;
    char text[256];
    std::snprintf(text, sizeof text, "%s  [%.4g, %.4g, %.4g] m", p.name.c_str(), t.x(), t.y(), t.z());
    if (ImGui::Selectable(text, sel)) {
      host_.select(Selection{Selection::Kind::Port, module, name, p.name});
      record("Inspector/ports/" + p.name, text);
      break;  // the selection changed: the link's fields are drawn again next frame
    }
    record("Inspector/ports/" + p.name, text);
  }
}

void InspectorPanel::meshInertiaTool(const Link& link,
                                     const std::function<void(const std::string&, std::function<void(Link&)>)>& editLink) {
  const std::string full = prefixOf(selection().module) + link.name;
  constexpr double kDefaultDensity = 1000.0;  // kg/m³ for a massless link
  if (button("Inertia from mesh", "Inspector/mesh_inertia")) {
    mesh_inertia_ = {};
    mesh_inertia_.link = full;
    mesh_inertia_.revision = host_.doc.revision();
    try {
      const MeshRef& first = link.visuals.front();  // the solid of the first visual
      // A CAD file (STEP, IGES): exact, from its B-rep; any other mesh: from its triangles.
      const bool cad = isCadFile(first.file);
      MeshVolumeProperties props;
      if (cad) {
        props = cadShapeVolumeProperties(first);
      } else {
        const std::shared_ptr<const render::Mesh> m = host_.view.meshes().get(first.resolved, render::NormalMode::Flat);
        std::vector<Vec3> vertices;
        vertices.reserve(m->positions.size());
        for (const render::Vec3f& p : m->positions)  // mesh → link frame: offset · scale
          vertices.push_back(first.offset.act(first.scale.cwiseProduct(Vec3(p.x, p.y, p.z))));
        std::vector<std::array<std::uint32_t, 3>> triangles(m->triangles());
        for (std::size_t t = 0; t < triangles.size(); ++t)
          triangles[t] = {m->indices[3 * t], m->indices[3 * t + 1], m->indices[3 * t + 2]};
        props = meshVolumeProperties(vertices, triangles);
      }
      mesh_inertia_.volume = props.volume;
      mesh_inertia_.inertia = link.has_inertia ? props.withMass(link.inertia.mass) : props.withDensity(kDefaultDensity);
      mesh_inertia_.density = mesh_inertia_.inertia->mass / props.volume;
      setStatus("inertia of " + full + (cad ? " from its CAD solid (exact, B-rep): " : " from its mesh: ") +
                formatNumber(mesh_inertia_.inertia->mass) + " kg, density " + formatNumber(mesh_inertia_.density) +
                " kg/m³ (not applied yet)");
    } catch (const std::exception& e) {
      mesh_inertia_.error = std::string("no inertia from the mesh: ") + e.what();
      setStatus(mesh_inertia_.error, true);
    }
  }
  if (mesh_inertia_.link != full || mesh_inertia_.revision != host_.doc.revision()) return;
  if (!mesh_inertia_.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.80f, 0.10f, 0.08f, 1));
    ImGui::TextWrapped("%s", mesh_inertia_.error.c_str());
    ImGui::PopStyleColor();
    record("Inspector/mesh_inertia/error", mesh_inertia_.error);
    return;
  }
  const RigidInertia& r = *mesh_inertia_.inertia;
  char text[512];
  std::snprintf(text, sizeof text,
                "volume %.4g m³, density %.4g kg/m³%s\nmass %.4g kg, com [%.4g, %.4g, %.4g] m\n"
                "Ixx %.4g Iyy %.4g Izz %.4g Ixy %.4g Ixz %.4g Iyz %.4g kg·m²",
                mesh_inertia_.volume, mesh_inertia_.density, link.has_inertia ? " (for the link's mass)" : " (default)",
                r.mass, r.com.x(), r.com.y(), r.com.z(), r.I_com(0, 0), r.I_com(1, 1), r.I_com(2, 2), r.I_com(0, 1),
                r.I_com(0, 2), r.I_com(1, 2));
  ImGui::TextWrapped("%s", text);
  record("Inspector/mesh_inertia/result", text);
  if (button("Apply mesh inertia", "Inspector/mesh_inertia/apply")) {
    const RigidInertia value = r;
    editLink("set the inertia of " + full + " from its mesh", [value](Link& l) {
      l.has_inertia = true;
      l.inertia = value;
    });
  }
}

void InspectorPanel::inspectPort(const Link& link, const Port& port) {
  const std::string full = prefixOf(selection().module) + link.name + "." + port.name;
  ImGui::Text("port %s", full.c_str());
  record("Inspector/title", full);
  ImGui::TextDisabled("rename: right-click the port in the tree");
  const std::string module = selection().module, lname = link.name, pname = port.name;
  auto editPort = [this, module, lname, pname](const std::string& what, std::function<void(Port&)> change) {
    applyChecked(what, [module, lname, pname, change](Scene& sc) {
      Module* m = findModule(sc, module);
      if (m)
        for (Link& l : m->links)
          if (l.name == lname)
            for (Port& p : l.ports)
              if (p.name == pname) return change(p);
      throw std::runtime_error("port '" + lname + "." + pname + "' is gone");
    });
  };
  fields_.vectorField("xyz", "Inspector/port_xyz", port.pose.p, "m", [](const Vec3&) { return std::string(); },
                      [&](const Vec3& v) { editPort("move port " + full + " to [" + formatVector(v) + "] m", [v](Port& p) { p.pose.p = v; }); });
  fields_.vectorField("rpy", "Inspector/port_rpy", rpyFromRotation(port.pose.R) * (180.0 / kPi), "deg",
                      [](const Vec3&) { return std::string(); },
                      [&](const Vec3& v) {
                        editPort("turn port " + full + " to rpy [" + formatVector(v) + "] deg",
                                 [v](Port& p) { p.pose.R = rotationFromRpy(v * (kPi / 180.0)); });
                      });
}

void InspectorPanel::inspectJoint(const Joint& joint) {
  const std::string full = prefixOf(selection().module) + joint.name;
  ImGui::Text("joint %s", full.c_str());
  record("Inspector/title", full);
  ImGui::Text("%s → %s", joint.parent.c_str(), joint.child.c_str());
  const std::string module = selection().module, name = joint.name;
  auto editJoint = [this, module, name](const std::string& what, std::function<void(Joint&)> change) {
    applyChecked(what, [module, name, change](Scene& sc) {
      Module* m = findModule(sc, module);
      if (!m) throw std::runtime_error("module '" + module + "' is gone");
      for (Joint& j : m->joints)
        if (j.name == name) return change(j);
      throw std::runtime_error("joint '" + name + "' is gone");
    });
  };
  const std::vector<std::string> types = {"revolute", "prismatic", "screw", "fixed", "spherical", "universal"};
  fields_.comboField("type", "Inspector/type", types, int(joint.type), [&](int i) {
    editJoint("make " + full + " " + types[std::size_t(i)], [i](Joint& j) { j.type = JointType(i); });
  });
  fields_.vectorField("axis", "Inspector/axis", joint.axis, "",
                      [](const Vec3& v) { return v.norm() > 1e-12 ? std::string() : std::string("the axis must not be zero"); },
                      [&](const Vec3& v) {
                        const Vec3 u = v.normalized();
                        editJoint("set the axis of " + full + " to [" + formatVector(u) + "]", [u](Joint& j) { j.axis = u; });
                      });
  if (joint.type == JointType::Screw)
    fields_.numberField("pitch", "Inspector/pitch", joint.pitch, "m/rad", finiteProblem,
                        [&](double v) { editJoint("set the pitch of " + full, [v](Joint& j) { j.pitch = v; }); });
  fields_.comboField("role", "Inspector/joint_role", {"main", "transmission"}, joint.role == Role::Main ? 0 : 1, [&](int i) {
    editJoint("set the role of " + full + " to " + (i == 0 ? "main" : "transmission"), [i](Joint& j) {
      j.role = i == 0 ? Role::Main : Role::Transmission;
      if (j.role == Role::Main) j.host.clear();
    });
  });
  if (joint.role == Role::Transmission)
    fields_.textEdit("host", "Inspector/joint_host", joint.host, "", [](const std::string&) { return std::string(); },
                     [&](const std::string& v) { editJoint("set the host of " + full + " to '" + v + "'", [v](Joint& j) { j.host = v; }); });
  const std::vector<std::string> actuations = {"default", "direct", "transmission", "motor", "passive"};
  fields_.comboField("actuation", "Inspector/actuation", actuations, joint.actuation ? int(*joint.actuation) + 1 : 0, [&](int i) {
    editJoint("set the actuation of " + full + " to " + actuations[std::size_t(i)], [i](Joint& j) {
      if (i == 0) j.actuation.reset();
      else j.actuation = Actuation(i - 1);
    });
  });
  const bool angular = joint.type == JointType::Revolute || joint.type == JointType::Screw;
  const double scale = angular ? 180.0 / kPi : 1.0;
  const std::string unit = angular ? "deg" : "m";
  fields_.numberField("initial", "Inspector/initial", joint.initial * scale, unit, finiteProblem,
                      [&](double v) { editJoint("set the initial value of " + full, [v, scale](Joint& j) { j.initial = v / scale; }); });
  const JointLimits lim = joint.limits;
  fields_.numberField("lower limit", "Inspector/lower", lim.lower * scale, unit,
                      [lim, scale](double v) {
                        return v / scale < lim.upper ? std::string() : "lower limit must be below the upper limit";
                      },
                      [&](double v) {
                        editJoint("set the lower limit of " + full, [v, scale](Joint& j) { j.limits.lower = v / scale; });
                      });
  fields_.numberField("upper limit", "Inspector/upper", lim.upper * scale, unit,
                      [lim, scale](double v) {
                        return v / scale > lim.lower ? std::string() : "upper limit must be above the lower limit";
                      },
                      [&](double v) {
                        editJoint("set the upper limit of " + full, [v, scale](Joint& j) { j.limits.upper = v / scale; });
                      });
  fields_.numberField("velocity limit", "Inspector/velocity", lim.velocity, angular ? "rad/s" : "m/s",
                      [](double v) { return v > 0 ? std::string() : "velocity limit must be positive"; },
                      [&](double v) { editJoint("set the velocity limit of " + full, [v](Joint& j) { j.limits.velocity = v; }); });
  fields_.numberField("effort limit", "Inspector/effort", lim.effort, angular ? "N·m" : "N",
                      [](double v) { return v > 0 ? std::string() : "effort limit must be positive"; },
                      [&](double v) { editJoint("set the effort limit of " + full, [v](Joint& j) { j.limits.effort = v; }); });
}

void InspectorPanel::inspectMesh(const Mesh& mesh) {
  const std::string full = prefixOf(selection().module) + mesh.name;
  ImGui::Text("gear mesh %s", full.c_str());
  record("Inspector/title", full);
  const std::string module = selection().module, name = mesh.name;
  auto editMesh = [this, module, name](const std::string& what, std::function<void(Mesh&)> change) {
    applyChecked(what, [module, name, change](Scene& sc) {
      Module* m = findModule(sc, module);
      if (m)
        for (Mesh& me : m->meshes)
          if (me.name == name) return change(me);
      throw std::runtime_error("gear mesh '" + name + "' is gone");
    });
  };
  const std::vector<std::string> types = {"spur", "internal", "bevel", "rack", "belt", "chain"};
  fields_.comboField("type", "Inspector/mesh_type", types, int(mesh.type), [&](int i) {
    editMesh("make " + full + " a " + types[std::size_t(i)] + " mesh", [i](Mesh& me) { me.type = MeshType(i); });
  });
  auto nonEmpty = [](const std::string& v) { return v.empty() ? std::string("name a gear body") : std::string(); };
  fields_.textEdit("gear a", "Inspector/a", mesh.a, "", nonEmpty,
                   [&](const std::string& v) { editMesh("mesh " + full + " from '" + v + "'", [v](Mesh& me) { me.a = v; }); });
  fields_.textEdit("gear b", "Inspector/b", mesh.b, "", nonEmpty,
                   [&](const std::string& v) { editMesh("mesh " + full + " to '" + v + "'", [v](Mesh& me) { me.b = v; }); });
  if (mesh.type == MeshType::Belt || mesh.type == MeshType::Chain) {
    fields_.checkField("crossed", "Inspector/crossed", mesh.crossed,
                       [&](bool v) { editMesh(std::string(v ? "cross " : "uncross ") + full, [v](Mesh& me) { me.crossed = v; }); });
    fields_.numberField("center distance", "Inspector/center_distance", mesh.center_distance, "m", nonNegativeProblem,
                        [&](double v) { editMesh("set the centre distance of " + full, [v](Mesh& me) { me.center_distance = v; }); });
  }
}

void InspectorPanel::inspectSpring(const Spring& spring) {
  const std::string full = prefixOf(selection().module) + spring.name;
  ImGui::Text("spring %s", full.c_str());
  record("Inspector/title", full);
  const std::string module = selection().module, name = spring.name;
  auto editSpring = [this, module, name](const std::string& what, std::function<void(Spring&)> change) {
    applyChecked(what, [module, name, change](Scene& sc) {
      Module* m = findModule(sc, module);
      if (m)
        for (Spring& sp : m->springs)
          if (sp.name == name) return change(sp);
      throw std::runtime_error("spring '" + name + "' is gone");
    });
  };
  const std::vector<std::string> types = {"linear", "gas", "torsional"};
  fields_.comboField("type", "Inspector/spring_type", types, int(spring.type), [&](int i) {
    editSpring("make " + full + " " + types[std::size_t(i)], [i](Spring& sp) { sp.type = SpringType(i); });
  });
  const bool torsional = spring.type == SpringType::Torsional;
  auto any = [](const std::string&) { return std::string(); };
  if (torsional) {
    fields_.textEdit("joint", "Inspector/spring_joint", spring.joint, "", any,
                     [&](const std::string& v) { editSpring("put " + full + " on joint '" + v + "'", [v](Spring& sp) { sp.joint = v; }); });
  } else {
    fields_.textEdit("end a", "Inspector/spring_a", spring.a, "", any,
                     [&](const std::string& v) { editSpring("attach " + full + " to '" + v + "'", [v](Spring& sp) { sp.a = v; }); });
    fields_.textEdit("end b", "Inspector/spring_b", spring.b, "", any,
                     [&](const std::string& v) { editSpring("attach " + full + " to '" + v + "'", [v](Spring& sp) { sp.b = v; }); });
  }
  if (spring.type != SpringType::Gas)
    fields_.numberField("stiffness", "Inspector/stiffness", spring.stiffness, torsional ? "N·m/rad" : "N/m", nonNegativeProblem,
                        [&](double v) { editSpring("set the stiffness of " + full, [v](Spring& sp) { sp.stiffness = v; }); });
  fields_.numberField("damping", "Inspector/damping", spring.damping, torsional ? "N·m·s/rad" : "N·s/m", nonNegativeProblem,
                      [&](double v) { editSpring("set the damping of " + full, [v](Spring& sp) { sp.damping = v; }); });
  if (spring.type != SpringType::Gas) {
    const double scale = torsional ? 180.0 / kPi : 1.0;
    fields_.numberField(torsional ? "rest angle" : "rest length", "Inspector/rest", spring.rest * scale, torsional ? "deg" : "m",
                        finiteProblem,
                        [&](double v) { editSpring("set the rest of " + full, [v, scale](Spring& sp) { sp.rest = v / scale; }); });
    fields_.numberField("preload", "Inspector/preload", spring.preload, torsional ? "N·m" : "N", finiteProblem,
                        [&](double v) { editSpring("set the preload of " + full, [v](Spring& sp) { sp.preload = v; }); });
  } else {
    ImGui::TextDisabled("force–stroke table (read-only here):");
    for (std::size_t i = 0; i < spring.table_length.size() && i < spring.table_force.size(); ++i)
      ImGui::BulletText("%.4g m: %.4g N", spring.table_length[i], spring.table_force[i]);
  }
}

void InspectorPanel::posePanel() {
  SceneView& view = host_.view;
  const std::shared_ptr<const CompiledScene>& shown = view.shown();
  VecX& q = view.q();
  if (!shown) {
    ImGui::TextDisabled("no compiled model");
    return;
  }
  const Model& model = shown->model;
  bool changed = false;
  for (int u : model.independent) {
    const bool angular = model.q_type[u] != JointType::Prismatic;
    const float scale = angular ? 180.0f / kPi : 1.0f;
    float lo = std::isfinite(model.q_lower[u]) ? float(model.q_lower[u]) : (angular ? -kPi : -1.0f);
    float hi = std::isfinite(model.q_upper[u]) ? float(model.q_upper[u]) : (angular ? kPi : 1.0f);
    float v = float(q[u]) * scale;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
    const std::string name = "Pose/" + model.q_name[u];
    if (ImGui::SliderFloat(model.q_name[u].c_str(), &v, lo * scale, hi * scale, angular ? "%.1f°" : "%.3f m")) {
      q[u] = v / scale;
      changed = true;
    }
    record(name, formatNumber(v));
  }
  if (ImGui::Button("Assembly pose")) {
    q = model.q_init;
    changed = true;
  }
  record("Pose/reset", "Assembly pose");
  if (changed) {
    if (model.nc > 0) {
      const LoopSolveResult r = solveLoops(model, *view.data(), q);
      if (!r.converged) setStatus("the loops do not close at this pose (residual " + formatNumber(r.residual) + ")", true);
    }
    view.markStale();
  }
}


}  // namespace rs::app::editor
