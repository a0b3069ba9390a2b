// Library modules: spherical and universal joints expanded into revolutes and massless links.
#include "engine/model/library_modules.hpp"

#include <string>

namespace rs {

bool isLibraryJoint(JointType type) { return type == JointType::Spherical || type == JointType::Universal; }

std::vector<Vec3> libraryJointAxes(JointType type) {
  switch (type) {
    case JointType::Spherical: return {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
    case JointType::Universal: return {Vec3::UnitX(), Vec3::UnitY()};
    default: return {};
  }
}

void expandLibraryJoint(const FlatJoint& joint, FlatGraph& graph) {
  const std::vector<Vec3> axes = libraryJointAxes(joint.type);
  static const char kAxisLetter[] = {'x', 'y', 'z'};
  int prev_link = joint.parent_link;
  SE3 prev_port = joint.parent_port;
  for (size_t k = 0; k < axes.size(); ++k) {
    FlatJoint r = joint;  // keeps module, role, host, limits, actuation, initial, mark
    r.type = JointType::Revolute;
    r.name = joint.name + "~" + kAxisLetter[k];
    r.axis = axes[k];
    r.pitch = 0.0;
    r.parent_link = prev_link;
    r.parent_port = prev_port;
    if (k + 1 < axes.size()) {
      // Massless link J~(k+1); its frame is the child frame of this revolute, so it
      // coincides with the parent port at q = 0 and the next axis is the port's next axis.
      FlatLink mid;
      mid.name = joint.name + "~" + std::to_string(k + 1);
      mid.module = joint.module;
      mid.role = joint.role;
      mid.host = joint.host;
      mid.has_inertia = false;
      mid.mark = joint.mark;
      graph.links.push_back(mid);
      r.child_link = static_cast<int>(graph.links.size()) - 1;
      r.child_port = SE3::Identity();
      prev_link = r.child_link;
      prev_port = SE3::Identity();
    } else {
      r.child_link = joint.child_link;
      r.child_port = joint.child_port;
    }
    graph.joints.push_back(r);
  }
}

}  // namespace rs
