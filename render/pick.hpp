// Picking: which body of a scene is under a pixel of a camera's image (a ray cast against
// every body's triangles, nearest hit first).
#pragma once

#include "render/camera.hpp"
#include "render/scene.hpp"

namespace rs::render {

/// Index into scene.bodies of the nearest body hit by the ray through pixel (x, y) (from the
/// image's top-left corner) of a width × height image seen by `camera`, or -1 when none is.
int pickBody(const Scene& scene, const Camera& camera, int width, int height, float x, float y);

}  // namespace rs::render
