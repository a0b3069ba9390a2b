// Line plots as API-free data (series, axes, panels), and the tick rule they are drawn with.
// Renderer::renderPlot draws them with Dear ImGui's draw lists into the offscreen context,
// so plots and on-screen labels share one look.
#pragma once

#include "render/math.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rs::render {

/// One curve: y against x, same length.
struct Series {
  std::string name;              ///< legend entry
  std::vector<double> x;         ///< abscissae
  std::vector<double> y;         ///< ordinates (NaN leaves a gap)
  std::optional<Color> color;    ///< unset: the next colour of the palette
};

/// An axis: its label, its unit and, optionally, a fixed range.
struct Axis {
  std::string label;             ///< quantity ("t", "joint angle")
  std::string unit;              ///< shown as "label [unit]"; empty for none
  std::optional<double> min;     ///< unset: from the data, rounded out to a tick
  std::optional<double> max;     ///< unset: from the data, rounded out to a tick
};

/// One set of axes with its curves.
struct Panel {
  std::string title;             ///< above the panel; may be empty
  Axis x;                        ///< horizontal axis
  Axis y;                        ///< vertical axis
  std::vector<Series> series;    ///< curves
  bool legend = true;            ///< draw the legend box (top right, inside the axes)
};

/// A figure: a title and one or more panels stacked top to bottom sharing the width.
struct Plot {
  std::string title;             ///< figure title
  std::vector<Panel> panels;     ///< at least one
};

/// Tick positions for an axis range.
struct Ticks {
  double lo = 0;                 ///< axis start (a multiple of step when rounded out)
  double hi = 1;                 ///< axis end
  double step = 0.1;             ///< spacing: 1, 2 or 5 times a power of ten
  std::vector<double> values;    ///< ticks within [lo, hi]
};

/// "Nice" ticks for data in [lo, hi]: a step of 1, 2 or 5 × 10^k giving about `target`
/// intervals; when `round_out`, the range is widened to the enclosing multiples of the step.
/// A degenerate range (lo = hi) is widened around its value first.
Ticks niceTicks(double lo, double hi, int target = 6, bool round_out = true);

/// A tick value printed with as many decimals as the step needs ("0.25", "-1.5", "1e+06").
std::string tickLabel(double value, double step);

/// "label [unit]", or the label alone when the unit is empty.
std::string axisTitle(const Axis& axis);

/// The i-th colour of the plot palette (colour-blind safe, cycling).
Color paletteColor(int index);

}  // namespace rs::render
