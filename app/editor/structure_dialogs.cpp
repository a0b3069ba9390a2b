// The dialogs of the tree's structural editing (see structure_actions.hpp): each drawn with
// its fields, and on OK the scene edit it makes, applied through Document::edit (refused with
// the reason shown in the dialog).
#include "app/editor/structure_actions.hpp"

#include "app/editor/structure_dialog_state.hpp"
#include "engine/format/model.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace rs::app::editor {

namespace fs = std::filesystem;

using namespace structure;

namespace {

/// Widget-name word of each dialog.
const char* dialogWord(int kind) {
  switch (kind) {
    case kGroup: return "Group";
    case kRename: return "Rename";
    case kDelete: return "Delete";
    case kSaveModule: return "SaveModule";
    case kInsertModule: return "Insert";
    case kAddLink: return "AddLink";
    case kAddPort: return "AddPort";
    case kAddJoint: return "AddJoint";
    case kAddGear: return "AddGear";
    case kAddMotor: return "AddMotor";
    case kAddMesh: return "AddMesh";
    case kAddSpring: return "AddSpring";
    default: return "";
  }
}

/// A text field over a std::string; returns true when edited.
bool textField(const char* label, std::string& value, float width = -1) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, "%s", value.c_str());
  ImGui::SetNextItemWidth(width);
  const bool changed = ImGui::InputText(label, buf, sizeof buf);
  if (changed) value = buf;
  return changed;
}

constexpr JointType kJointTypes[] = {JointType::Revolute, JointType::Prismatic, JointType::Fixed, JointType::Screw,
                                     JointType::Spherical, JointType::Universal};
constexpr MeshType kMeshTypes[] = {MeshType::Spur, MeshType::Internal, MeshType::Bevel, MeshType::Rack, MeshType::Belt,
                                   MeshType::Chain};

/// Throws std::invalid_argument with flatten's (or compile's) first reason when the scene does
/// not compile; used after an edit of a scene that compiled before.
void requireCompiles(const Scene& s) {
  try {
    (void)compile(flatten(s));
  } catch (const SceneError& e) {
    throw std::invalid_argument(e.diagnostics().empty() ? std::string(e.what()) : e.diagnostics().front().message);
  }
}

/// The link's element in module m, or null.
Link* linkIn(Scene& s, const std::string& module, const std::string& name) {
  if (Module* m = findModule(s, module))
    for (Link& l : m->links)
      if (l.name == name) return &l;
  throw std::invalid_argument("link '" + name + "' is gone");
}

}  // namespace

void StructureActions::dialogs() {
  DialogState& d = *dialog_;
  if (d.kind == kNone) return;
  const std::string word = dialogWord(d.kind);
  const std::string base = "Dialog/" + word + "/";
  const char* titles[] = {"", "Group into module", "Rename", "Delete", "Save module to file", "Insert module from file",
                          "Add link", "Add port", "Add joint", "Add gear to link", "Add motor to link",
                          "Add gear mesh", "Add spring/damper"};
  const std::string title = std::string(titles[d.kind]) + "###structure";
  if (d.opening) {
    ImGui::OpenPopup(title.c_str());
    d.opening = false;
  }
  ImGui::SetNextWindowSize(ImVec2(460, 0));
  if (!ImGui::BeginPopupModal(title.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    d.kind = kNone;
    return;
  }
  record_("Dialog/" + word, titles[d.kind]);
  const ElementRef& e = d.element;
  const std::string own = ownPath(e);
  bool ok = false;
  auto field = [&](const char* label, std::string& value, const std::string& name) {
    ImGui::TextUnformatted(label);
    if (ImGui::IsWindowAppearing() && name == "name") ImGui::SetKeyboardFocusHere();
    textField(("##" + name).c_str(), value);
    record_(base + name, value);
  };
  auto number = [&](const char* label, double& value, const std::string& name) {
    ImGui::SetNextItemWidth(120);
    ImGui::InputDouble(label, &value, 0, 0, "%.6g");
    record_(base + name, std::to_string(value));
  };

  switch (d.kind) {
    case kGroup: {
      std::string what;
      for (const auto* v : {&d.group.links, &d.group.joints, &d.group.meshes, &d.group.springs, &d.group.modules})
        for (const std::string& n : *v) what += (what.empty() ? "" : ", ") + n;
      ImGui::TextWrapped("Group %s of module '%s' into a new module.", what.c_str(),
                         d.parent.empty() ? doc_.scene()->top.name.c_str() : d.parent.c_str());
      field("module name", d.name, "name");
      ImGui::TextUnformatted("gateways (the ports the outside may connect to):");
      if (d.ports.empty()) ImGui::TextDisabled("(no ports)");
      for (auto& [port, chosen] : d.ports) {
        ImGui::Checkbox(port.c_str(), &chosen);
        record_(base + "gateway/" + port, chosen ? "on" : "off");
        if (chosen) {
          std::string gw = port;
          std::replace(gw.begin(), gw.end(), '.', '_');
          ImGui::SameLine();
          ImGui::TextDisabled("→ %s.%s", d.name.c_str(), gw.c_str());
        }
      }
      break;
    }
    case kRename:
      ImGui::TextWrapped("Rename %s; every reference to it is updated.", describe(e).c_str());
      field("new name", d.name, "name");
      break;
    case kDelete: {
      ImGui::TextWrapped("Delete %s?", describe(e).c_str());
      std::string list;
      for (const ElementRef& dep : d.dependents) list += (list.empty() ? "" : ", ") + describe(dep);
      if (d.dependents.empty()) {
        ImGui::TextDisabled("nothing depends on it");
      } else {
        ImGui::TextWrapped("These depend on it and are deleted with it:");
        for (std::size_t i = 0; i < d.dependents.size(); ++i) {
          ImGui::BulletText("%s", describe(d.dependents[i]).c_str());
          record_(base + "dependent/" + std::to_string(i), describe(d.dependents[i]));
        }
      }
      record_(base + "dependents", list);
      break;
    }
    case kSaveModule:
      ImGui::TextWrapped("Module '%s' goes into its own file (relative to the file that includes it); File › Save "
                         "writes it.", own.c_str());
      field("file", d.file, "file");
      break;
    case kInsertModule:
      ImGui::TextWrapped("Include a module file in module '%s'.", own.empty() ? doc_.scene()->top.name.c_str() : own.c_str());
      field("file", d.file, "file");
      field("name (empty: the file's)", d.name, "name");
      break;
    case kAddLink: {
      field("link name", d.name, "name");
      const char* shapes[] = {"box", "cylinder", "mesh file"};
      ImGui::SetNextItemWidth(160);
      ImGui::Combo("shape", &d.shape, shapes, 3);
      record_(base + "shape", shapes[d.shape]);
      number("mass [kg]", d.mass, "mass");
      if (d.shape == 0) {
        number("x [m]", d.size[0], "x");
        number("y [m]", d.size[1], "y");
        number("z [m]", d.size[2], "z");
      } else if (d.shape == 1) {
        number("radius [m]", d.size[0], "radius");
        number("length [m]", d.size[1], "length");
      } else {
        field("mesh file (relative to the module's file)", d.file, "mesh");
        number("x [m] (inertia box)", d.size[0], "x");
        number("y [m]", d.size[1], "y");
        number("z [m]", d.size[2], "z");
      }
      break;
    }
    case kAddPort:
      ImGui::TextWrapped("Add a port to link '%s'.", joinPath(e.module, e.name).c_str());
      field("port name", d.name, "name");
      number("x [m]", d.xyz[0], "x");
      number("y [m]", d.xyz[1], "y");
      number("z [m]", d.xyz[2], "z");
      break;
    case kAddJoint: {
      field("joint name", d.name, "name");
      const char* types[] = {"revolute", "prismatic", "fixed", "screw", "spherical", "universal"};
      ImGui::SetNextItemWidth(160);
      ImGui::Combo("type", &d.joint_type, types, 6);
      record_(base + "type", types[d.joint_type]);
      field("parent port (link, link.port or module.gateway)", d.parent_port, "parent");
      field("child (link, link.port or module.gateway)", d.child, "child");
      number("axis x", d.xyz[0], "axis_x");
      number("axis y", d.xyz[1], "axis_y");
      number("axis z", d.xyz[2], "axis_z");
      break;
    }
    case kAddGear: {
      ImGui::TextWrapped("Make link '%s' a gear body (pitch radius = module · teeth / 2).", joinPath(e.module, e.name).c_str());
      ImGui::SetNextItemWidth(120);
      ImGui::InputInt("teeth", &d.teeth, 0, 0);
      record_(base + "teeth", std::to_string(d.teeth));
      number("module [m]", d.gear_module, "module");
      number("axis x", d.xyz[0], "axis_x");
      number("axis y", d.xyz[1], "axis_y");
      number("axis z", d.xyz[2], "axis_z");
      ImGui::TextDisabled("axis 0, 0, 0: the axis of the revolute joint that carries it");
      break;
    }
    case kAddMotor: {
      ImGui::TextWrapped("Make link '%s' a motor rotor.", joinPath(e.module, e.name).c_str());
      number("rotor inertia [kg·m²]", d.rotor_inertia, "rotor_inertia");
      const Module* m = findModule(*doc_.scene(), e.module);
      const Joint* j = nullptr;
      if (m)
        for (const Joint& x : m->joints)
          if (x.name == d.motor_joint) j = &x;
      if (!j) {
        ImGui::TextWrapped("No joint turns this link: a rotor must be turned by a revolute joint with actuation motor.");
      } else if (j->type != JointType::Revolute) {
        ImGui::TextWrapped("Joint '%s' turning it is %s: a rotor needs a revolute joint.", j->name.c_str(), toString(j->type));
      } else if (j->actuation != Actuation::Motor) {
        ImGui::Checkbox(("set joint '" + j->name + "' to actuation motor").c_str(), &d.set_motor_actuation);
        record_(base + "set_actuation", d.set_motor_actuation ? "on" : "off");
      } else {
        ImGui::TextDisabled("turned by joint '%s' (actuation motor)", j->name.c_str());
      }
      record_(base + "joint", d.motor_joint);
      break;
    }
    case kAddMesh: {
      field("mesh name", d.name, "name");
      const char* types[] = {"spur", "internal", "bevel", "rack", "belt", "chain"};
      ImGui::SetNextItemWidth(160);
      ImGui::Combo("type", &d.mesh_type, types, 6);
      record_(base + "type", types[d.mesh_type]);
      field("gear a (link or module.gateway)", d.parent_port, "a");
      field("gear b", d.child, "b");
      break;
    }
    case kAddSpring: {
      field("spring name", d.name, "name");
      const char* types[] = {"linear (between two ports)", "torsional (on a joint)"};
      ImGui::SetNextItemWidth(220);
      ImGui::Combo("type", &d.spring_type, types, 2);
      record_(base + "type", d.spring_type == 0 ? "linear" : "torsional");
      if (d.spring_type == 0) {
        field("end a (link or link.port)", d.parent_port, "a");
        field("end b", d.child, "b");
      } else {
        field("joint", d.file, "joint");
      }
      number(d.spring_type == 0 ? "stiffness [N/m]" : "stiffness [N·m/rad]", d.stiffness, "stiffness");
      number(d.spring_type == 0 ? "damping [N·s/m]" : "damping [N·m·s/rad]", d.damping, "damping");
      number(d.spring_type == 0 ? "rest length [m]" : "rest angle [rad]", d.rest, "rest");
      number(d.spring_type == 0 ? "preload [N]" : "preload [N·m]", d.preload, "preload");
      break;
    }
    default: break;
  }
  if (!d.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.80f, 0.10f, 0.08f, 1));
    ImGui::TextWrapped("%s", d.error.c_str());
    ImGui::PopStyleColor();
    record_(base + "error", d.error);
  }
  const char* ok_label = d.kind == kDelete && !d.dependents.empty() ? "Delete with dependents" : "OK";
  ok = ImGui::Button(ok_label);
  record_(base + "OK", ok_label);
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel");
  record_(base + "Cancel", "Cancel");
  if (cancel) {
    d.kind = kNone;
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  if (ok) {
    bool done = false;
    switch (d.kind) {
      case kGroup: {
        std::vector<GatewaySpec> gateways;
        for (const auto& [port, chosen] : d.ports) {
          if (!chosen) continue;
          std::string name = port;
          std::replace(name.begin(), name.end(), '.', '_');
          gateways.push_back({name, port});
        }
        const std::string parent = d.parent, name = d.name;
        const GroupSelection group = d.group;
        done = apply("group into module '" + joinPath(parent, name) + "'", [=](Scene& s) {
          return groupIntoModule(s, parent, group, name, gateways);
        });
        break;
      }
      case kRename: {
        const std::string name = d.name;
        done = apply("rename " + describe(e) + " to '" + name + "'", [e, name](Scene& s) { return rename(s, e, name); });
        break;
      }
      case kDelete:
        if (d.dependents.empty())
          done = apply("delete " + describe(e), [e](Scene& s) {
            removeElement(s, e);
            return EditNotes{};
          });
        else
          done = apply("delete " + describe(e) + " and " + std::to_string(d.dependents.size()) + " dependent(s)",
                       [e](Scene& s) {
                         removeWithDependents(s, e);
                         return EditNotes{};
                       });
        break;
      case kSaveModule: {
        const std::string file = d.file;
        done = apply("move module '" + own + "' to its own file", [own, file](Scene& s) {
          return saveModuleToFile(s, own, file);
        });
        break;
      }
      case kInsertModule: {
        const std::string file = d.file, name = d.name;
        done = apply("insert module from '" + file + "'", [own, file, name](Scene& s) {
          return insertModuleFromFile(s, own, file, name);
        });
        break;
      }
      case kAddLink: {
        Link link;
        link.name = d.name;
        if (!(d.mass > 0) || !std::isfinite(d.mass)) {
          d.error = "mass must be positive";
          break;
        }
        link.has_inertia = true;
        link.inertia = d.shape == 1 ? cylinderInertia(d.mass, d.size[0], d.size[1])
                                    : boxInertia(d.mass, Vec3(d.size[0], d.size[1], d.size[2]));
        if (const std::string problem = inertiaProblem(link.inertia); !problem.empty()) {
          d.error = problem;
          break;
        }
        if (d.shape == 2) {
          const Scene* s = doc_.scene();
          const Module* m = s ? findModule(*s, own) : nullptr;
          const fs::path dir = m && !m->source_path.empty() ? fs::path(m->source_path).parent_path()
                                                             : fs::path(doc_.path()).parent_path();
          MeshRef mesh;
          mesh.file = d.file;
          mesh.resolved = (dir / d.file).lexically_normal().string();
          std::error_code ec;
          if (d.file.empty() || !fs::is_regular_file(mesh.resolved, ec)) {
            d.error = "mesh file '" + d.file + "' not found (looked for '" + mesh.resolved + "')";
            break;
          }
          link.visuals = {mesh};  // its one visual, collided with too
        }
        done = apply("add link '" + joinPath(own, link.name) + "'", [own, link](Scene& s) {
          addLink(s, own, link);
          return EditNotes{"connect it with Add joint…"};
        });
        break;
      }
      case kAddPort: {
        Port port;
        port.name = d.name;
        port.pose = SE3::Translation(Vec3(d.xyz[0], d.xyz[1], d.xyz[2]));
        const std::string module = e.module, link = e.name;
        done = apply("add port '" + joinPath(module, link) + "." + port.name + "'", [module, link, port](Scene& s) {
          addPort(s, module, link, port);
          return EditNotes{};
        });
        break;
      }
      case kAddJoint: {
        Joint joint;
        joint.name = d.name;
        joint.type = kJointTypes[d.joint_type];
        joint.parent = d.parent_port;
        joint.child = d.child;
        joint.axis = Vec3(d.xyz[0], d.xyz[1], d.xyz[2]);
        const std::string module = e.kind == ElementKind::Module ? own : e.module;
        done = apply("add joint '" + joinPath(module, joint.name) + "'", [module, joint](Scene& s) {
          addJoint(s, module, joint);
          return EditNotes{};
        });
        break;
      }
      case kAddGear: {
        if (d.teeth <= 0 || !(d.gear_module > 0)) {
          d.error = "teeth and module must be positive";
          break;
        }
        GearSpec g;
        g.teeth = d.teeth;
        g.module = d.gear_module;
        const Vec3 axis(d.xyz[0], d.xyz[1], d.xyz[2]);
        if (!axis.allFinite()) {
          d.error = "the axis must be finite";
          break;
        }
        if (axis.norm() > 0) g.axis = axis.normalized();
        const std::string module = e.module, link = e.name;
        const bool check = doc_.compileErrors().empty();
        done = apply("make link '" + joinPath(module, link) + "' a gear of " + std::to_string(g.teeth) + " teeth",
                     [module, link, g, check](Scene& s) {
                       linkIn(s, module, link)->gear = g;
                       if (check) requireCompiles(s);
                       return EditNotes{};
                     });
        break;
      }
      case kAddMotor: {
        if (!(d.rotor_inertia >= 0) || !std::isfinite(d.rotor_inertia)) {
          d.error = "the rotor inertia must not be negative";
          break;
        }
        const std::string module = e.module, link = e.name, joint = d.motor_joint;
        const double inertia = d.rotor_inertia;
        const bool set_actuation = d.set_motor_actuation, check = doc_.compileErrors().empty();
        done = apply("make link '" + joinPath(module, link) + "' a motor rotor", [=](Scene& s) {
          linkIn(s, module, link)->motor = MotorSpec{inertia, std::nullopt};
          EditNotes notes;
          if (set_actuation && !joint.empty())
            for (Joint& j : findModule(s, module)->joints)
              if (j.name == joint && j.actuation != Actuation::Motor) {
                j.actuation = Actuation::Motor;
                notes.push_back("joint '" + joint + "' is now driven by the motor");
              }
          if (check) requireCompiles(s);
          return notes;
        });
        break;
      }
      case kAddMesh: {
        Mesh mesh;
        mesh.name = d.name;
        mesh.type = kMeshTypes[d.mesh_type];
        mesh.a = d.parent_port;
        mesh.b = d.child;
        const std::string module = own;
        const bool check = doc_.compileErrors().empty();
        done = apply("add gear mesh '" + joinPath(module, mesh.name) + "'", [module, mesh, check](Scene& s) {
          Module* m = findModule(s, module);
          if (!m) throw std::invalid_argument("module '" + module + "' is gone");
          if (mesh.name.empty()) throw std::invalid_argument("the mesh needs a name");
          for (const Mesh& x : m->meshes)
            if (x.name == mesh.name) throw std::invalid_argument("a gear mesh '" + mesh.name + "' exists already");
          m->meshes.push_back(mesh);
          if (check) requireCompiles(s);
          return EditNotes{};
        });
        break;
      }
      case kAddSpring: {
        Spring sp;
        sp.name = d.name;
        sp.type = d.spring_type == 0 ? SpringType::Linear : SpringType::Torsional;
        if (d.spring_type == 0) {
          sp.a = d.parent_port;
          sp.b = d.child;
        } else {
          sp.joint = d.file;
        }
        sp.stiffness = d.stiffness;
        sp.damping = d.damping;
        sp.rest = d.rest;
        sp.preload = d.preload;
        if (!(sp.stiffness >= 0) || !(sp.damping >= 0) || !std::isfinite(sp.stiffness + sp.damping + sp.rest + sp.preload)) {
          d.error = "stiffness and damping must not be negative (and every value finite)";
          break;
        }
        const std::string module = e.kind == ElementKind::Module ? own : e.module;
        const bool check = doc_.compileErrors().empty();
        done = apply("add spring '" + joinPath(module, sp.name) + "'", [module, sp, check](Scene& s) {
          Module* m = findModule(s, module);
          if (!m) throw std::invalid_argument("module '" + module + "' is gone");
          if (sp.name.empty()) throw std::invalid_argument("the spring needs a name");
          for (const Spring& x : m->springs)
            if (x.name == sp.name) throw std::invalid_argument("a spring '" + sp.name + "' exists already");
          m->springs.push_back(sp);
          if (check) requireCompiles(s);
          return EditNotes{};
        });
        break;
      }
      default: break;
    }
    if (done) {
      d.kind = kNone;
      ImGui::CloseCurrentPopup();
    }
  }
  ImGui::EndPopup();
}

}  // namespace rs::app::editor
