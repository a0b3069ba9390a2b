// Plots: the tick rule, labels, palette, and the drawing of a Plot with ImGui draw lists
// (see plot.hpp and overlay.hpp).
//
// Layout of a panel (F = font size):
//   ┌──────────────────────────────────────────┐
//   │ y label [unit]     panel title   legend   │  1.6 F
//   │ tick ┌───────────────────────────────┐    │
//   │ text │ grid, curves, legend          │ F  │
//   │      └───────────────────────────────┘    │
//   │        tick labels                        │  1.5 F
//   │               x label [unit]              │  1.6 F
//   └──────────────────────────────────────────┘
#include "render/overlay.hpp"
#include "render/plot.hpp"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

namespace rs::render {

Ticks niceTicks(double lo, double hi, int target, bool round_out) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(lo))) {
    // A flat range: open it by 10 % of the value (or ±1 around zero) so it gets ticks.
    const double d = lo != 0 ? std::fabs(lo) * 0.1 : 1.0;
    lo -= d;
    hi += d;
  }
  target = std::max(1, target);
  // Step: 1, 2 or 5 × 10^k, whichever is closest (geometrically) to the raw step; the
  // thresholds √2, √10 and √50 lie half-way between them on a log scale.
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  const double step = mag * (r < std::sqrt(2.0) ? 1 : r < std::sqrt(10.0) ? 2 : r < std::sqrt(50.0) ? 5 : 10);
  Ticks t;
  t.step = step;
  const double eps = 1e-9;
  t.lo = round_out ? std::floor(lo / step + eps) * step : lo;
  t.hi = round_out ? std::ceil(hi / step - eps) * step : hi;
  // Ticks as integer multiples of the step, so no error accumulates along the axis.
  for (long long k = static_cast<long long>(std::ceil(t.lo / step - eps)); k * step <= t.hi + eps * step; ++k)
    t.values.push_back(static_cast<double>(k) * step);
  return t;
}

std::string tickLabel(double value, double step) {
  if (std::fabs(value) < std::fabs(step) * 1e-9) value = 0;  // no "-0", no 1e-17
  char buf[64];
  const double a = std::fabs(value);
  if ((a >= 1e6 || (a > 0 && a < 1e-4)) || std::fabs(step) < 1e-6) {
    std::snprintf(buf, sizeof buf, "%.3g", value);
  } else {
    const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(std::fabs(step)) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  return buf;
}

std::string axisTitle(const Axis& axis) { return axis.unit.empty() ? axis.label : axis.label + " [" + axis.unit + "]"; }

Color paletteColor(int index) {
  // Okabe & Ito's colour-blind-safe palette, yellow left out (too light on white).
  static constexpr Color kPalette[] = {{0.000f, 0.447f, 0.698f, 1}, {0.835f, 0.369f, 0.000f, 1},
                                       {0.000f, 0.620f, 0.451f, 1}, {0.800f, 0.475f, 0.655f, 1},
                                       {0.902f, 0.624f, 0.000f, 1}, {0.337f, 0.706f, 0.914f, 1},
                                       {0.000f, 0.000f, 0.000f, 1}};
  constexpr int n = sizeof kPalette / sizeof kPalette[0];
  return kPalette[((index % n) + n) % n];
}

namespace {

ImU32 toImColor(const Color& c) {
  auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return IM_COL32(byte(c.r), byte(c.g), byte(c.b), byte(c.a));
}

/// Text placed by an anchor: ax, ay in {0, 0.5, 1} align left/centre/right, top/middle/bottom.
void text(ImDrawList* dl, ImFont* font, float size, float x, float y, float ax, float ay, ImU32 color,
          const std::string& s) {
  const ImVec2 extent = font->CalcTextSizeA(size, FLT_MAX, 0, s.c_str());
  // Whole pixels keep glyphs crisp and frames reproducible.
  dl->AddText(font, size, ImVec2(std::round(x - ax * extent.x), std::round(y - ay * extent.y)), color, s.c_str());
}

float textWidth(ImFont* font, float size, const std::string& s) { return font->CalcTextSizeA(size, FLT_MAX, 0, s.c_str()).x; }

/// Finite data range of a panel's series along x or y; nullopt when there is none.
bool dataRange(const Panel& panel, bool along_x, double& lo, double& hi) {
  lo = INFINITY, hi = -INFINITY;
  for (const Series& s : panel.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double v = along_x ? s.x[i] : s.y[i];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  return lo <= hi;
}

/// Ticks for one axis from its fixed range or the data, with ~`target` intervals. The y axis
/// is rounded out to ticks; the x axis (usually time) spans the data exactly, as does any
/// fixed end.
Ticks axisTicks(const Axis& axis, const Panel& panel, bool along_x, int target) {
  double lo = 0, hi = 1;
  if (!dataRange(panel, along_x, lo, hi)) lo = 0, hi = 1;
  if (axis.min) lo = *axis.min;
  if (axis.max) hi = *axis.max;
  const Ticks rounded = niceTicks(lo, hi, target, true);
  if (!along_x && !axis.min && !axis.max) return rounded;
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(lo))) return rounded;  // a flat range needs widening
  return niceTicks(axis.min || along_x ? lo : rounded.lo, axis.max || along_x ? hi : rounded.hi, target, false);
}

void drawPanel(const Overlay& overlay, ImDrawList* dl, const Panel& panel, float x0, float y0, float x1, float y1,
               float F, int color_offset) {
  ImFont* regular = overlay.font(FontStyle::Regular, F);
  ImFont* bold = overlay.font(FontStyle::Bold, F);
  const ImU32 ink = IM_COL32(40, 40, 40, 255), grid = IM_COL32(225, 228, 232, 255), frame = IM_COL32(90, 90, 90, 255);
  const float top = y0 + 1.6f * F;
  const float bottom = y1 - 3.1f * F;
  const int y_target = std::clamp(static_cast<int>((bottom - top) / (3.0f * F)), 2, 8);
  const Ticks yt = axisTicks(panel.y, panel, false, y_target);
  float label_w = 0;
  for (double v : yt.values) label_w = std::max(label_w, textWidth(regular, F, tickLabel(v, yt.step)));
  const float left = x0 + label_w + 0.9f * F;
  const float right = x1 - 1.0f * F;
  const int x_target = std::clamp(static_cast<int>((right - left) / (6.0f * F)), 2, 10);
  const Ticks xt = axisTicks(panel.x, panel, true, x_target);
  if (right <= left + F || bottom <= top + F) return;  // no room

  auto px = [&](double x) { return static_cast<float>(left + (x - xt.lo) / (xt.hi - xt.lo) * (right - left)); };
  auto py = [&](double y) { return static_cast<float>(bottom - (y - yt.lo) / (yt.hi - yt.lo) * (bottom - top)); };

  // Axes background, grid and ticks.
  dl->AddRectFilled(ImVec2(left, top), ImVec2(right, bottom), IM_COL32(255, 255, 255, 255));
  const float tick = 0.35f * F;
  for (double v : xt.values) {
    const float x = std::round(px(v)) + 0.5f;
    dl->AddLine(ImVec2(x, top), ImVec2(x, bottom), grid);
    dl->AddLine(ImVec2(x, bottom), ImVec2(x, bottom + tick), frame);
    text(dl, regular, F, x, bottom + tick + 0.15f * F, 0.5f, 0, ink, tickLabel(v, xt.step));
  }
  for (double v : yt.values) {
    const float y = std::round(py(v)) + 0.5f;
    dl->AddLine(ImVec2(left, y), ImVec2(right, y), grid);
    dl->AddLine(ImVec2(left - tick, y), ImVec2(left, y), frame);
    text(dl, regular, F, left - tick - 0.2f * F, y, 1, 0.5f, ink, tickLabel(v, yt.step));
  }
  // Zero lines, when inside, a shade darker than the grid.
  if (yt.lo < 0 && yt.hi > 0) dl->AddLine(ImVec2(left, std::round(py(0)) + 0.5f), ImVec2(right, std::round(py(0)) + 0.5f), IM_COL32(180, 184, 190, 255));
  dl->AddRect(ImVec2(left - 0.5f, top - 0.5f), ImVec2(right + 0.5f, bottom + 0.5f), frame);

  // Axis titles and panel title.
  text(dl, regular, F, 0.5f * (left + right), y1 - 0.2f * F, 0.5f, 1, ink, axisTitle(panel.x));
  text(dl, regular, F, x0 + 0.2f * F, y0 + 0.3f * F, 0, 0, ink, axisTitle(panel.y));
  if (!panel.title.empty()) text(dl, bold, F, 0.5f * (left + right), y0 + 0.3f * F, 0.5f, 0, ink, panel.title);

  // Curves, clipped to the axes; polylines are cut at gaps (NaN) and into chunks so that
  // no single primitive outgrows 16-bit indices.
  const float thickness = std::max(1.0f, F / 9.0f);
  dl->PushClipRect(ImVec2(left, top), ImVec2(right, bottom), true);
  std::vector<ImVec2> pts;
  for (std::size_t k = 0; k < panel.series.size(); ++k) {
    const Series& s = panel.series[k];
    const ImU32 col = toImColor(s.color.value_or(paletteColor(color_offset + static_cast<int>(k))));
    const std::size_t n = std::min(s.x.size(), s.y.size());
    auto flush = [&] {
      if (pts.size() >= 2) dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), col, 0, thickness);
      if (pts.size() == 1) dl->AddCircleFilled(pts[0], thickness, col);
      pts.clear();
    };
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      pts.emplace_back(px(s.x[i]), py(s.y[i]));
      if (pts.size() == 2000) {
        const ImVec2 last = pts.back();
        flush();
        pts.push_back(last);
      }
    }
    flush();
  }
  dl->PopClipRect();

  // Legend: one row in the panel's header line, right-aligned, when it fits beside the y
  // label and the title; otherwise a box in the inside corner covering the fewest points.
  if (!panel.legend || panel.series.empty()) return;
  const float swatch = 1.6f * F, gap = 0.4f * F, spacing = 1.0f * F;
  float row_w = 0, name_w = 0;
  for (const Series& s : panel.series) {
    const float w = textWidth(regular, F, s.name);
    name_w = std::max(name_w, w);
    row_w += swatch + gap + w + spacing;
  }
  row_w -= spacing;
  const float y_label_end = x0 + 0.2f * F + textWidth(regular, F, axisTitle(panel.y)) + F;
  const float title_w = panel.title.empty() ? 0 : textWidth(bold, F, panel.title);
  const float title_end = panel.title.empty() ? y_label_end : 0.5f * (left + right) + 0.5f * title_w + F;
  auto entryColor = [&](std::size_t k) {
    return toImColor(panel.series[k].color.value_or(paletteColor(color_offset + static_cast<int>(k))));
  };
  if (right - row_w >= std::max(y_label_end, title_end)) {
    float x = right - row_w;
    const float cy = y0 + 0.3f * F + 0.5f * F;
    for (std::size_t k = 0; k < panel.series.size(); ++k) {
      dl->AddLine(ImVec2(x, cy + 0.5f), ImVec2(x + swatch, cy + 0.5f), entryColor(k), thickness * 1.3f);
      x += swatch + gap;
      text(dl, regular, F, x, y0 + 0.3f * F, 0, 0, ink, panel.series[k].name);
      x += textWidth(regular, F, panel.series[k].name) + spacing;
    }
    return;
  }
  const float row = 1.25f * F, pad = 0.5f * F;
  const float lw = pad + swatch + gap + name_w + pad, lh = pad * 2 + row * static_cast<float>(panel.series.size());
  const float m = 0.5f * F;
  const ImVec2 corners[4] = {{right - m - lw, top + m}, {left + m, top + m}, {right - m - lw, bottom - m - lh},
                             {left + m, bottom - m - lh}};
  int best = 0;
  long best_count = -1;
  for (int c = 0; c < 4; ++c) {
    long count = 0;
    for (const Series& s : panel.series)
      for (std::size_t i = 0, n = std::min(s.x.size(), s.y.size()); i < n; ++i) {
        const float x = px(s.x[i]), y = py(s.y[i]);
        count += x >= corners[c].x && x <= corners[c].x + lw && y >= corners[c].y && y <= corners[c].y + lh;
      }
    if (best_count < 0 || count < best_count) best = c, best_count = count;
  }
  const ImVec2 o = corners[best];
  dl->AddRectFilled(o, ImVec2(o.x + lw, o.y + lh), IM_COL32(255, 255, 255, 235), 0.2f * F);
  dl->AddRect(o, ImVec2(o.x + lw, o.y + lh), IM_COL32(170, 170, 170, 255), 0.2f * F);
  for (std::size_t k = 0; k < panel.series.size(); ++k) {
    const float cy = o.y + pad + row * (static_cast<float>(k) + 0.5f);
    dl->AddLine(ImVec2(o.x + pad, cy), ImVec2(o.x + pad + swatch, cy), entryColor(k), thickness * 1.3f);
    text(dl, regular, F, o.x + pad + swatch + gap, cy, 0, 0.5f, ink, panel.series[k].name);
  }
}

}  // namespace

void drawPlot(const Overlay& overlay, ImDrawList* dl, const Plot& plot, int width, int height, float F) {
  const float W = static_cast<float>(width), H = static_cast<float>(height);
  dl->AddRectFilled(ImVec2(0, 0), ImVec2(W, H), IM_COL32(246, 247, 249, 255));
  float y = 0.4f * F;
  if (!plot.title.empty()) {
    const float size = 1.25f * F;
    text(dl, overlay.font(FontStyle::Bold, size), size, W / 2, y, 0.5f, 0, IM_COL32(20, 20, 20, 255), plot.title);
    y += 1.7f * size;
  }
  const std::size_t n = plot.panels.size();
  if (n == 0) return;
  const float panel_h = (H - y - 0.3f * F) / static_cast<float>(n);
  int color_offset = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const float top = y + panel_h * static_cast<float>(i);
    drawPanel(overlay, dl, plot.panels[i], 0.6f * F, top, W - 0.2f * F, top + panel_h, F, color_offset);
    color_offset += static_cast<int>(plot.panels[i].series.size());
  }
}

}  // namespace rs::render
