// `rstation workspace` (see workspace_command.hpp).
#include "app/workspace_command.hpp"

#include "app/collision_shapes.hpp"
#include "app/render_commands.hpp"
#include "app/render_scene.hpp"
#include "app/scene_loading.hpp"
#include "app/text_format.hpp"
#include "engine/collide/interference.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/kinematics.hpp"
#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/mesh_loader.hpp"
#include "render/plot.hpp"
#include "render/renderer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

namespace rs::app {

namespace {

using nlohmann::json;
using render::Vec3f;

constexpr int kBins = 8;

/// Viridis at eight stops: bin b holds w / w_max in [b/8, (b+1)/8).
render::Color binColor(int b) {
  static const float c[kBins][3] = {{0.267f, 0.005f, 0.329f}, {0.275f, 0.196f, 0.494f}, {0.212f, 0.361f, 0.553f},
                                    {0.153f, 0.498f, 0.557f}, {0.122f, 0.631f, 0.529f}, {0.290f, 0.757f, 0.427f},
                                    {0.627f, 0.855f, 0.224f}, {0.992f, 0.906f, 0.145f}};
  return {c[b][0], c[b][1], c[b][2], 1.0f};
}

int binOf(float w, double w_max) {
  if (w_max <= 0.0) return 0;
  return std::clamp(static_cast<int>(kBins * w / w_max), 0, kBins - 1);
}

Vec3f toF(const Vec3& p) { return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())}; }

/// Appends the face of a voxel cube (centre c, half edge h) whose outward normal is `sign` along
/// `axis`, counter-clockwise seen from outside.
void addFace(render::Mesh& mesh, const Vec3& c, double h, int axis, int sign) {
  const int b = (axis + 1) % 3, d = (axis + 2) % 3;
  Vec3 n = Vec3::Zero();
  n[axis] = sign;
  const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  for (const auto& k : corners) {
    Vec3 p = c + h * n;
    p[b] += h * k[0];
    p[d] += h * k[1];
    mesh.positions.push_back(toF(p));
    mesh.normals.push_back(toF(n));
  }
  // e_b × e_d = e_axis: the corner order is counter-clockwise seen from +axis.
  const std::uint32_t order_pos[6] = {0, 1, 2, 0, 2, 3}, order_neg[6] = {0, 2, 1, 0, 3, 2};
  for (std::uint32_t i : sign > 0 ? order_pos : order_neg) mesh.indices.push_back(base + i);
}

/// One body per colour bin, its mesh the union of the given faces.
void addBins(render::Scene& scene, std::vector<render::Mesh>& bins, bool unlit) {
  for (int b = 0; b < kBins; ++b) {
    if (bins[b].indices.empty()) continue;
    render::Body body;
    body.name = "workspace w bin " + std::to_string(b);
    body.mesh = std::make_shared<const render::Mesh>(std::move(bins[b]));
    body.color = binColor(b);
    body.unlit = unlit;
    scene.bodies.push_back(std::move(body));
  }
}

/// The world point that the camera shows at pixel (px, py) of a width × height image.
Vec3f worldAt(const render::Camera& camera, const render::Bounds& bounds, float px, float py, int width, int height) {
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const render::Mat4f inv = render::inverse(camera.projection(aspect, bounds) * camera.view());
  const float x = 2.0f * px / width - 1.0f, y = 1.0f - 2.0f * py / height, z = 0.0f;
  float o[4];
  for (int r = 0; r < 4; ++r) o[r] = inv(r, 0) * x + inv(r, 1) * y + inv(r, 2) * z + inv(r, 3);
  return {o[0] / o[3], o[1] / o[3], o[2] / o[3]};
}

/// A label whose text starts at pixel (tx, ty) (the renderer draws a label 0.3 s right of and
/// 1.2 s above its anchor, s its font size).
void labelAtPixel(render::Scene& scene, const render::Camera& camera, float tx, float ty, int width, int height,
                  const std::string& text) {
  const float s = std::clamp(static_cast<float>(height) / 20.0f, 12.0f, 22.0f);
  const render::Bounds bounds = render::sceneBounds(scene);
  scene.labels.push_back({worldAt(camera, bounds, tx - 0.3f * s, ty + 1.2f * s, width, height), text, {0.1f, 0.1f, 0.1f, 1}});
}

/// The centre of the sections: the point of the first joint's axis nearest the grid's centre.
Vec3 sectionCenter(const WorkspaceResult& r) {
  const VoxelGrid& g = r.grid;
  const Vec3 mid = g.origin + 0.5 * g.size * Vec3(g.dims[0] - 1, g.dims[1] - 1, g.dims[2] - 1);
  if (r.axis.squaredNorm() == 0.0) return mid;
  return r.axis_point + (mid - r.axis_point).dot(r.axis) * r.axis;
}

/// Where the camera shows a world point in a width × height image [pixels]; false behind the eye.
bool pixelOf(const render::Mat4f& view_proj, const Vec3& p, int width, int height, float& px, float& py) {
  float o[4];
  for (int r = 0; r < 4; ++r)
    o[r] = view_proj(r, 0) * static_cast<float>(p.x()) + view_proj(r, 1) * static_cast<float>(p.y()) +
           view_proj(r, 2) * static_cast<float>(p.z()) + view_proj(r, 3);
  if (!(o[3] > 0.0f)) return false;
  px = 0.5f * (o[0] / o[3] + 1.0f) * width;
  py = 0.5f * (1.0f - o[1] / o[3]) * height;
  return std::isfinite(px) && std::isfinite(py);
}

/// A dark dot of radius `radius` pixels (square) at (px, py), clipped to the image.
void dot(render::Image& image, float px, float py, int radius, std::uint8_t shade) {
  const int cx = static_cast<int>(std::lround(px)), cy = static_cast<int>(std::lround(py));
  for (int y = cy - radius; y <= cy + radius; ++y)
    for (int x = cx - radius; x <= cx + radius; ++x)
      if (x >= 0 && y >= 0 && x < image.width && y < image.height) {
        std::uint8_t* q = image.at(x, y);
        q[0] = q[1] = q[2] = shade;
        q[3] = 255;
      }
}

/// A dark line from (x0, y0) to (x1, y1), `radius` pixels either side.
void line(render::Image& image, float x0, float y0, float x1, float y1, int radius, std::uint8_t shade) {
  const float len = std::hypot(x1 - x0, y1 - y0);
  if (len > 4.0f * (image.width + image.height)) return;  // a segment through the eye plane
  const int n = 1 + static_cast<int>(len);
  for (int k = 0; k <= n; ++k) dot(image, x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n, radius, shade);
}

/// The traced singular curves drawn over a rendered panel: in the iso view every segment; in a
/// section (normal `axis`, plane at `plane`, slab half-thickness `half`) the segments inside
/// the slab as lines and those crossing it as dots.
void drawCurves(render::Image& panel, const WorkspaceResult& r, const render::Mat4f& view_proj, int axis, double plane,
                double half) {
  constexpr std::uint8_t kShade = 20;
  for (const SingularCurve& c : r.singular_curves)
    for (std::size_t i = 1; i < c.points.size(); ++i) {
      const Vec3 &a = c.points[i - 1], &b = c.points[i];
      float ax, ay, bx, by;
      if (axis < 0) {
        if (pixelOf(view_proj, a, panel.width, panel.height, ax, ay) && pixelOf(view_proj, b, panel.width, panel.height, bx, by))
          line(panel, ax, ay, bx, by, 0, kShade);
        continue;
      }
      const double da = a[axis] - plane, db = b[axis] - plane;
      if (std::abs(da) <= half && std::abs(db) <= half) {
        if (pixelOf(view_proj, a, panel.width, panel.height, ax, ay) && pixelOf(view_proj, b, panel.width, panel.height, bx, by))
          line(panel, ax, ay, bx, by, 1, kShade);
      } else if ((da < 0.0) != (db < 0.0)) {
        const Vec3 x = a + (b - a) * (da / (da - db));
        if (pixelOf(view_proj, x, panel.width, panel.height, ax, ay)) dot(panel, ax, ay, 1, kShade);
      }
    }
}

/// Pastes `panel` into `into` at column x, row y.
void paste(render::Image& into, const render::Image& panel, int x, int y) {
  for (int row = 0; row < panel.height; ++row)
    std::copy(panel.at(0, row), panel.at(0, row) + 4 * panel.width, into.at(x, y + row));
}

}  // namespace

render::Image workspaceImage(const FlatGraph& graph, const Model& model, const WorkspaceResult& r,
                             render::Renderer& renderer, int width, int height, std::vector<Diagnostic>& warnings) {
  const VoxelGrid& g = r.grid;
  const double h = 0.5 * g.size;
  const int pw = width / 2, ph = height / 2;
  const float aspect = static_cast<float>(pw) / static_cast<float>(ph);
  const Vec3 c = sectionCenter(r);
  render::RenderOptions ro;
  ro.width = pw;
  ro.height = ph;
  render::Image image = render::Image::filled(2 * pw, 2 * ph, 255, 255, 255);
  auto bin = [&](std::size_t n) { return binOf(g.manipulability[n], r.max_manipulability); };
  const float font = std::clamp(static_cast<float>(ph) / 20.0f, 12.0f, 22.0f);

  // ---- iso: the exposed faces of the voxels, the quadrant facing the camera (x > c_x, y < c_y)
  // cut away in space so the inside shows; the robot at its assembly pose.
  {
    const bool cut = r.dimension == 3;
    auto kept = [&](int i, int j, int k) {
      if (!g.occupied(i, j, k)) return false;
      if (!cut) return true;
      const Vec3 p = g.center(i, j, k);
      return !(p.x() > c.x() && p.y() < c.y());
    };
    std::vector<render::Mesh> bins(kBins);
    for (int k = 0; k < g.dims[2]; ++k)
      for (int j = 0; j < g.dims[1]; ++j)
        for (int i = 0; i < g.dims[0]; ++i) {
          if (!kept(i, j, k)) continue;
          const int idx[3] = {i, j, k};
          const Vec3 p = g.center(i, j, k);
          render::Mesh& mesh = bins[bin(g.index(i, j, k))];
          for (int a = 0; a < 3; ++a)
            for (int s = -1; s <= 1; s += 2) {
              int n[3] = {idx[0], idx[1], idx[2]};
              n[a] += s;
              if (!kept(n[0], n[1], n[2])) addFace(mesh, p, h, a, s);
            }
        }
    render::Scene scene;
    addBins(scene, bins, false);
    Data data(model);
    forwardKinematics(model, data, model.q_init);
    render::MeshCache& meshes = render::MeshCache::shared();
    RenderSceneOptions so;
    so.stand_in = true;
    const render::Scene robot = buildRenderScene(graph, model, data, meshes, so, warnings);
    scene.bodies.insert(scene.bodies.end(), robot.bodies.begin(), robot.bodies.end());
    const render::Camera camera = render::fitCamera(render::CameraPreset::Iso, render::scenePoints(scene), aspect);
    labelAtPixel(scene, camera, 10, 8, pw, ph,
                 std::string("iso view") + (cut ? ", front quadrant cut away" : "") + ": " + r.frame);
    render::Image panel = renderer.render(scene, camera, ro);
    drawCurves(panel, r, camera.projection(aspect, render::sceneBounds(scene)) * camera.view(), -1, 0.0, 0.0);
    paste(image, panel, 0, 0);
  }

  // ---- sections through c: xy seen from +z, xz from −y (front), yz from +x (side)
  struct Section {
    int axis;        // normal of the section plane
    int sign;        // side the camera looks from
    Vec3 up, right;  // screen axes
    const char* name;
  };
  const Section sections[3] = {{2, +1, Vec3::UnitY(), Vec3::UnitX(), "xy section, z = "},
                               {1, -1, Vec3::UnitZ(), Vec3::UnitX(), "xz section, y = "},
                               {0, +1, Vec3::UnitZ(), Vec3::UnitY(), "yz section, x = "}};
  const int place[3][2] = {{pw, 0}, {0, ph}, {pw, ph}};
  for (int s = 0; s < 3; ++s) {
    const Section& sec = sections[s];
    const int a = sec.axis;
    const int layer = std::clamp(static_cast<int>(std::lround((c[a] - g.origin[a]) / g.size)), 0, g.dims[a] - 1);
    std::vector<render::Mesh> bins(kBins);
    int idx[3];
    for (idx[2] = 0; idx[2] < g.dims[2]; ++idx[2])
      for (idx[1] = 0; idx[1] < g.dims[1]; ++idx[1])
        for (idx[0] = 0; idx[0] < g.dims[0]; ++idx[0]) {
          if (idx[a] != layer) continue;
          const std::size_t n = g.index(idx[0], idx[1], idx[2]);
          if (g.hits[n]) addFace(bins[bin(n)], g.center(idx[0], idx[1], idx[2]), h, a, sec.sign);
        }
    render::Scene scene;
    scene.grid = false;
    addBins(scene, bins, true);
    // Orthographic, fitted to the whole grid across the view so the three sections share a scale
    // with the grid.
    const Vec3 lo = g.origin - Vec3::Constant(h), hi = g.origin + g.size * Vec3(g.dims[0], g.dims[1], g.dims[2]) - Vec3::Constant(h);
    const Vec3 mid = 0.5 * (lo + hi), span = hi - lo;
    Vec3 target = mid;
    target[a] = g.origin[a] + layer * g.size;
    const double up_span = sec.up.dot(span), right_span = sec.right.dot(span);
    render::Camera camera;
    Vec3 n = Vec3::Zero();
    n[a] = sec.sign;
    camera.target = toF(target);
    camera.eye = toF(target + n * (span.norm() + 1.0));
    camera.up = toF(sec.up);
    camera.orthographic = true;
    camera.ortho_height = static_cast<float>(1.25 * std::max(up_span, right_span / aspect));
    if (!(camera.ortho_height > 0)) camera.ortho_height = 1.0f;
    // The xy section leaves the legend's width free on its left: the section is fitted into
    // [L + margin, pw − margin] px, L the legend's width (DejaVu's mean glyph ≈ 0.5 em).
    const std::string legend_title = "manipulability w / w_max", legend_max = "(w_max " + number(r.max_manipulability, 3) + ")";
    const float legend_w = 10.0f + std::max(0.5f * font * static_cast<float>(legend_title.size()),
                                            1.6f * font + 0.5f * font * 14.0f);
    // Room below and left of each section for its axis scale (tick labels, axis name).
    const float scale_px = 2.4f * font;
    {
      const float left = scale_px + (s == 0 ? legend_w + 10.0f : 0.0f), bottom = scale_px;
      const float avail_w = std::max(0.3f * pw, pw - left - 20.0f), avail_h = std::max(0.3f * ph, ph - bottom - 2.2f * font);
      // View size [m] so that the grid fits the free region: width W = oh·aspect.
      camera.ortho_height = static_cast<float>(std::max(1.05 * up_span * ph / avail_h, 1.05 * right_span * pw / (avail_w * aspect)));
      if (!(camera.ortho_height > 0)) camera.ortho_height = 1.0f;
      // The free region's centre is (left − 20) / 2 px right and (2.2 font − bottom) / 2 px below
      // the view's: move the camera the other way.
      const double m_per_px = camera.ortho_height / ph;
      const Vec3 shift = -0.5 * (left - 20.0f) * m_per_px * sec.right + 0.5 * (bottom - 2.2f * font) * m_per_px * sec.up;
      camera.target = toF(target + shift);
      camera.eye = toF(target + shift + n * (span.norm() + 1.0));
    }
    const std::string title = sec.name + number(target[a], 4) + " m";
    labelAtPixel(scene, camera, 10, 8, pw, ph, title);
    // Axis scales [m]: ticks along the grid box's bottom and left edges, each labelled.
    const char* names = "xyz";
    const int ra = sec.right.x() != 0 ? 0 : sec.right.y() != 0 ? 1 : 2, ua = sec.up.x() != 0 ? 0 : sec.up.y() != 0 ? 1 : 2;
    const render::Ticks right_ticks = render::niceTicks(lo[ra], hi[ra], 5, false);
    const render::Ticks up_ticks = render::niceTicks(lo[ua], hi[ua], 4, false);
    const render::Mat4f scale_vp = camera.projection(aspect, render::sceneBounds(scene)) * camera.view();
    struct Tick {
      float x, y, dx, dy;  // the tick's foot [px] and its direction
    };
    std::vector<Tick> ticks;
    auto corner = [&](double along_right, double along_up) {
      Vec3 p = target;
      p[ra] = along_right;
      p[ua] = along_up;
      return p;
    };
    for (double v : right_ticks.values) {
      float px, py;
      if (!pixelOf(scale_vp, corner(v, lo[ua]), pw, ph, px, py)) continue;
      const std::string text = render::tickLabel(v, right_ticks.step);
      labelAtPixel(scene, camera, px - 0.28f * font * static_cast<float>(text.size()), py + 0.35f * font, pw, ph, text);
      ticks.push_back({px, py, 0, 0.3f * font});
    }
    for (double v : up_ticks.values) {
      float px, py;
      if (!pixelOf(scale_vp, corner(lo[ra], v), pw, ph, px, py)) continue;
      const std::string text = render::tickLabel(v, up_ticks.step);
      labelAtPixel(scene, camera, px - 0.4f * font - 0.56f * font * static_cast<float>(text.size()), py - 0.6f * font, pw, ph,
                   text);
      ticks.push_back({px, py, -0.3f * font, 0});
    }
    {
      float px, py;
      float qx, qy;
      if (pixelOf(scale_vp, corner(hi[ra], lo[ua]), pw, ph, px, py) && pixelOf(scale_vp, corner(lo[ra], lo[ua]), pw, ph, qx, qy))
        labelAtPixel(scene, camera, 0.5f * (px + qx) - font, py + 1.45f * font, pw, ph, std::string(1, names[ra]) + " [m]");
      if (pixelOf(scale_vp, corner(lo[ra], hi[ua]), pw, ph, px, py))
        labelAtPixel(scene, camera, px - 1.0f * font, py - 1.9f * font, pw, ph, std::string(1, names[ua]) + " [m]");
    }
    // The legend (in the xy section): w / w_max per colour, swatches painted after rendering.
    if (s == 0) {
      if (!r.singular_curves.empty())
        labelAtPixel(scene, camera, 10 + 1.6f * font, ph - (kBins + 3) * (font + 4) - 8, pw, ph,
                     "singular set, traced (" + std::to_string(r.singular_curves.size()) + " curves)");
      labelAtPixel(scene, camera, 10, ph - (kBins + 2) * (font + 4) - 8, pw, ph, legend_title);
      labelAtPixel(scene, camera, 10, ph - (kBins + 1) * (font + 4) - 8, pw, ph, legend_max);
      for (int b = 0; b < kBins; ++b)
        labelAtPixel(scene, camera, 10 + 1.6f * font, ph - (kBins - b) * (font + 4) - 8, pw, ph,
                     number(static_cast<double>(b) / kBins, 3) + " - " + number(static_cast<double>(b + 1) / kBins, 3));
    }
    render::Image panel = renderer.render(scene, camera, ro);
    drawCurves(panel, r, camera.projection(aspect, render::sceneBounds(scene)) * camera.view(), a, target[a], h);
    // The scale's edges and ticks (a thin grey frame along the grid box's bottom and left).
    {
      float x0, y0, x1, y1, x2, y2;
      if (pixelOf(scale_vp, corner(lo[ra], lo[ua]), pw, ph, x0, y0) && pixelOf(scale_vp, corner(hi[ra], lo[ua]), pw, ph, x1, y1) &&
          pixelOf(scale_vp, corner(lo[ra], hi[ua]), pw, ph, x2, y2)) {
        line(panel, x0, y0, x1, y1, 0, 110);
        line(panel, x0, y0, x2, y2, 0, 110);
      }
      for (const Tick& t : ticks) line(panel, t.x, t.y, t.x + t.dx, t.y + t.dy, 0, 60);
    }
    if (s == 0) {
      if (!r.singular_curves.empty()) {
        const float y = ph - (kBins + 3) * (font + 4) - 8 + 0.5f * font;
        line(panel, 10, y, 10 + font, y, 1, 20);
      }
      for (int b = 0; b < kBins; ++b) {
        const render::Color col = binColor(b);
        const int y0 = static_cast<int>(ph - (kBins - b) * (font + 4) - 8 + 3), x0 = 10;
        for (int y = y0; y < y0 + static_cast<int>(font) - 4 && y < ph; ++y)
          for (int x = x0; x < x0 + static_cast<int>(font) && x < pw; ++x) {
            std::uint8_t* px = panel.at(x, y);
            px[0] = static_cast<std::uint8_t>(255 * col.r), px[1] = static_cast<std::uint8_t>(255 * col.g);
            px[2] = static_cast<std::uint8_t>(255 * col.b), px[3] = 255;
          }
      }
    }
    paste(image, panel, place[s][0], place[s][1]);
  }
  // Thin grey lines between the panels.
  for (int x = 0; x < 2 * pw; ++x)
    std::fill(image.at(x, ph), image.at(x, ph) + 4, 160);
  for (int y = 0; y < 2 * ph; ++y)
    std::fill(image.at(pw, y), image.at(pw, y) + 3, 160);
  return image;
}

std::vector<std::vector<std::string>> workspaceTable(const WorkspaceResult& r) {
  const char* measure = r.dimension == 3 ? "volume" : r.dimension == 2 ? "area" : "length";
  const std::string unit = r.dimension == 3 ? " m³" : r.dimension == 2 ? " m² (planar)" : " m (a curve, voxel count × v)";
  return {{"frame", r.frame},
          {"samples", std::to_string(r.samples) + " (" + std::to_string(r.accepted) + " accepted)"},
          {"rejected", std::to_string(r.rejected_loops) + " loops open, " + std::to_string(r.rejected_limits) +
                           " limits, " + std::to_string(r.rejected_filter) + " filter"},
          {"voxel", number(r.grid.size, 4) + " m (" + std::to_string(r.grid.dims[0]) + " x " +
                        std::to_string(r.grid.dims[1]) + " x " + std::to_string(r.grid.dims[2]) + ")"},
          {"occupied voxels", std::to_string(r.occupied) + " (" + std::to_string(r.boundary.size()) + " on the boundary)"},
          {measure, number(r.volume, 5) + unit},
          {"reach", number(r.reach, 6) + " m from the first joint axis (" + number(r.reach_origin, 6) + " m from the origin)"},
          {"manipulability", "max " + number(r.max_manipulability, 5) + " (rank " + std::to_string(r.rank) + ")"},
          {"singular points", std::to_string(r.singular.size()) + " refined of " + std::to_string(r.singular_candidates) +
                                  " samples with sigma_min < " + number(r.singular_threshold, 3) + " m"},
          {"singular curves", std::to_string(r.singular_curves.size()) + " traced by continuation (" +
                                  std::to_string(r.curve_points) + " points, " + std::to_string(r.continuation_steps) +
                                  " steps, " + number(r.continuation_seconds, 3) + " s)"},
          {"time", number(r.seconds, 4) + " s on " + std::to_string(r.threads) + " threads, " +
                       number(r.samples_per_second, 4) + " samples/s"}};
}

int runWorkspace(const WorkspaceCommandOptions& o, std::ostream& out, std::ostream& err) {
  return runReportingErrors(err, [&] {
    if (o.samples <= 0) throw UsageError("--samples must be positive, got " + std::to_string(o.samples));
    if (o.voxel < 0.0) throw UsageError("--voxel must be positive (0: reach / 64)");
    if (o.threads < 0) throw UsageError("--threads must not be negative (0: every core)");
    int width = 0, height = 0;
    parseSize(o.size, "--size", width, height);
    // The kinematic level by default, for speed (as the paper does); --level and --set apply on top.
    Level level = Level::Kinematic;
    if (!o.level.empty()) {
      const auto l = parseLevel(o.level);
      if (!l) throw UsageError("--level: unknown level '" + o.level + "' (one of kinematic, high, intermediate, low)");
      level = *l;
    }
    LevelOverrides levels = uniformLevel(flatten(loadScene(o.scene)), level);
    for (const auto& [path, l] : parseLevelSets(o.sets)) levels[path] = l;
    const LoadedScene s = loadCompiled(o.scene, levels);
    printWarnings(s.graph.warnings, err);
    const Model& m = s.model;
    if (!o.frame.empty() && m.findFrame(o.frame) < 0) {
      const std::string hint = didYouMean(o.frame, m.frame_name);
      throw UsageError("no frame '" + o.frame + "' in " + o.scene + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
    WorkspaceOptions wo;
    wo.frame = o.frame;
    wo.samples = o.samples;
    wo.voxel = o.voxel;
    wo.threads = o.threads;
    wo.seed = o.seed;
    // Self-colliding samples: the interference checker's pairs (interference_command), one
    // checker per worker thread, since a checker poses its own FCL objects.
    std::vector<std::vector<CollisionShape>> shapes;
    struct PerThread {
      std::unique_ptr<InterferenceChecker> checker;
      std::unique_ptr<Data> data;
    };
    std::mutex per_thread_mutex;
    std::map<std::thread::id, PerThread> per_thread;
    if (o.exclude_self_collision) {
      render::MeshCache meshes;
      std::vector<Diagnostic> shape_warnings;
      shapes = collisionShapes(s.graph, m, meshes, shape_warnings);
      printWarnings(shape_warnings, err);
      wo.filter = [&](const VecX& q) {
        PerThread* mine = nullptr;
        {
          std::lock_guard<std::mutex> lock(per_thread_mutex);
          mine = &per_thread[std::this_thread::get_id()];
          if (!mine->checker) {
            mine->checker = std::make_unique<InterferenceChecker>(m, s.graph, shapes, std::vector<ExcludedPair>{});
            mine->data = std::make_unique<Data>(m);
          }
        }
        forwardKinematics(m, *mine->data, q);
        return !mine->checker->anyCollision(*mine->data);
      };
    }
    WorkspaceResult r;
    try {
      r = computeWorkspace(m, wo);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    for (const std::string& w : r.warnings) err << "rstation: warning: " << w << "\n";

    if (!o.output.empty()) {
      render::OffscreenContext context;
      render::Renderer renderer;
      std::vector<Diagnostic> warnings;
      const render::Image img = workspaceImage(s.graph, m, r, renderer, width, height, warnings);
      printWarnings(warnings, err);
      render::writePng(img, o.output);
    }
    if (o.json) {
      json j = {{"scene", o.scene},
                {"frame", r.frame},
                {"samples", r.samples},
                {"accepted", r.accepted},
                {"rejected", {{"loops", r.rejected_loops}, {"limits", r.rejected_limits}, {"filter", r.rejected_filter}}},
                {"voxel_size", r.grid.size},
                {"dims", r.grid.dims},
                {"occupied_voxels", r.occupied},
                {"boundary_voxels", r.boundary.size()},
                {"dimension", r.dimension},
                {r.dimension == 3 ? "volume" : r.dimension == 2 ? "area" : "length", r.volume},
                {"reach", r.reach},
                {"reach_from_origin", r.reach_origin},
                {"max_manipulability", r.max_manipulability},
                {"singular_points", r.singular.size()},
                {"singular_candidates", r.singular_candidates},
                {"singular_curves", r.singular_curves.size()},
                {"singular_curve_points", r.curve_points},
                {"continuation_steps", r.continuation_steps},
                {"continuation_seconds", r.continuation_seconds},
                {"threads", r.threads},
                {"seconds", r.seconds},
                {"samples_per_second", r.samples_per_second},
                {"warnings", r.warnings}};
      if (!o.output.empty()) j["files"] = {o.output};
      out << j.dump(2) << "\n";
    } else {
      out << "workspace of " << r.frame << " in " << o.scene << "\n" << table(workspaceTable(r));
      if (!o.output.empty()) out << "wrote " << o.output << " (" << width << "x" << height << ")\n";
    }
    return static_cast<int>(kDone);
  }, kAnalysisFailed);
}

}  // namespace rs::app
