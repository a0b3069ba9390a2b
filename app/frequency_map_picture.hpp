// The frequency map (engine/solve/frequency_map.hpp) drawn as the workspace's sections are: the
// section through the base axis seen square on (orthographic, x radial to the right, z up, axis
// scales in metres), each pose's point a square coloured by its first natural frequency on a
// continuous colour scale (viridis, low = dark) with a labelled bar in Hz, the softest and the
// stiffest pose marked and labelled, the base axis dashed, and the robot at the softest pose as
// a grey ghost behind the points.
#pragma once

#include "engine/model/graph.hpp"
#include "engine/solve/frequency_map.hpp"
#include "render/image.hpp"

#include <string>
#include <vector>

namespace rs::render {
class Renderer;
}

namespace rs::app {

/// The picture, width × height, titled `title` over a line naming the joints stepped, the grid and
/// the point. Needs a current GL context for `renderer`; mesh problems are appended to `warnings`
/// (the procedural shape stands in).
render::Image frequencyMapImage(const FlatGraph& graph, const Model& model, const FrequencyMap& map,
                                render::Renderer& renderer, int width, int height, const std::string& title,
                                std::vector<Diagnostic>& warnings);

/// A coordinate's value for people: degrees for a revolute joint, mm for a slider ("30°", "12.5 mm").
std::string jointValueText(const Model& model, int coordinate, double value);

/// "base/L 30.0°, base/U −12.5°": the stepped joints' values at a pose, in degrees (revolute) or mm.
std::string frequencyMapPoseText(const Model& model, const FrequencyMap& map, int pose);

}  // namespace rs::app
