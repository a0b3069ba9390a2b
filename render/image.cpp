// Images, PNG files and image comparison (see image.hpp). PNGs are written by libspng and
// read by stb_image (its implementation lives in libstb: only the header is included here,
// without the *_IMPLEMENTATION macro).
#include "render/image.hpp"

#include <spng.h>
#include <stb_image.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace rs::render {

Image Image::filled(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  Image img;
  img.width = width;
  img.height = height;
  img.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i] = r;
    img.rgba[i + 1] = g;
    img.rgba[i + 2] = b;
    img.rgba[i + 3] = a;
  }
  return img;
}

namespace {

// Frees a libspng context at the end of its scope.
struct SpngContext {
  spng_ctx* ctx = spng_ctx_new(SPNG_CTX_ENCODER);
  ~SpngContext() { spng_ctx_free(ctx); }
};

}  // namespace

void writePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 || image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw std::runtime_error("cannot write '" + path + "': the image is empty or malformed");
  bool opaque = true;
  for (std::size_t i = 3; i < image.rgba.size() && opaque; i += 4) opaque = image.rgba[i] == 255;
  // Three channels make the file a quarter smaller and the goldens easier to diff.
  std::vector<std::uint8_t> rgb;
  if (opaque) {
    rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
    for (std::size_t p = 0, n = rgb.size() / 3; p < n; ++p)
      for (int c = 0; c < 3; ++c) rgb[3 * p + c] = image.rgba[4 * p + c];
  }
  const std::vector<std::uint8_t>& pixels = opaque ? rgb : image.rgba;
  // zlib level 2 and the "up" filter on every row: a 960×640 picture of the robot in 14 ms and
  // 216 kB, where stb_image_write took 51 ms for 250 kB (its level 8 and a filter chosen per row).
  SpngContext c;
  spng_ihdr ihdr{};
  ihdr.width = static_cast<std::uint32_t>(image.width);
  ihdr.height = static_cast<std::uint32_t>(image.height);
  ihdr.bit_depth = 8;
  ihdr.color_type = opaque ? SPNG_COLOR_TYPE_TRUECOLOR : SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  int err = c.ctx ? 0 : SPNG_EMEM;
  if (!err) err = spng_set_option(c.ctx, SPNG_ENCODE_TO_BUFFER, 1);
  if (!err) err = spng_set_option(c.ctx, SPNG_IMG_COMPRESSION_LEVEL, 2);
  if (!err) err = spng_set_option(c.ctx, SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_UP);
  if (!err) err = spng_set_ihdr(c.ctx, &ihdr);
  if (!err) err = spng_encode_image(c.ctx, pixels.data(), pixels.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
  std::size_t size = 0;
  void* png = err ? nullptr : spng_get_png_buffer(c.ctx, &size, &err);
  if (!png) throw std::runtime_error("cannot write PNG file '" + path + "': " + spng_strerror(err));
  std::FILE* f = std::fopen(path.c_str(), "wb");
  const bool written = f && std::fwrite(png, 1, size, f) == size;
  const bool closed = f && std::fclose(f) == 0;
  std::free(png);
  if (!written || !closed) throw std::runtime_error("cannot write PNG file '" + path + "'");
}

Image readPng(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) {
    const char* why = stbi_failure_reason();
    throw std::runtime_error("cannot read image '" + path + "': " + (why ? why : "unknown error"));
  }
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return img;
}

std::string numberedPath(const std::string& path, int index, int digits) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  char number[32];
  std::snprintf(number, sizeof number, "_%0*d", digits, index);
  return has_ext ? path.substr(0, dot) + number + path.substr(dot) : path + number;
}

ImageComparison compareImages(const Image& expected, const Image& actual, int tolerance) {
  ImageComparison out;
  out.same_size = expected.width == actual.width && expected.height == actual.height &&
                  expected.rgba.size() == actual.rgba.size();
  if (!out.same_size) {
    out.share_past = 1;
    out.max_difference = 255;
    out.diff = Image::filled(std::max(1, actual.width), std::max(1, actual.height), 255, 0, 0);
    return out;
  }
  out.diff = Image::filled(expected.width, expected.height, 0, 0, 0);
  const std::size_t pixels = expected.rgba.size() / 4;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(int(expected.rgba[4 * p + c]) - int(actual.rgba[4 * p + c])));
    out.max_difference = std::max(out.max_difference, worst);
    std::uint8_t* d = &out.diff.rgba[4 * p];
    if (worst > tolerance) {
      ++out.pixels_past;
      d[0] = 255, d[1] = 0, d[2] = 0;
    } else if (worst > 0) {
      d[0] = 255, d[1] = 200, d[2] = 0;  // different, but within the tolerance: amber
    } else {
      // Unchanged: a faint grey copy of the expected image, for orientation.
      const int grey = (expected.rgba[4 * p] + expected.rgba[4 * p + 1] + expected.rgba[4 * p + 2]) / 3;
      const auto faint = static_cast<std::uint8_t>(170 + grey / 4);
      d[0] = d[1] = d[2] = faint;
    }
  }
  out.share_past = pixels ? static_cast<double>(out.pixels_past) / static_cast<double>(pixels) : 0.0;
  return out;
}

}  // namespace rs::render
