// The renderer on frames whose pixels are known exactly: an unlit quad under an orthographic
// camera without multisampling covers a computable rectangle in a flat background, rows top
// first. Also: multisampling blends edges, highlighted bodies are red, meshes are uploaded
// once and freed when dropped, labels draw text. The depth cues: outlines fall on a body's
// projected border and on its convex creases, not across flat faces nor between the facets
// of a tessellated round; the ground shadow falls where the slanted light puts it and is
// drawn again only when a body moves.
#include "render_test_util.hpp"

#include "render/procedural.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

namespace {

using namespace rs::render;

/// A quad in the plane z = 0 from (x0, y0) to (x1, y1), counter-clockwise seen from +z.
std::shared_ptr<const Mesh> quad(float x0, float y0, float x1, float y1) {
  Mesh m;
  m.positions = {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
  m.normals.assign(4, {0, 0, 1});
  m.indices = {0, 1, 2, 0, 2, 3};
  return std::make_shared<const Mesh>(std::move(m));
}

/// Looking down −z at the origin; the visible height is 2, so at 320 × 240 one unit is
/// 120 pixels and the view spans x ∈ [−4/3, 4/3], y ∈ [−1, 1].
Camera topOrtho() {
  Camera cam;
  cam.eye = {0, 0, 5};
  cam.target = {0, 0, 0};
  cam.up = {0, 1, 0};
  cam.orthographic = true;
  cam.ortho_height = 2;
  cam.near_plane = 1;
  cam.far_plane = 10;
  return cam;
}

RenderOptions flatOptions(int samples) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.samples = samples;
  o.background_top = o.background_bottom = {10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 1};
  return o;
}

TEST(Renderer, UnlitQuadCoversExactlyItsPixelRectangle) {
  RSTATION_REQUIRE_GL();
  // x ∈ [0, 1] → columns (0/(4/3) + 1)/2·320 = 160 to (1/(4/3) + 1)/2·320 = 280;
  // y ∈ [0, 0.5] → window rows 120 to 180 from the bottom, i.e. image rows 60 to 120 from the
  // top. Edges fall on pixel boundaries, so every pixel centre is clearly in or out.
  Scene scene;
  scene.grid = false;
  Body body;
  body.mesh = quad(0, 0, 1, 0.5f);
  body.color = {200 / 255.0f, 100 / 255.0f, 50 / 255.0f, 1};
  body.unlit = true;
  scene.bodies.push_back(body);
  const Image img = rs::test::GlFixture::get().renderer->render(scene, topOrtho(), flatOptions(0));
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  long wrong = 0;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) {
      const bool inside = x >= 160 && x < 280 && y >= 60 && y < 120;
      const std::uint8_t* p = img.at(x, y);
      const std::uint8_t want[4] = {static_cast<std::uint8_t>(inside ? 200 : 10),
                                    static_cast<std::uint8_t>(inside ? 100 : 20),
                                    static_cast<std::uint8_t>(inside ? 50 : 30), 255};
      wrong += p[0] != want[0] || p[1] != want[1] || p[2] != want[2] || p[3] != want[3];
    }
  EXPECT_EQ(wrong, 0);
}

TEST(Renderer, MultisamplingBlendsEdgesThatSingleSamplingDoesNot) {
  RSTATION_REQUIRE_GL();
  // A slanted edge: without MSAA only the two colours appear; with 4 samples, blends too.
  Scene scene;
  scene.grid = false;
  Mesh tri;
  tri.positions = {{-0.9f, -0.8f, 0}, {0.9f, -0.5f, 0}, {0.1f, 0.8f, 0}};
  tri.normals.assign(3, {0, 0, 1});
  tri.indices = {0, 1, 2};
  Body body;
  body.mesh = std::make_shared<const Mesh>(tri);
  body.color = {1, 1, 1, 1};
  body.unlit = true;
  scene.bodies.push_back(body);
  auto colours = [&](int samples) {
    const Image img = rs::test::GlFixture::get().renderer->render(scene, topOrtho(), flatOptions(samples));
    std::set<std::uint32_t> seen;
    for (size_t i = 0; i < img.rgba.size(); i += 4)
      seen.insert(img.rgba[i] << 16 | img.rgba[i + 1] << 8 | img.rgba[i + 2]);
    return seen.size();
  };
  EXPECT_EQ(colours(0), 2u);
  EXPECT_GT(colours(4), 2u);
}

TEST(Renderer, HighlightedBodyIsDrawnRed) {
  RSTATION_REQUIRE_GL();
  Scene scene;
  scene.grid = false;
  Body body;
  body.mesh = std::make_shared<const Mesh>(boxMesh({1, 1, 1}));
  body.color = {0.2f, 0.4f, 0.9f, 1};
  scene.bodies.push_back(body);
  Camera cam = topOrtho();
  auto centre = [&](bool highlight) {
    scene.bodies[0].highlight = highlight;
    const Image img = rs::test::GlFixture::get().renderer->render(scene, cam, flatOptions(4));
    const std::uint8_t* p = img.at(160, 120);
    return std::array<int, 3>{p[0], p[1], p[2]};
  };
  const auto plain = centre(false), lit = centre(true);
  EXPECT_GT(plain[2], plain[0]);        // blue body
  EXPECT_GT(lit[0], 2 * lit[1]);        // red when highlighted
  EXPECT_GT(lit[0], 2 * lit[2]);
}

TEST(Renderer, MeshesAreUploadedOnceAndFreedWhenDropped) {
  RSTATION_REQUIRE_GL();
  Renderer& r = *rs::test::GlFixture::get().renderer;
  Scene scene;
  auto shared = std::make_shared<const Mesh>(sphereMesh(0.3f));
  for (int i = 0; i < 5; ++i) {
    Body b;
    b.mesh = shared;
    b.transform = Mat4f::translation({0.7f * i, 0, 0});
    scene.bodies.push_back(b);
  }
  const std::size_t before = r.uploadedMeshes();
  r.render(scene, topOrtho(), flatOptions(0));
  r.render(scene, topOrtho(), flatOptions(0));
  const std::size_t during = r.uploadedMeshes();
  EXPECT_LE(during, before + 2);  // the sphere (and the triad arrow, once ever)
  scene.bodies.clear();
  shared.reset();
  r.render(scene, topOrtho(), flatOptions(0));
  EXPECT_EQ(r.uploadedMeshes(), during - 1);
}

TEST(Renderer, LabelsDrawText) {
  RSTATION_REQUIRE_GL();
  Scene scene;
  scene.grid = false;
  const RenderOptions o = flatOptions(0);
  const Image empty = rs::test::GlFixture::get().renderer->render(scene, topOrtho(), o);
  scene.labels.push_back({{0, 0, 0}, "L2", {0, 0, 0, 1}});
  const Image text = rs::test::GlFixture::get().renderer->render(scene, topOrtho(), o);
  EXPECT_NE(empty.rgba, text.rgba);
}

/// Pixels that differ between two frames of the same size.
std::vector<std::pair<int, int>> changedPixels(const Image& a, const Image& b) {
  std::vector<std::pair<int, int>> out;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (!std::equal(a.at(x, y), a.at(x, y) + 3, b.at(x, y))) out.push_back({x, y});
  return out;
}

/// A frame with the outlines on or off (no multisampling, no ground shadow).
Image withEdges(const Scene& scene, const Camera& cam, bool edges) {
  RenderOptions o = flatOptions(0);
  o.edges = edges;
  o.ground_shadow = false;
  return rs::test::GlFixture::get().renderer->render(scene, cam, o);
}

TEST(RendererEdges, OutlineOfABoxSeenFromAboveIsItsProjectedBorder) {
  RSTATION_REQUIRE_GL();
  // A unit cube at the origin under topOrtho (120 px a unit): its top face covers columns
  // 160 ± 60 and rows 120 ± 60 exactly. The outline darkens pixels of the cube's border ring,
  // on the nearer (the cube's) side; the flat top and the background are left as they are.
  Scene scene;
  scene.grid = false;
  Body body;
  body.mesh = std::make_shared<const Mesh>(boxMesh({1, 1, 1}));
  body.color = {0.3f, 0.6f, 0.9f, 1};
  scene.bodies.push_back(body);
  const Image plain = withEdges(scene, topOrtho(), false), outlined = withEdges(scene, topOrtho(), true);
  int off_border = 0, darker = 0;
  for (const auto& [x, y] : changedPixels(plain, outlined)) {
    const bool border = x >= 100 && x < 220 && y >= 60 && y < 180 && (x < 102 || x >= 218 || y < 62 || y >= 178);
    off_border += border ? 0 : 1;
    darker += outlined.at(x, y)[2] < plain.at(x, y)[2] ? 1 : 0;
  }
  EXPECT_EQ(off_border, 0) << "changed pixels outside the 2-pixel ring inside the cube's border";
  // The ring's outer pixels (4 · 120 − 4 of them) are all outlined, and darker.
  int ring = 0;
  for (int i = 0; i < 120; ++i)
    for (const auto& [x, y] : {std::pair{100 + i, 60}, {100 + i, 179}, {100, 60 + i}, {219, 60 + i}})
      ring += outlined.at(x, y)[2] < plain.at(x, y)[2] ? 1 : 0;
  EXPECT_EQ(ring, 4 * 120);
  EXPECT_GE(darker, 4 * 120 - 4);
}

TEST(RendererEdges, FacetsOfATessellatedCylinderAreNotOutlined) {
  RSTATION_REQUIRE_GL();
  // A 24-segment cylinder (15° between facets) of radius 0.4 lying along x from −0.8 to 0.8,
  // seen from above: its projection is the rectangle of columns 160 ± 96, rows 120 ± 48. Only
  // pixels within 3 of that border may change (the outline, and the grazing rows at its long
  // sides); none across the 23 facet edges in between.
  Scene scene;
  scene.grid = false;
  Body body;
  body.mesh = std::make_shared<const Mesh>(cylinderMesh(0.4f, 1.6f, 24));
  const float to_x[9] = {0, 0, 1, 0, 1, 0, -1, 0, 0};  // z → x
  body.transform = Mat4f::rigid(to_x, {-0.8f, 0, 0});
  body.color = {0.8f, 0.7f, 0.4f, 1};
  scene.bodies.push_back(body);
  const Image plain = withEdges(scene, topOrtho(), false), outlined = withEdges(scene, topOrtho(), true);
  const std::vector<std::pair<int, int>> changed = changedPixels(plain, outlined);
  int inner = 0;
  for (const auto& [x, y] : changed) inner += x >= 67 && x < 253 && y >= 75 && y < 165 ? 1 : 0;
  EXPECT_EQ(inner, 0) << "pixels outlined more than 3 px inside the cylinder's projection";
  // The outline itself: every pixel of the projection's outer ring, 2 · (192 + 96) − 4 of them.
  int ring = 0;
  for (int y = 72; y < 168; ++y)
    for (int x = 64; x < 256; ++x)
      if (x == 64 || x == 255 || y == 72 || y == 167) ring += outlined.at(x, y)[0] < plain.at(x, y)[0] ? 1 : 0;
  EXPECT_EQ(ring, 2 * (192 + 96) - 4);
}

TEST(RendererEdges, ConvexCreaseOfABoxIsOutlinedItsFacesAreNot) {
  RSTATION_REQUIRE_GL();
  // The unit cube seen level along (−1, 1, 0), orthographic: two side faces at 45°, meeting in
  // the vertical edge nearest the eye, projected onto the centre column (x = 160) over rows
  // 120 ± 60. A 90° convex crease: outlined along its length; the middle of each face is not.
  Scene scene;
  scene.grid = false;
  Body body;
  body.mesh = std::make_shared<const Mesh>(boxMesh({1, 1, 1}));
  body.color = {0.6f, 0.6f, 0.6f, 1};
  scene.bodies.push_back(body);
  Camera cam = topOrtho();
  cam.eye = {3, -3, 0};
  cam.up = {0, 0, 1};
  const Image plain = withEdges(scene, cam, false), outlined = withEdges(scene, cam, true);
  int crease_rows = 0;
  for (int y = 70; y < 170; ++y) {
    bool dark = false;
    for (int x = 159; x <= 161; ++x) dark = dark || outlined.at(x, y)[0] + 20 < plain.at(x, y)[0];
    crease_rows += dark ? 1 : 0;
  }
  EXPECT_EQ(crease_rows, 100) << "rows along the crease with an outline";
  int faces = 0;
  for (const auto& [x, y] : changedPixels(plain, outlined)) faces += std::abs(x - 160) > 3 && std::abs(x - 160) < 80 && y > 65 && y < 175;
  EXPECT_EQ(faces, 0) << "pixels changed on the faces away from the crease and the outline";
}

TEST(RendererShadow, FallsWhereTheSlantedLightPutsItAndIsKeptWhileTheCameraMoves) {
  RSTATION_REQUIRE_GL();
  // A 0.2 m cube whose bottom is 0.5 m above the ground (z = 0), seen from above. The light is
  // 30° off the vertical (ground_shadow.hpp): the bottom's shadow falls at
  // 0.5 · tan 30° · (0.8, −0.6) = (0.231, −0.173) m from the cube's axis, i.e. pixel
  // (160 + 27.7, 120 + 20.8); the mirror point (132, 99) and a far corner stay unshadowed.
  Scene scene;
  Body body;
  body.mesh = std::make_shared<const Mesh>(boxMesh({0.2f, 0.2f, 0.2f}));
  body.transform = Mat4f::translation({0, 0, 0.6f});
  body.color = {0.3f, 0.6f, 0.9f, 1};
  scene.bodies.push_back(body);
  RenderOptions o = flatOptions(0);
  o.background_top = o.background_bottom = {200 / 255.0f, 200 / 255.0f, 200 / 255.0f, 1};
  o.grid_color = o.background_top;  // grid lines invisible
  o.edges = false;
  Renderer& r = *rs::test::GlFixture::get().renderer;
  const int before = r.groundShadowUpdates();
  const Image lit = r.render(scene, topOrtho(), o);
  EXPECT_EQ(r.groundShadowUpdates(), before + 1);
  EXPECT_LT(lit.at(188, 141)[0], 190) << "the shadow under the cube's bottom";
  EXPECT_EQ(lit.at(132, 99)[0], 200) << "no shadow on the side the light comes from";
  EXPECT_EQ(lit.at(10, 10)[0], 200);
  o.ground_shadow = false;
  const Image unshadowed = r.render(scene, topOrtho(), o);
  EXPECT_EQ(unshadowed.at(188, 141)[0], 200);
  EXPECT_TRUE(std::equal(lit.at(160, 120), lit.at(160, 120) + 3, unshadowed.at(160, 120))) << "the cube keeps its colour";
  // Another camera: the same mask; the cube moved: drawn again.
  o.ground_shadow = true;
  Camera tilted = topOrtho();
  tilted.eye = {0.5f, -1, 5};
  r.render(scene, tilted, o);
  EXPECT_EQ(r.groundShadowUpdates(), before + 1);
  scene.bodies[0].transform = Mat4f::translation({0.1f, 0, 0.6f});
  r.render(scene, tilted, o);
  EXPECT_EQ(r.groundShadowUpdates(), before + 2);
}

TEST(Renderer, RejectsAnEmptyImageSize) {
  RSTATION_REQUIRE_GL();
  RenderOptions o;
  o.width = 0;
  EXPECT_THROW(rs::test::GlFixture::get().renderer->render(Scene{}, topOrtho(), o), std::invalid_argument);
}

// A solid's back faces are culled, on a mirrored body the front ones' opposites: a box mirrored in
// x (the same box) looks exactly as the box itself. Culling the wrong side would show its far
// walls from inside, lit by normals that face away: darker faces.
TEST(Renderer, AMirroredSolidLooksAsItselfWithItsBackFacesCulled) {
  RSTATION_REQUIRE_GL();
  Scene scene;
  scene.grid = false;
  Body body;
  body.mesh = std::make_shared<const Mesh>(boxMesh({1, 0.6f, 0.4f}));
  ASSERT_TRUE(body.mesh->solid);
  body.color = {0.6f, 0.6f, 0.6f, 1};
  scene.bodies.push_back(body);
  Camera cam;
  cam.eye = {2.5f, -3, 2};
  cam.target = {0, 0, 0};
  cam.up = {0, 0, 1};
  RenderOptions o = flatOptions(0);
  const Image plain = rs::test::GlFixture::get().renderer->render(scene, cam, o);
  scene.bodies[0].transform = Mat4f::scaling({-1, 1, 1});
  const Image mirrored = rs::test::GlFixture::get().renderer->render(scene, cam, o);
  int box = 0, differing = 0;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x) {
      const std::uint8_t *a = plain.at(x, y), *b = mirrored.at(x, y);
      box += a[0] > 60;  // the background is (10, 20, 30)
      differing += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 24;
    }
  ASSERT_GT(box, 5000);
  EXPECT_LT(differing, box / 100) << "pixels of the box that the mirroring changed";
}

}  // namespace
