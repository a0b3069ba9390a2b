// Shared by the render tests: one headless GL context per test process (skipped, not failed,
// where none can be made), and the golden-image check (STYLE.md: two numbers, a per-channel
// tolerance and the share of pixels allowed past it; a failure writes the actual image, a
// diff image and a small JSON report; RSTATION_UPDATE_GOLDENS=1 rewrites the goldens).
#pragma once

#include "render/context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace rs::test {

/// Per-channel difference that still counts as the same (of 255).
inline constexpr int kGoldenTolerance = 5;
/// Share of pixels allowed past the tolerance.
inline constexpr double kGoldenMaxShare = 0.005;

/// The process's GL context and renderer, made on first use; null (with the reason in
/// `why`) when no OSMesa context can be created. llvmpipe is asked for: goldens are made with
/// it (softpipe rasterizes differently).
struct GlFixture {
  std::unique_ptr<render::OffscreenContext> context;
  std::unique_ptr<render::Renderer> renderer;
  std::string why;
  std::string description;

  static GlFixture& get() {
    static GlFixture f = [] {
      GlFixture g;
      ::setenv("GALLIUM_DRIVER", "llvmpipe", 0);
      try {
        g.context = std::make_unique<render::OffscreenContext>();
        g.description = g.context->description();
        g.renderer = std::make_unique<render::Renderer>();
      } catch (const std::exception& e) {
        g.why = e.what();
        g.renderer.reset();
        g.context.reset();
      }
      return g;
    }();
    return f;
  }
};

/// Skips the calling test when there is no GL context.
#define RSTATION_REQUIRE_GL()                                                                  \
  do {                                                                                         \
    if (!::rs::test::GlFixture::get().renderer)                                                \
      GTEST_SKIP() << "no OSMesa OpenGL 3.3 core context: " << ::rs::test::GlFixture::get().why; \
  } while (0)

/// Skips the calling test when the context is not llvmpipe's (the goldens are llvmpipe frames).
#define RSTATION_REQUIRE_LLVMPIPE()                                                                 \
  do {                                                                                              \
    RSTATION_REQUIRE_GL();                                                                          \
    if (::rs::test::GlFixture::get().description.find("llvmpipe") == std::string::npos)             \
      GTEST_SKIP() << "goldens are llvmpipe frames; this context is " << ::rs::test::GlFixture::get().description; \
  } while (0)

/// Where a failing snapshot leaves its actual image, diff image and report.
inline std::string goldenFailureDir() { return std::string(RSTATION_BINARY_DIR) + "/golden_failures"; }

/// Path of a golden by name.
inline std::string goldenPath(const std::string& name) {
  return std::string(RSTATION_SOURCE_DIR) + "/tests/golden/" + name + ".png";
}

/// What a snapshot comparison found.
struct SnapshotResult {
  bool passed = false;            ///< within the two bounds
  bool updated = false;           ///< the golden was (re)written instead of compared
  std::string message;            ///< for the test log
  std::string diff_path;          ///< the diff image written on failure ("" otherwise)
  render::ImageComparison comparison;
};

/// Compares `actual` with an expected image; on failure writes NAME.actual.png,
/// NAME.diff.png and NAME.json under `failure_dir`.
inline SnapshotResult compareSnapshot(const std::string& name, const render::Image& expected,
                                      const render::Image& actual, const std::string& failure_dir) {
  SnapshotResult r;
  r.comparison = render::compareImages(expected, actual, kGoldenTolerance);
  r.passed = r.comparison.passes(kGoldenMaxShare);
  std::ostringstream msg;
  msg << name << ": " << r.comparison.pixels_past << " pixels (" << 100.0 * r.comparison.share_past
      << " %) differ by more than " << kGoldenTolerance << "/255 (allowed " << 100.0 * kGoldenMaxShare
      << " %), largest difference " << r.comparison.max_difference;
  if (!r.comparison.same_size)
    msg << "; sizes differ: expected " << expected.width << "x" << expected.height << ", actual " << actual.width << "x"
        << actual.height;
  if (!r.passed) {
    std::filesystem::create_directories(failure_dir);
    const std::string base = failure_dir + "/" + name;
    render::writePng(actual, base + ".actual.png");
    render::writePng(r.comparison.diff, base + ".diff.png");
    r.diff_path = base + ".diff.png";
    std::ofstream json(base + ".json");
    json << "{\n  \"name\": \"" << name << "\",\n  \"same_size\": " << (r.comparison.same_size ? "true" : "false")
         << ",\n  \"tolerance\": " << kGoldenTolerance << ",\n  \"max_share\": " << kGoldenMaxShare
         << ",\n  \"pixels_past\": " << r.comparison.pixels_past << ",\n  \"share_past\": " << r.comparison.share_past
         << ",\n  \"max_difference\": " << r.comparison.max_difference << ",\n  \"actual\": \"" << base
         << ".actual.png\",\n  \"diff\": \"" << r.diff_path << "\"\n}\n";
    msg << "; wrote " << base << ".actual.png, .diff.png and .json (RSTATION_UPDATE_GOLDENS=1 rewrites the golden)";
  }
  r.message = msg.str();
  return r;
}

/// Checks `actual` against tests/golden/NAME.png, or rewrites it when RSTATION_UPDATE_GOLDENS=1.
inline SnapshotResult checkGolden(const std::string& name, const render::Image& actual) {
  const std::string path = goldenPath(name);
  const char* update = std::getenv("RSTATION_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    render::writePng(actual, path);
    SnapshotResult r;
    r.passed = r.updated = true;
    r.message = name + ": golden rewritten (" + path + ")";
    return r;
  }
  if (!std::filesystem::exists(path)) {
    SnapshotResult r;
    r.message = name + ": no golden at " + path + " (RSTATION_UPDATE_GOLDENS=1 writes it)";
    std::filesystem::create_directories(goldenFailureDir());
    render::writePng(actual, goldenFailureDir() + "/" + name + ".actual.png");
    return r;
  }
  return compareSnapshot(name, render::readPng(path), actual, goldenFailureDir());
}

}  // namespace rs::test
