// RGBA images, PNG files (written by libspng, read by stb_image from libstb) and the comparison of two
// images used by the snapshot tests (a per-channel tolerance and the share of pixels past it).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rs::render {

/// An 8-bit RGBA image, rows top to bottom.
struct Image {
  int width = 0;                     ///< pixels per row
  int height = 0;                    ///< rows
  std::vector<std::uint8_t> rgba;    ///< 4 bytes per pixel, row-major, top row first

  /// An image of this size filled with one colour.
  static Image filled(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255);
  /// Pointer to the pixel at column x, row y (0 at the top).
  std::uint8_t* at(int x, int y) { return rgba.data() + 4 * (static_cast<std::size_t>(y) * width + x); }
  /// Pointer to the pixel at column x, row y (0 at the top).
  const std::uint8_t* at(int x, int y) const { return rgba.data() + 4 * (static_cast<std::size_t>(y) * width + x); }
};

/// Writes an image as a PNG (RGB when every pixel is opaque, RGBA otherwise). Throws
/// std::runtime_error naming the file when it cannot be written.
void writePng(const Image& image, const std::string& path);

/// Reads a PNG (or any format stb_image reads) as RGBA. Throws std::runtime_error naming
/// the file.
Image readPng(const std::string& path);

/// `path` with a zero-padded frame number before its extension: ("out.png", 7) → "out_0007.png".
std::string numberedPath(const std::string& path, int index, int digits = 4);

/// How far two images are apart.
struct ImageComparison {
  bool same_size = false;          ///< both have the same width and height
  int max_difference = 0;          ///< largest per-channel difference over all pixels (0–255)
  long long pixels_past = 0;       ///< pixels with a channel differing by more than the tolerance
  double share_past = 0;           ///< pixels_past / pixel count (1 when sizes differ)
  Image diff;                      ///< per pixel: red where past the tolerance, grey copy of the expected image elsewhere

  /// True when the share of pixels past the tolerance is at most `max_share`.
  bool passes(double max_share) const { return same_size && share_past <= max_share; }
};

/// Compares `actual` with `expected`: a pixel counts as different when any of its four
/// channels differs by more than `tolerance`.
ImageComparison compareImages(const Image& expected, const Image& actual, int tolerance);

}  // namespace rs::render
