// Images and plots without a GL context: PNG files round-trip losslessly, the comparison
// counts exactly the pixels past its tolerance, sequence names are numbered, and axis ticks
// follow the 1-2-5 rule with labels printed to the step's precision.
#include "render/image.hpp"
#include "render/plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace {

using namespace rs::render;

TEST(Image, PngRoundTripIsLossless) {
  Image img = Image::filled(7, 5, 0, 0, 0);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      std::uint8_t* p = img.at(x, y);
      p[0] = static_cast<std::uint8_t>(x * 30), p[1] = static_cast<std::uint8_t>(y * 50), p[2] = 7;
    }
  const std::string path = std::string(RSTATION_BINARY_DIR) + "/image_test_roundtrip.png";
  writePng(img, path);
  const Image back = readPng(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgba, img.rgba);
  std::filesystem::remove(path);
}

TEST(Image, ReadingAMissingFileNamesIt) {
  try {
    readPng("/nonexistent/frame.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/frame.png"), std::string::npos);
  }
  EXPECT_THROW(writePng(Image::filled(2, 2, 1, 2, 3), "/nonexistent/dir/out.png"), std::runtime_error);
}

TEST(Image, ComparisonCountsPixelsPastTheTolerance) {
  const Image a = Image::filled(10, 10, 100, 100, 100);
  Image b = a;
  b.at(0, 0)[0] = 105;  // within 5
  b.at(1, 0)[1] = 106;  // past
  b.at(2, 0)[2] = 0;    // past
  const ImageComparison c = compareImages(a, b, 5);
  EXPECT_TRUE(c.same_size);
  EXPECT_EQ(c.pixels_past, 2);
  EXPECT_EQ(c.max_difference, 100);
  EXPECT_DOUBLE_EQ(c.share_past, 0.02);
  EXPECT_TRUE(c.passes(0.02));
  EXPECT_FALSE(c.passes(0.01));
  EXPECT_EQ(c.diff.at(1, 0)[0], 255);
  EXPECT_EQ(c.diff.at(1, 0)[1], 0);
  const ImageComparison other = compareImages(a, Image::filled(10, 9, 100, 100, 100), 5);
  EXPECT_FALSE(other.same_size);
  EXPECT_FALSE(other.passes(1.0));
}

TEST(Image, NumberedPaths) {
  EXPECT_EQ(numberedPath("out/frame.png", 7), "out/frame_0007.png");
  EXPECT_EQ(numberedPath("frame", 12, 3), "frame_012");
  EXPECT_EQ(numberedPath("a.b/frame", 1, 2), "a.b/frame_01");
}

TEST(Plot, TicksAreOneTwoFiveTimesAPowerOfTen) {
  for (double lo : {-3.7, 0.0, 0.001, 12.0, -1e5}) {
    for (double span : {1e-3, 0.37, 1.0, 7.3, 2.5e4}) {
      const Ticks t = niceTicks(lo, lo + span, 6);
      const double mantissa = t.step / std::pow(10.0, std::floor(std::log10(t.step) + 1e-12));
      EXPECT_TRUE(std::fabs(mantissa - 1) < 1e-9 || std::fabs(mantissa - 2) < 1e-9 || std::fabs(mantissa - 5) < 1e-9)
          << t.step;
      EXPECT_LE(t.lo, lo);
      EXPECT_GE(t.hi, lo + span);
      const double intervals = (t.hi - t.lo) / t.step;
      EXPECT_GE(intervals, 2.5);
      EXPECT_LE(intervals, 15.5);
      ASSERT_GE(t.values.size(), 2u);
      for (double v : t.values) EXPECT_NEAR(std::remainder(v, t.step), 0, 1e-9 * t.step + 1e-14 * std::fabs(v));
    }
  }
  const Ticks t = niceTicks(0, 2, 5);
  EXPECT_DOUBLE_EQ(t.step, 0.5);
  EXPECT_EQ(t.values.size(), 5u);
  const Ticks flat = niceTicks(3, 3, 5);
  EXPECT_LT(flat.lo, 3);
  EXPECT_GT(flat.hi, 3);
}

TEST(Plot, TickLabelsUseTheStepsPrecision) {
  EXPECT_EQ(tickLabel(0.5, 0.5), "0.5");
  EXPECT_EQ(tickLabel(2, 0.5), "2.0");
  EXPECT_EQ(tickLabel(-1.2e-17, 0.2), "0.0");
  EXPECT_EQ(tickLabel(40, 20), "40");
  EXPECT_EQ(tickLabel(0.005, 0.005), "0.005");
  EXPECT_EQ(axisTitle({"t", "s", {}, {}}), "t [s]");
  EXPECT_EQ(axisTitle({"count", "", {}, {}}), "count");
}

}  // namespace
