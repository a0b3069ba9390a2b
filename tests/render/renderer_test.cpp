// The renderer on frames whose pixels are known exactly: an unlit quad under an orthographic
// camera without multisampling covers a computable rectangle in a flat background, rows top
// first. Also: multisampling blends edges, highlighted bodies are red, meshes are uploaded
// once and freed when dropped, labels draw text.
#include "render_test_util.hpp"

#include "render/procedural.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <set>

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

TEST(Renderer, RejectsAnEmptyImageSize) {
  RSTATION_REQUIRE_GL();
  RenderOptions o;
  o.width = 0;
  EXPECT_THROW(rs::test::GlFixture::get().renderer->render(Scene{}, topOrtho(), o), std::invalid_argument);
}

}  // namespace
