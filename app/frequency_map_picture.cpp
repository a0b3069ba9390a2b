// The frequency map's picture (see frequency_map_picture.hpp).
#include "app/frequency_map_picture.hpp"

#include "app/render_scene.hpp"
#include "app/text_format.hpp"
#include "engine/solve/kinematics.hpp"
#include "render/plot.hpp"
#include "render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace rs::app {

namespace {

using render::Vec3f;

/// Viridis (matplotlib's, 9 stops) at t in [0, 1], linearly between the stops.
render::Color viridis(double t) {
  static const float c[9][3] = {{0.267f, 0.005f, 0.329f}, {0.282f, 0.141f, 0.458f}, {0.254f, 0.265f, 0.530f},
                                {0.207f, 0.372f, 0.553f}, {0.164f, 0.471f, 0.558f}, {0.128f, 0.567f, 0.551f},
                                {0.135f, 0.659f, 0.518f}, {0.478f, 0.821f, 0.318f}, {0.993f, 0.906f, 0.144f}};
  const double x = std::clamp(t, 0.0, 1.0) * 8.0;
  const int k = std::min(7, static_cast<int>(x));
  const float f = static_cast<float>(x - k);
  return {c[k][0] + f * (c[k + 1][0] - c[k][0]), c[k][1] + f * (c[k + 1][1] - c[k][1]), c[k][2] + f * (c[k + 1][2] - c[k][2]), 1};
}

/// A filled rectangle of pixels [x0, x1) × [y0, y1), clipped to the image.
void fill(render::Image& img, int x0, int y0, int x1, int y1, render::Color c) {
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) {
      std::uint8_t* p = img.at(x, y);
      p[0] = static_cast<std::uint8_t>(std::lround(255 * c.r));
      p[1] = static_cast<std::uint8_t>(std::lround(255 * c.g));
      p[2] = static_cast<std::uint8_t>(std::lround(255 * c.b));
      p[3] = 255;
    }
}

/// A line of pixels, `radius` either side, dashed (on `dash` px, off as many) when dash > 0.
void line(render::Image& img, float x0, float y0, float x1, float y1, int radius, render::Color c, int dash = 0) {
  const float len = std::hypot(x1 - x0, y1 - y0);
  const int n = 1 + static_cast<int>(len);
  for (int k = 0; k <= n; ++k) {
    if (dash > 0 && (k / dash) % 2 == 1) continue;
    const int x = static_cast<int>(std::lround(x0 + (x1 - x0) * k / n)), y = static_cast<int>(std::lround(y0 + (y1 - y0) * k / n));
    fill(img, x - radius, y - radius, x + radius + 1, y + radius + 1, c);
  }
}

/// The square outline [x0, x1] × [y0, y1], `radius` thick.
void outline(render::Image& img, float x0, float y0, float x1, float y1, int radius, render::Color c) {
  line(img, x0, y0, x1, y0, radius, c);
  line(img, x1, y0, x1, y1, radius, c);
  line(img, x1, y1, x0, y1, radius, c);
  line(img, x0, y1, x0, y0, radius, c);
}

/// A unit square in the map's xz plane, facing −y (the camera) and +y.
std::shared_ptr<const render::Mesh> unitSquare() {
  auto m = std::make_shared<render::Mesh>();
  m->positions = {{-0.5f, 0, -0.5f}, {0.5f, 0, -0.5f}, {0.5f, 0, 0.5f}, {-0.5f, 0, 0.5f}};
  m->normals.assign(4, {0, -1, 0});
  m->indices = {0, 1, 2, 0, 2, 3, 0, 2, 1, 0, 3, 2};  // both windings: seen from either side
  return m;
}

/// The last part of a joint's full name ("base/L" → "L").
std::string shortName(const std::string& name) {
  const auto slash = name.rfind('/');
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

}  // namespace

std::string jointValueText(const Model& m, int i, double v) {
  return m.q_type[i] == JointType::Prismatic ? number(1e3 * v, 4) + " mm" : number(v * 180.0 / M_PI, 4) + "°";
}

std::string frequencyMapPoseText(const Model& model, const FrequencyMap& map, int pose) {
  const FrequencyMapPose& p = map.poses[pose];
  return map.joint_names[0] + " " + jointValueText(model, map.joints[0], p.q[0]) + ", " + map.joint_names[1] + " " +
         jointValueText(model, map.joints[1], p.q[1]);
}

render::Image frequencyMapImage(const FlatGraph& graph, const Model& model, const FrequencyMap& map,
                                render::Renderer& renderer, int width, int height, const std::string& title,
                                std::vector<Diagnostic>& warnings) {
  const int W = width, H = height;
  const float s = std::clamp(static_cast<float>(H) / 20.0f, 12.0f, 22.0f);  // the renderer's label size
  const double f_lo = map.poses[map.lowest].frequency, f_hi = map.poses[map.highest].frequency;
  const double f_span = f_hi > f_lo ? f_hi - f_lo : 1.0;

  // World → map coordinates: X = u·(p − a), Y = (e × u)·(p − a), Z = e·p (x radial, z up).
  const Vec3 u = map.radial_direction, e = map.axis, v = e.cross(u), a = map.axis_point;
  const float rot[9] = {float(u.x()), float(u.y()), float(u.z()), float(v.x()), float(v.y()), float(v.z()),
                        float(e.x()),  float(e.y()),  float(e.z())};
  const render::Mat4f to_map = render::Mat4f::rigid(rot, {float(-u.dot(a)), float(-v.dot(a)), 0.0f});

  // ---- the robot at the softest pose, a grey ghost in map coordinates
  render::Scene scene;
  scene.grid = false;
  {
    Data data(model);
    forwardKinematics(model, data, map.poses[map.lowest].q_all);
    render::MeshCache& meshes = render::MeshCache::shared();
    RenderSceneOptions so;
    so.stand_in = true;
    so.grid = false;
    so.xray_low = false;
    render::Scene robot = buildRenderScene(graph, model, data, meshes, so, warnings);
    for (render::Body& b : robot.bodies) {
      b.transform = to_map * b.transform;
      b.color = {0.55f, 0.57f, 0.60f, 0.22f};
      b.highlight = false;
    }
    scene.bodies = std::move(robot.bodies);
  }
  render::Bounds bounds = render::sceneBounds(scene);
  for (const FrequencyMapPose& p : map.poses)
    if (p.valid) bounds.add(Vec3f{float(p.radial), 0.0f, float(p.height)});
  bounds.add(Vec3f{0.0f, 0.0f, bounds.min.z});  // the base axis in view
  const float front = std::min(bounds.min.y, 0.0f) - 0.05f * std::max(1e-3f, bounds.diagonal());  // points before the ghost

  // ---- layout [px]: titles on top, tick labels left and below, the colour bar on the right
  const float top = 8 + 2.5f * s + 1.6f * s, bottom = 2.8f * s, left = 4.4f * s, right = 6.8f * s;
  const float pw = std::max(0.3f * W, W - left - right), ph = std::max(0.3f * H, H - top - bottom);
  const double span_x = std::max(1e-3, double(bounds.max.x - bounds.min.x)), span_z = std::max(1e-3, double(bounds.max.z - bounds.min.z));
  const double mpp = 1.06 * std::max(span_x / pw, span_z / ph);  // metres a pixel
  const double cx = 0.5 * (bounds.min.x + bounds.max.x), cz = 0.5 * (bounds.min.z + bounds.max.z);
  const float rect_cx = left + 0.5f * pw, rect_cy = top + 0.5f * ph;
  const double tx = cx - (rect_cx - 0.5 * W) * mpp, tz = cz + (rect_cy - 0.5 * H) * mpp;  // the camera's target
  auto pxOf = [&](double x) { return static_cast<float>(0.5 * W + (x - tx) / mpp); };
  auto pyOf = [&](double z) { return static_cast<float>(0.5 * H - (z - tz) / mpp); };
  auto label = [&](float x, float y, const std::string& text) {  // text's top-left at pixel (x, y)
    const double px = x - 0.3 * s, py = y + 1.2 * s;
    scene.labels.push_back({{float(tx + (px - 0.5 * W) * mpp), front, float(tz - (py - 0.5 * H) * mpp)}, text, {0.1f, 0.1f, 0.1f, 1}});
  };
  const float char_w = 0.52f * s;  // DejaVu Sans' mean advance ≈ 0.52 em

  // ---- the points: squares about 3/4 of the median spacing of grid neighbours
  std::vector<double> spacing;
  for (int i = 0; i < map.grid; ++i)
    for (int j = 0; j < map.grid; ++j) {
      const FrequencyMapPose& p = map.poses[i * map.grid + j];
      if (!p.valid) continue;
      for (int n : {i + 1 < map.grid ? (i + 1) * map.grid + j : -1, j + 1 < map.grid ? i * map.grid + j + 1 : -1})
        if (n >= 0 && map.poses[n].valid)
          spacing.push_back(std::hypot(map.poses[n].radial - p.radial, map.poses[n].height - p.height) / mpp);
    }
  double side_px = 0.04 * std::min(W, H);
  if (!spacing.empty()) {
    std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
    side_px = std::clamp(0.75 * spacing[spacing.size() / 2], 3.0, 0.04 * std::min(W, H));
  }
  const float side = static_cast<float>(side_px * mpp);
  const auto square = unitSquare();
  for (const FrequencyMapPose& p : map.poses) {
    if (!p.valid) continue;
    render::Body b;
    b.name = "frequency map point";
    b.mesh = square;
    b.transform = render::Mat4f::translation({float(p.radial), front, float(p.height)}) * render::Mat4f::scaling({side, 1.0f, side});
    b.color = viridis((p.frequency - f_lo) / f_span);
    b.unlit = true;
    scene.bodies.push_back(std::move(b));
  }

  // ---- titles, axis names and tick labels, the colour bar's labels, the extremes' labels
  label(10, 8, title);
  std::string sub = shortName(map.joint_names[0]) + " × " + shortName(map.joint_names[1]) + " over their limits (" +
                    std::to_string(map.grid) + " × " + std::to_string(map.grid) + "), point " + map.frame;
  const int skipped = map.open_loops + map.outside_limits + map.failed;
  if (skipped > 0) sub += "; " + std::to_string(skipped) + " poses skipped";
  sub += "; grey: softest pose";
  label(10, 8 + 1.25f * s, sub);
  const double x_lo = tx + (left - 0.5 * W) * mpp, x_hi = tx + (left + pw - 0.5 * W) * mpp;
  const double z_lo = tz - (top + ph - 0.5 * H) * mpp, z_hi = tz - (top - 0.5 * H) * mpp;
  const render::Ticks xt = render::niceTicks(x_lo, x_hi, 6, false), zt = render::niceTicks(z_lo, z_hi, 5, false);
  for (double x : xt.values) {
    const std::string t = render::tickLabel(x, xt.step);
    label(pxOf(x) - 0.5f * char_w * t.size(), top + ph + 0.45f * s, t);
  }
  for (double z : zt.values) {
    const std::string t = render::tickLabel(z, zt.step);
    label(left - 0.5f * s - char_w * t.size(), pyOf(z) - 0.6f * s, t);
  }
  label(left + 0.5f * pw - 4.0f * char_w, top + ph + 1.5f * s, "radial r [m]");
  label(left - 1.2f * s, top - 1.45f * s, "z [m]");
  const float bar_x = left + pw + 1.3f * s, bar_w = 0.9f * s, bar_top = top + 0.2f * s, bar_bottom = top + ph;
  auto barY = [&](double f) { return static_cast<float>(bar_bottom - (f - f_lo) / f_span * (bar_bottom - bar_top)); };
  label(bar_x - 0.6f * s, top - 1.45f * s, "f1 [Hz]");
  const render::Ticks ft = render::niceTicks(f_lo, f_hi > f_lo ? f_hi : f_lo + 1.0, 6, false);
  for (double f : ft.values) label(bar_x + bar_w + 0.4f * s, barY(f) - 0.6f * s, render::tickLabel(f, ft.step));
  // The extremes' labels beside their points: right of it, else left, else above or below, whichever
  // first stays inside the plot and clear of the label placed before.
  struct Box {
    float x0, y0, x1, y1;
  };
  std::vector<Box> placed;
  auto extreme = [&](int pose, const std::string& what) {
    const FrequencyMapPose& p = map.poses[pose];
    const std::string t = what + " " + number(p.frequency, 4) + " Hz";
    const float w = char_w * t.size(), px = pxOf(p.radial), py = pyOf(p.height), gap = 0.7f * float(side_px) + 0.2f * s;
    const float tries[4][2] = {{px + gap, py - 0.6f * s}, {px - gap - w, py - 0.6f * s}, {px - 0.5f * w, py - gap - 1.2f * s},
                               {px - 0.5f * w, py + gap}};
    Box chosen{tries[0][0], tries[0][1], tries[0][0] + w, tries[0][1] + 1.2f * s};
    for (const auto& at : tries) {
      const Box b{at[0], at[1], at[0] + w, at[1] + 1.2f * s};
      const bool inside = b.x0 >= left && b.x1 <= left + pw && b.y0 >= top && b.y1 <= top + ph;
      const bool clear = std::none_of(placed.begin(), placed.end(), [&](const Box& o) {
        return b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 && o.y0 < b.y1;
      });
      if (inside && clear) {
        chosen = b;
        break;
      }
    }
    placed.push_back(chosen);
    label(chosen.x0, chosen.y0, t);
  };
  extreme(map.lowest, "softest");
  if (map.highest != map.lowest) extreme(map.highest, "stiffest");
  label(pxOf(0.0) + 0.3f * s, top + ph - 1.4f * s, "base axis");

  // ---- draw, then the pixels the renderer has no shape for
  render::Camera camera;
  camera.orthographic = true;
  camera.ortho_height = static_cast<float>(mpp * H);
  camera.target = {float(tx), 0.0f, float(tz)};
  camera.eye = {float(tx), front - 1.0f - bounds.diagonal(), float(tz)};
  camera.up = {0, 0, 1};
  render::RenderOptions ro;
  ro.width = W;
  ro.height = H;
  ro.background_top = ro.background_bottom = {1, 1, 1, 1};
  render::Image img = renderer.render(scene, camera, ro);
  const render::Color grey{0.45f, 0.45f, 0.47f, 1}, ink{0.1f, 0.1f, 0.1f, 1};  // the softest framed red
  outline(img, left, top, left + pw, top + ph, 0, grey);
  for (double x : xt.values) line(img, pxOf(x), top + ph, pxOf(x), top + ph + 0.3f * s, 0, grey);
  for (double z : zt.values) line(img, left - 0.3f * s, pyOf(z), left, pyOf(z), 0, grey);
  line(img, pxOf(0.0), top, pxOf(0.0), top + ph, 0, grey, 6);
  for (int y = static_cast<int>(bar_top); y < static_cast<int>(bar_bottom); ++y)
    fill(img, static_cast<int>(bar_x), y, static_cast<int>(bar_x + bar_w), y + 1,
         viridis((bar_bottom - y - 0.5) / (bar_bottom - bar_top)));
  outline(img, bar_x, bar_top, bar_x + bar_w, bar_bottom, 0, grey);
  for (double f : ft.values) line(img, bar_x + bar_w, barY(f), bar_x + bar_w + 0.3f * s, barY(f), 0, grey);
  for (int pose : {map.lowest, map.highest}) {
    const float h = 0.5f * float(side_px) + 3.0f, x = pxOf(map.poses[pose].radial), y = pyOf(map.poses[pose].height);
    outline(img, x - h, y - h, x + h, y + h, 1, pose == map.lowest ? render::kHighlightColor : ink);
  }
  return img;
}

}  // namespace rs::app
