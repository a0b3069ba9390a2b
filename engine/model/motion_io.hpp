// Motion files: a CSV of time and joint positions (fitted by a C2 spline), or a YAML profile
// of point-to-point segments (quintic time scaling). Errors name file, line, column and the
// column or segment; a motion is returned whole or not at all (SceneError).
//
// CSV: a header `t,NAME,NAME_deg,...` (a `_deg` suffix means degrees), then one row per
// sample with strictly increasing t [s]; `#` starts a comment line.
// YAML: {joints: [NAME...], start: [...] | start_deg: [...],
//        segments: [{to: [...] | to_deg: [...], duration: T}, ...]}
#pragma once

#include "engine/model/graph.hpp"
#include "engine/solve/motion.hpp"

#include <string>

namespace rs {

/// Reads a sampled motion from a CSV file. Throws SceneError.
Motion loadMotionCsv(const std::string& path);

/// Reads a point-to-point profile from a YAML file. Throws SceneError.
Motion loadMotionProfile(const std::string& path);

/// Reads a motion file by its extension: `.csv` samples, otherwise a YAML profile.
Motion loadMotionFile(const std::string& path);

/// The motion a scene names (`motions:`), or its first when `name` is empty. Throws
/// SceneError naming the scene when it has no such motion (with a did-you-mean hint).
Motion loadSceneMotion(const Scene& scene, const std::string& name);

}  // namespace rs
