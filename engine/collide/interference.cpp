// Interference checking with FCL (see interference.hpp). FCL is included here only.
#include "engine/collide/interference.hpp"

#include "engine/solve/dynamics.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "engine/solve/motion.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/detail/traversal/collision_node.h>
#include <fcl/narrowphase/detail/traversal/distance/mesh_distance_traversal_node.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace rs {

std::string meshManifoldProblem(const TriangleMesh& mesh) {
  // Weld vertices by position (1 µm grid): files repeat a vertex per face.
  std::map<std::array<long long, 3>, int> welded;
  std::vector<int> id(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    const std::array<long long, 3> key{std::llround(v.x() * 1e6), std::llround(v.y() * 1e6), std::llround(v.z() * 1e6)};
    id[i] = welded.emplace(key, static_cast<int>(welded.size())).first->second;
  }
  // A closed 2-manifold has every edge in exactly two triangles.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = id[t[e]], b = id[t[(e + 1) % 3]];
      if (a != b) ++edges[{std::min(a, b), std::max(a, b)}];
    }
  long open = 0, shared = 0;
  for (const auto& [edge, count] : edges) {
    if (count == 1) ++open;
    if (count > 2) ++shared;
  }
  if (open == 0 && shared == 0) return "";
  std::string why;
  if (open > 0) why += std::to_string(open) + " open edge" + (open == 1 ? "" : "s");
  if (shared > 0) why += std::string(why.empty() ? "" : ", ") + std::to_string(shared) + " edge" + (shared == 1 ? "" : "s") +
                         " shared by more than two triangles";
  return why + ": not a closed 2-manifold";
}

namespace {

using Object = fcl::CollisionObjectd;

/// A collision object whose world box can be grown by a margin for the broad phase.
class MarginObject : public Object {
 public:
  using Object::Object;
  /// The world AABB of the shape at its current pose, grown by `grow` on every side.
  void computeGrownAABB(double grow) {
    computeAABB();
    aabb.min_ -= fcl::Vector3d::Constant(grow);
    aabb.max_ += fcl::Vector3d::Constant(grow);
  }
};

fcl::Transform3d toFcl(const SE3& T) {
  fcl::Transform3d X = fcl::Transform3d::Identity();
  X.linear() = T.R;
  X.translation() = T.p;
  return X;
}

/// Closest points of segments [p0, p1] and [q0, q1] (Ericson, Real-Time Collision Detection
/// 5.1.9): minimises |p(s) − q(t)| over s, t ∈ [0, 1].
std::pair<Vec3, Vec3> closestPointsOfSegments(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 1e-18 && e <= 1e-18) return {p0, q0};
  if (a <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-18) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) t = 0.0, s = std::clamp(-c / a, 0.0, 1.0);
      else if (t > 1.0) t = 1.0, s = std::clamp((b - c) / a, 0.0, 1.0);
    }
  }
  return {p0 + s * d1, q0 + t * d2};
}

/// A sphere or capsule as its core segment (ground frame) and radius; false for other shapes.
bool sweptSphere(const CollisionShape& shape, const SE3& pose, Vec3& a, Vec3& b, double& radius) {
  if (shape.kind == CollisionShape::Kind::Sphere) {
    a = b = pose.p;
    radius = shape.size.x();
    return true;
  }
  if (shape.kind != CollisionShape::Kind::Capsule) return false;
  const Vec3 half = pose.R.col(2) * (0.5 * shape.size.y());
  a = pose.p - half;
  b = pose.p + half;
  radius = shape.size.x();
  return true;
}

}  // namespace

struct InterferenceChecker::Impl {
  const Model& model;
  std::vector<std::vector<CollisionShape>> shapes;
  std::vector<std::unique_ptr<MarginObject>> objects;  ///< one per shape
  std::vector<int> object_link;                        ///< link of each object
  std::vector<SE3> object_offset;                      ///< T_link_shape of each object
  std::vector<CollisionShape> object_shape;            ///< the shape of each object
  std::vector<std::vector<int>> link_objects;          ///< objects of each link
  std::vector<ExcludedPair> excluded;
  std::vector<std::array<int, 2>> checked;
  std::set<std::pair<int, int>> excluded_set;
  std::vector<std::vector<int>> outboard;              ///< links in the subtree of each link (itself included)
  std::vector<std::vector<Vec3>> object_hull;          ///< points whose convex hull, grown by object_pad, holds each object's shape (shape frame)
  std::vector<std::vector<Vec3>> object_corners;       ///< at most 8 such points (a mesh's: the corners of its root OBB)
  std::vector<double> object_pad;                      ///< that growth of each object [m]

  explicit Impl(const Model& m) : model(m) {}

  /// The ground pose of object o as last placed.
  SE3 pose(int o) const {
    const fcl::Transform3d& X = objects[o]->getTransform();
    return SE3(X.linear(), X.translation());
  }

  /// Places every object at the link poses in `data`.
  void place(const Data& data) const {
    for (size_t o = 0; o < objects.size(); ++o) {
      objects[o]->setTransform(toFcl(data.link_pose[object_link[o]] * object_offset[o]));
      objects[o]->computeAABB();
    }
  }

  /// Minimum distance between links a and b over their shapes; fills `out`.
  PairClearance measure(int a, int b) const {
    PairClearance best;
    best.a = a;
    best.b = b;
    best.distance = std::numeric_limits<double>::infinity();
    for (int oa : link_objects[a])
      for (int ob : link_objects[b]) {
        fcl::CollisionRequestd creq(1, true);
        fcl::CollisionResultd cres;
        fcl::collide(objects[oa].get(), objects[ob].get(), creq, cres);
        if (cres.isCollision()) {
          const fcl::Contactd& c = cres.getContact(0);
          double depth = c.penetration_depth;
          Vec3 point = c.pos;
          // Spheres and capsules: FCL's EPA misjudges the depth of capsules whose axes cross
          // (0.16–0.65 m for two 5 cm capsules); for swept spheres it is exactly
          // r_a + r_b − |closest points of the core segments|, the contact between them.
          Vec3 a0, a1, b0, b1;
          double ra = 0.0, rb = 0.0;
          if (sweptSphere(object_shape[oa], pose(oa), a0, a1, ra) && sweptSphere(object_shape[ob], pose(ob), b0, b1, rb)) {
            const auto [pa, pb] = closestPointsOfSegments(a0, a1, b0, b1);
            depth = ra + rb - (pa - pb).norm();
            point = 0.5 * (pa + pb);
          }
          if (!best.colliding || depth > best.depth) {
            best.colliding = true;
            best.distance = 0.0;
            best.depth = depth;
            best.point_a = best.point_b = point;
          }
          continue;
        }
        if (best.colliding) continue;
        fcl::DistanceRequestd dreq(true);
        fcl::DistanceResultd dres;
        fcl::distance(objects[oa].get(), objects[ob].get(), dreq, dres);
        if (dres.min_distance < best.distance) {
          best.distance = std::max(0.0, dres.min_distance);
          best.point_a = dres.nearest_points[0];
          best.point_b = dres.nearest_points[1];
        }
      }
    return best;
  }

  /// Largest distance from `point` to the world boxes of the shapes of `links`.
  double reachFrom(const Vec3& point, const std::vector<int>& links) const {
    double r = 0.0;
    for (int k : links)
      for (int o : link_objects[k]) {
        const fcl::AABBd& box = objects[o]->getAABB();
        // The farthest corner of a box from a point: per axis the farther face.
        Vec3 far;
        for (int i = 0; i < 3; ++i)
          far[i] = std::max(std::abs(box.min_[i] - point[i]), std::abs(box.max_[i] - point[i]));
        r = std::max(r, far.norm());
      }
    return r;
  }

  /// Farthest distance of link k's shapes from the line through `point` along the unit vector
  /// `axis`, the link placed at T (the line in the same frame): |(p − point) − ((p − point)·axis)
  /// axis| is convex in p, so its largest value over a shape is at a point of the hull it is grown
  /// from, plus the growth. `exact`: every hull point (a mesh's vertices), else ≤ 8 per shape.
  double reachFromLine(int k, const SE3& T, const Vec3& point, const Vec3& axis, bool exact) const {
    double r = 0.0;
    for (int o : link_objects[k]) {
      const SE3 X = T * object_offset[o];
      for (const Vec3& h : exact ? object_hull[o] : object_corners[o]) {
        const Vec3 d = X.R * h + X.p - point;
        r = std::max(r, (d - d.dot(axis) * axis).norm() + object_pad[o]);
      }
    }
    return r;
  }

  /// A lower bound on the distance between links a and b (as last placed), from a BVH traversal
  /// allowed to stop early: it prunes a pair of bounding volumes c apart (c is a lower bound on
  /// the distance of what they hold) once c ≥ d − abs_err and c (1 + rel_err) ≥ d, d the
  /// nearest triangles found so far, so the true distance is ≥ max(d − abs_err, d / (1 + rel_err)).
  /// Far cheaper than the exact distance on meshes whose faces run parallel at a small gap (a
  /// shaft in its bore). Pairs with a primitive are measured exactly (less the GJK tolerance).
  /// ≤ 0 when they may touch.
  double lowerBound(int a, int b, double abs_err, double rel_err) const {
    constexpr double kSolverTolerance = 1e-6;  // [m] FCL's GJK distance tolerance (GJKSolver_libccd)
    double bound = std::numeric_limits<double>::infinity();
    for (int oa : link_objects[a])
      for (int ob : link_objects[b]) {
        fcl::DistanceRequestd request(false);
        fcl::DistanceResultd result;
        double d = 0.0;
        if (object_shape[oa].kind == CollisionShape::Kind::Mesh && object_shape[ob].kind == CollisionShape::Kind::Mesh) {
          // fcl::distance would ignore the tolerances for two meshes: FCL 0.7's traversal node
          // copies them from a default request when constructed and initialize() does not set
          // them (fcl/narrowphase/detail/traversal/distance/mesh_distance_traversal_node-inl.h),
          // so the node is set up here with them.
          using Bvh = fcl::BVHModel<fcl::OBBRSSd>;
          fcl::detail::MeshDistanceTraversalNodeOBBRSS<double> node;
          fcl::detail::initialize(node, static_cast<const Bvh&>(*objects[oa]->collisionGeometry()), objects[oa]->getTransform(),
                                  static_cast<const Bvh&>(*objects[ob]->collisionGeometry()), objects[ob]->getTransform(),
                                  request, result);
          node.abs_err = abs_err;
          node.rel_err = rel_err;
          fcl::detail::distance(&node);
          d = std::max(result.min_distance - abs_err, result.min_distance / (1.0 + rel_err));
        } else {
          fcl::distance(objects[oa].get(), objects[ob].get(), request, result);
          d = result.min_distance - kSolverTolerance;
        }
        bound = std::min(bound, d);
        if (bound <= 0.0) return bound;
      }
    return bound;
  }
};

InterferenceChecker::InterferenceChecker(const Model& model, const FlatGraph& graph,
                                         std::vector<std::vector<CollisionShape>> shapes,
                                         const std::vector<ExcludedPair>& designer_pairs)
    : impl_(std::make_unique<Impl>(model)) {
  Impl& m = *impl_;
  if (static_cast<int>(shapes.size()) != model.nlinks)
    throw std::invalid_argument("interference: shapes for " + std::to_string(shapes.size()) + " links, the model has " +
                                std::to_string(model.nlinks));
  m.shapes = std::move(shapes);
  m.link_objects.resize(model.nlinks);
  // BVH models are built once per mesh and shared by every shape that uses it.
  std::map<const TriangleMesh*, std::shared_ptr<fcl::CollisionGeometryd>> bvh;
  for (int k = 0; k < model.nlinks; ++k) {
    for (const CollisionShape& s : m.shapes[k]) {
      std::shared_ptr<fcl::CollisionGeometryd> g;
      const std::string where = "link '" + model.link_name[k] + "'";
      auto positive = [&](double v, const char* what) {
        if (!(v > 0.0)) throw std::invalid_argument(where + ": collision " + what + " must be positive, got " + std::to_string(v));
      };
      switch (s.kind) {
        case CollisionShape::Kind::Box:
          positive(s.size.minCoeff(), "box size");
          g = std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
          break;
        case CollisionShape::Kind::Sphere:
          positive(s.size.x(), "sphere radius");
          g = std::make_shared<fcl::Sphered>(s.size.x());
          break;
        case CollisionShape::Kind::Capsule:
          positive(s.size.x(), "capsule radius");
          g = std::make_shared<fcl::Capsuled>(s.size.x(), std::max(0.0, s.size.y()));
          break;
        case CollisionShape::Kind::Cylinder:
          positive(s.size.x(), "cylinder radius");
          positive(s.size.y(), "cylinder length");
          g = std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
          break;
        case CollisionShape::Kind::Mesh: {
          if (!s.mesh || s.mesh->triangles.empty())
            throw std::invalid_argument(where + ": collision mesh '" + (s.mesh ? s.mesh->name : std::string("?")) +
                                        "' has no triangles");
          auto& shared = bvh[s.mesh.get()];
          if (!shared) {
            auto model_bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            std::vector<fcl::Vector3d> points(s.mesh->vertices.begin(), s.mesh->vertices.end());
            std::vector<fcl::Triangle> tris;
            tris.reserve(s.mesh->triangles.size());
            for (const auto& t : s.mesh->triangles) tris.emplace_back(t[0], t[1], t[2]);
            model_bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(points.size()));
            model_bvh->addSubModel(points, tris);
            model_bvh->endModel();
            model_bvh->computeLocalAABB();
            shared = model_bvh;
          }
          g = shared;
          break;
        }
      }
      g->computeLocalAABB();
      m.link_objects[k].push_back(static_cast<int>(m.objects.size()));
      m.objects.push_back(std::make_unique<MarginObject>(g));
      m.object_link.push_back(k);
      m.object_offset.push_back(s.pose);
      m.object_shape.push_back(s);
      // The points whose convex hull (grown by the pad) holds the shape.
      std::vector<Vec3> hull;
      double pad = 0.0;
      switch (s.kind) {
        case CollisionShape::Kind::Box:
        case CollisionShape::Kind::Cylinder: {
          // A cylinder within its box: half extents (r, r, l/2).
          const Vec3 half = s.kind == CollisionShape::Kind::Box ? Vec3(0.5 * s.size)
                                                                : Vec3(s.size.x(), s.size.x(), 0.5 * s.size.y());
          for (int c = 0; c < 8; ++c)
            hull.push_back(Vec3(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(), c & 4 ? half.z() : -half.z()));
          break;
        }
        case CollisionShape::Kind::Sphere:
          hull.push_back(Vec3::Zero());
          pad = s.size.x();
          break;
        case CollisionShape::Kind::Capsule:
          hull.push_back(Vec3(0, 0, -0.5 * std::max(0.0, s.size.y())));
          hull.push_back(Vec3(0, 0, 0.5 * std::max(0.0, s.size.y())));
          pad = s.size.x();
          break;
        case CollisionShape::Kind::Mesh:
          hull = s.mesh->vertices;
          break;
      }
      std::vector<Vec3> corners = hull;
      if (s.kind == CollisionShape::Kind::Mesh) {
        // The root OBB of the mesh's BVH holds every vertex: its 8 corners, To ± Σ e_i a_i.
        const fcl::OBBd& box = static_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(*g).getBV(0).bv.obb;
        corners.clear();
        for (int c = 0; c < 8; ++c)
          corners.push_back(box.To + box.axis.col(0) * (c & 1 ? box.extent[0] : -box.extent[0]) +
                            box.axis.col(1) * (c & 2 ? box.extent[1] : -box.extent[1]) +
                            box.axis.col(2) * (c & 4 ? box.extent[2] : -box.extent[2]));
      }
      m.object_hull.push_back(std::move(hull));
      m.object_corners.push_back(std::move(corners));
      m.object_pad.push_back(pad);
    }
  }

  // Exclusions the model implies: joints, gear meshes; then the designer's.
  std::vector<int> compiled(graph.links.size(), -1);
  for (int k = 0; k < model.nlinks; ++k) compiled[model.link_flat[k]] = k;
  auto exclude = [&](int a, int b, const std::string& reason) {
    if (a < 0 || b < 0 || a == b) return;
    if (a > b) std::swap(a, b);
    if (m.excluded_set.insert({a, b}).second) m.excluded.push_back({a, b, reason});
  };
  for (const FlatJoint& j : graph.joints) exclude(compiled[j.parent_link], compiled[j.child_link], "joint " + j.name);
  for (const FlatMesh& gm : graph.meshes) exclude(compiled[gm.a], compiled[gm.b], "gear mesh " + gm.name);
  for (const FlatGraph::Contact& c : graph.allowed_contacts)
    exclude(compiled[c.link_a], compiled[c.link_b],
            "allowed contact (scene)" + (c.reason.empty() ? std::string() : ": " + c.reason));
  for (const ExcludedPair& p : designer_pairs) exclude(p.a, p.b, p.reason.empty() ? "designer" : p.reason);

  // Subtrees, for the speed bound of alongMotion.
  m.outboard.assign(model.nlinks, {});
  for (int k = model.nlinks - 1; k >= 0; --k) {
    m.outboard[k].push_back(k);
    const int p = model.link_parent[k];
    if (p >= 0) m.outboard[p].insert(m.outboard[p].end(), m.outboard[k].begin(), m.outboard[k].end());
  }

  // Pairs touching at the assembly configuration are modelled contact.
  Data data(model);
  VecX q = model.q_init;
  if (model.nc > 0) solveLoops(model, data, q);
  forwardKinematics(model, data, q);
  m.place(data);
  for (int a = 0; a < model.nlinks; ++a)
    for (int b = a + 1; b < model.nlinks; ++b) {
      if (m.link_objects[a].empty() || m.link_objects[b].empty() || m.excluded_set.count({a, b})) continue;
      if (m.measure(a, b).colliding)
        exclude(a, b, "touching at the assembly configuration");
      else
        m.checked.push_back({a, b});
    }
}

InterferenceChecker::~InterferenceChecker() = default;

const std::vector<ExcludedPair>& InterferenceChecker::excluded() const { return impl_->excluded; }

const std::vector<std::array<int, 2>>& InterferenceChecker::checked() const { return impl_->checked; }

std::vector<PairClearance> InterferenceChecker::atPose(const Data& data) const {
  impl_->place(data);
  std::vector<PairClearance> out;
  out.reserve(impl_->checked.size());
  for (const auto& [a, b] : impl_->checked) out.push_back(impl_->measure(a, b));
  return out;
}

bool InterferenceChecker::anyCollision(const Data& data) const {
  impl_->place(data);
  for (const auto& [a, b] : impl_->checked)
    for (int oa : impl_->link_objects[a])
      for (int ob : impl_->link_objects[b]) {
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        if (fcl::collide(impl_->objects[oa].get(), impl_->objects[ob].get(), request, result) > 0) return true;
      }
  return false;
}

double InterferenceChecker::pairDistance(const Data& data, int a, int b) const {
  for (int o : impl_->link_objects[a])
    impl_->objects[o]->setTransform(toFcl(data.link_pose[a] * impl_->object_offset[o]));
  for (int o : impl_->link_objects[b])
    impl_->objects[o]->setTransform(toFcl(data.link_pose[b] * impl_->object_offset[o]));
  return impl_->measure(a, b).distance;
}

namespace {

/// What the broad-phase callback needs: each object's user data points at its link index.
struct BroadPhaseVisit {
  const std::set<std::pair<int, int>>* excluded = nullptr;
  std::set<std::pair<int, int>> candidates;  ///< link pairs whose grown boxes overlap
};

bool collectCandidate(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* user) {
  auto* visit = static_cast<BroadPhaseVisit*>(user);
  int a = *static_cast<const int*>(o1->getUserData()), b = *static_cast<const int*>(o2->getUserData());
  if (a > b) std::swap(a, b);
  if (a != b && !visit->excluded->count({a, b})) visit->candidates.insert({a, b});
  return false;  // keep going: every overlapping pair
}

}  // namespace

MotionInterference InterferenceChecker::alongMotion(const Motion& motion, const MotionCheckOptions& options) const {
  if (options.margin < 0.0) throw std::invalid_argument("interference: the margin must not be negative, got " + std::to_string(options.margin));
  Impl& m = *impl_;
  const Model& model = m.model;
  MotionInterference result;
  result.step_distance = options.step_distance > 0.0 ? options.step_distance
                                                     : (options.margin > 0.0 ? 0.5 * options.margin : 0.002);
  // Pairs closer than this at a sample are reported: the margin, and at least half a step
  // (what a dip between two samples can hide).
  const double threshold = std::max(options.margin, 0.5 * result.step_distance);

  // The speed bound v = 2 Σ_j |q̇_j| (|w_j| ρ_j + |v_j|) at coarse samples; the fine step is
  // Δt = δ / (1.5 v_max): 1.5 covers the speed growing between the coarse samples.
  const int coarse_n = std::max(options.min_samples, 2);
  std::vector<double> coarse(coarse_n);
  for (int k = 0; k < coarse_n; ++k) coarse[k] = motion.start_time() + motion.duration() * k / (coarse_n - 1);
  const DynamicsRun coarse_run = inverseDynamicsAt(model, motion, coarse);
  Data data(model);
  double v_max = 0.0;
  for (int k = 0; k < coarse_n; ++k) {
    forwardKinematics(model, data, coarse_run.q_all[k]);
    m.place(data);
    double v = 0.0;
    for (int link = 1; link < model.nlinks; ++link) {
      const int i = model.link_q[link];
      if (i < 0) continue;
      const JointFrame& f = model.link_joint_frame[link];
      const Vec3 axis_point = data.link_pose[link].R * f.X.p + data.link_pose[link].p;
      const double rho = std::abs(f.w) > 0.0 ? m.reachFrom(axis_point, m.outboard[link]) : 0.0;
      v += std::abs(coarse_run.qd_all[k][i]) * (std::abs(f.w) * rho + std::abs(f.v));
    }
    v_max = std::max(v_max, 2.0 * v);
  }
  int n = coarse_n;
  if (v_max > 0.0)
    n = std::max(n, static_cast<int>(std::ceil(motion.duration() * 1.5 * v_max / result.step_distance)) + 1);
  std::vector<double> times(n);
  for (int k = 0; k < n; ++k) times[k] = motion.start_time() + motion.duration() * k / (n - 1);
  const DynamicsRun run = inverseDynamicsAt(model, motion, times);
  result.samples = n;
  const double dt = n > 1 ? motion.duration() / (n - 1) : 0.0;

  // Per checked pair, a bound on how fast its two links close on each other. In the frame of
  // their common ancestor (whose own motion carries both rigidly and leaves their distance as it
  // is) only the joints of the tree path between them move them: a point p of the link a path
  // joint j carries (b on b's side, a on a's) has the velocity Σ_path q̇_j (w_j u_j × (p − o_j) +
  // v_j u_j), so the distance closes no faster than v_ab = Σ_path |q̇_j| (|w_j| ρ_j + |v_j|), ρ_j
  // the reach of that link from joint j's axis line. ρ_j of a link's own joint is fixed in its
  // frame (every vertex); of a joint further in, it is taken at each sample from the corners of
  // the boxes holding the link's shapes. Over a step the two links close by at most
  // δ_ab = 1.5 Δt Σ_path max(|q̇_j|) max(|w_j| ρ_j + |v_j|) (the larger of the step's two ends;
  // 1.5 covers growth within it), and never more than the step distance δ. The two bodies of a
  // wrist close far slower than the tool moves; a shaft turning in its bore closes by the reach
  // of its own section; a pair whose joints stand still does not close at all.
  struct PathJoint {
    int link = -1;   ///< the link whose tree joint it is
    int moved = -1;  ///< a or b: the one of the pair it carries
    double own = -1; ///< ρ of `moved` when it is the joint's own link (fixed), else −1
  };
  std::vector<std::vector<PathJoint>> paths;
  std::vector<bool> on_a(model.nlinks);
  for (const auto& [a, b] : m.checked) {
    std::vector<PathJoint> path;
    std::fill(on_a.begin(), on_a.end(), false);
    for (int k = a; k > 0; k = model.link_parent[k]) on_a[k] = true;
    int common = b;
    for (; common > 0 && !on_a[common]; common = model.link_parent[common]) path.push_back({common, b});
    for (int k = a; k > 0 && k != common; k = model.link_parent[k]) path.push_back({k, a});
    std::erase_if(path, [&](const PathJoint& j) { return model.link_q[j.link] < 0; });  // fixed joints
    for (PathJoint& j : path) {
      const JointFrame& f = model.link_joint_frame[j.link];
      if (j.link == j.moved) j.own = f.w == 0.0 ? 0.0 : m.reachFromLine(j.moved, SE3(), f.X.p, f.X.R.col(2).normalized(), true);
    }
    paths.push_back(std::move(path));
  }
  // |w_j| ρ_j + |v_j| of each path joint of a pair, at sample lever_at[pr] and the one before
  // (kept only for the pairs being skipped).
  std::vector<std::vector<double>> lever(paths.size()), lever_before(paths.size());
  std::vector<int> lever_at(paths.size(), -1);
  std::vector<double> reach_now(static_cast<size_t>(model.nlinks) * model.nlinks);  // [joint link][moved link]
  std::vector<int> reach_at(reach_now.size(), -1);
  auto levers = [&](size_t pr, int k) {
    if (lever_at[pr] == k) return;
    std::swap(lever[pr], lever_before[pr]);
    lever[pr].resize(paths[pr].size());
    lever_at[pr] = k;
    for (size_t j = 0; j < paths[pr].size(); ++j) {
      const PathJoint& pj = paths[pr][j];
      const JointFrame& f = model.link_joint_frame[pj.link];
      double rho = pj.own;
      if (rho < 0.0 && f.w != 0.0) {
        const size_t key = static_cast<size_t>(pj.link) * model.nlinks + pj.moved;
        if (reach_at[key] != k) {
          const SE3& T = data.link_pose[pj.link];
          reach_now[key] = m.reachFromLine(pj.moved, data.link_pose[pj.moved], T.R * f.X.p + T.p,
                                           (T.R * f.X.R.col(2)).normalized(), false);
          reach_at[key] = k;
        }
        rho = reach_now[key];
      }
      lever[pr][j] = std::abs(f.w) * std::max(rho, 0.0) + std::abs(f.v);
    }
  };
  // δ_ab from sample k − 1 to k (the levers at both).
  auto closing = [&](size_t pr, int k) {
    levers(pr, k);
    double v = 0.0;
    for (size_t j = 0; j < paths[pr].size(); ++j) {
      const int i = model.link_q[paths[pr][j].link];
      v += std::max(std::abs(run.qd_all[k - 1][i]), std::abs(run.qd_all[k][i])) * std::max(lever[pr][j], lever_before[pr][j]);
    }
    return std::min(1.5 * v * dt, result.step_distance);
  };
  std::vector<int> pair_index(static_cast<size_t>(model.nlinks) * model.nlinks, -1);
  for (size_t pr = 0; pr < m.checked.size(); ++pr)
    pair_index[static_cast<size_t>(m.checked[pr][0]) * model.nlinks + m.checked[pr][1]] = static_cast<int>(pr);

  // Broad phase: FCL's dynamic AABB tree over every object, boxes grown by half the threshold.
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<fcl::CollisionObjectd*> raw;
  for (size_t o = 0; o < m.objects.size(); ++o) {
    m.objects[o]->setUserData(const_cast<int*>(&m.object_link[o]));
    raw.push_back(m.objects[o].get());
  }
  manager.registerObjects(raw);
  std::map<std::pair<int, int>, PairAlongMotion> seen;
  std::vector<std::pair<int, int>> order;
  // Conservative advancement per pair: after a lower bound d > threshold on its distance, the
  // pair's slack d − threshold shrinks by δ_ab at every sample, and while it is positive the pair
  // cannot be within the threshold and is not queried: the result is the same as measuring it at
  // every sample. The bound comes from a BVH traversal allowed an error of a quarter of the
  // pair's last slack (1/1.25 of the distance at its first query): it gives up a quarter of the
  // skip and prunes most of the traversal (on the HR120's pick 385 queries instead of 308 exact
  // ones, 10–15 % less time). Only a pair whose bound is within the threshold is measured
  // exactly (contact, depth, distance). FCL's distances at poses that differ carry rounding
  // (1e-15 m): a slack is trusted down to 1 nm.
  constexpr double kLengthTolerance = 1e-9;                 // [m]
  std::vector<double> slack(m.checked.size(), 0.0);        // > kLengthTolerance: skipped while it lasts
  std::vector<double> last_slack(m.checked.size(), -1.0);  // at its last query; −1: none yet
  std::vector<bool> past_limit(model.nq, false);
  BroadPhaseVisit visit;
  visit.excluded = &m.excluded_set;
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < model.nq; ++i) {
      const double qi = run.q_all[k][i];
      if (past_limit[i] || (qi >= model.q_lower[i] - 1e-9 && qi <= model.q_upper[i] + 1e-9)) continue;
      past_limit[i] = true;
      result.warnings.push_back("the motion takes joint '" + model.q_name[i] + "' to " + std::to_string(qi) +
                                ", outside its limits [" + std::to_string(model.q_lower[i]) + ", " +
                                std::to_string(model.q_upper[i]) + "], at t = " + std::to_string(times[k]) + " s");
    }
    forwardKinematics(model, data, run.q_all[k]);
    for (size_t pr = 0; pr < slack.size(); ++pr)
      if (slack[pr] > kLengthTolerance) slack[pr] -= closing(pr, k);
    for (size_t o = 0; o < m.objects.size(); ++o) {
      m.objects[o]->setTransform(toFcl(data.link_pose[m.object_link[o]] * m.object_offset[o]));
      m.objects[o]->computeGrownAABB(0.5 * threshold);
    }
    if (k == 0) manager.setup(); else manager.update();
    visit.candidates.clear();
    manager.collide(&visit, collectCandidate);
    // The narrow phase measures at the true (not grown) boxes.
    for (auto& o : m.objects) o->computeAABB();
    for (const auto& [a, b] : visit.candidates) {
      const int pr = pair_index[static_cast<size_t>(a) * model.nlinks + b];
      if (pr < 0) continue;  // not a checked pair
      if (slack[pr] > kLengthTolerance) {
        ++result.narrow_phase_skipped;
        continue;
      }
      ++result.narrow_phase_queries;
      double bound = 0.0;
      if (last_slack[pr] > 0.0) {
        bound = m.lowerBound(a, b, 0.25 * last_slack[pr], std::numeric_limits<double>::infinity());
      } else if (last_slack[pr] < 0.0) {
        bound = m.lowerBound(a, b, std::numeric_limits<double>::infinity(), 0.25);
      }
      if (bound > threshold) {
        slack[pr] = last_slack[pr] = bound - threshold;
        levers(pr, k);
        continue;
      }
      const PairClearance c = m.measure(a, b);
      slack[pr] = last_slack[pr] = std::max(0.0, c.distance - threshold);
      if (c.distance > threshold) {
        levers(pr, k);
        continue;
      }
      auto [it, fresh] = seen.try_emplace({a, b});
      PairAlongMotion& p = it->second;
      if (fresh) {
        p.a = a, p.b = b, p.first_time = times[k], p.min_distance = c.distance, p.min_time = times[k];
        order.push_back({a, b});
      }
      if (c.distance < p.min_distance || (c.colliding && c.depth > p.max_depth)) {
        if (c.distance < p.min_distance) p.min_distance = c.distance, p.min_time = times[k];
        if (c.colliding) p.max_depth = std::max(p.max_depth, c.depth);
      }
    }
  }
  for (const auto& key : order) result.pairs.push_back(seen[key]);
  return result;
}

}  // namespace rs
