// Motion files: a CSV of time and joint positions (fitted by a C2 spline), or a YAML profile
// of point-to-point segments (quintic time scaling). Errors name file, line, column and the
// column or segment; a motion is returned whole or not at all (SceneError).
//
// CSV: a header `t,NAME,NAME_deg,...` (a `_deg` suffix means degrees), then one row per
// sample with strictly increasing t [s]; `#` starts a comment line.
// YAML: {joints: [NAME...], start: [...] | start_deg: [...],
//        segments: [{to: [...] | to_deg: [...], duration: T}, ...]}
//
// Joint names are full names ("base/U"). When an edit renames joints, renameJointsInMotionText
// rewrites exactly those names in a file's text (header columns, `joints:` items) and leaves
// every other byte, comments included, as it was.
#pragma once

#include "engine/model/graph.hpp"
#include "engine/solve/motion.hpp"

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace rs {

/// Reads a sampled motion from a CSV file. Throws SceneError.
Motion loadMotionCsv(const std::string& path);

/// Reads a point-to-point profile from a YAML file. Throws SceneError.
Motion loadMotionProfile(const std::string& path);

/// Reads a motion file by its extension: `.csv` samples, otherwise a YAML profile.
Motion loadMotionFile(const std::string& path);

/// Whether a motion file is a CSV of samples (by its `.csv` extension) rather than a profile.
bool isMotionCsv(const std::string& path);

/// Reads a motion from a file's text; `path` names it in errors and in the joint marks.
/// Throws SceneError.
Motion parseMotionText(const std::string& text, bool is_csv, const std::string& path);

/// A joint name as a motion file writes it.
struct MotionJointName {
  std::string name;         ///< the full joint name (a CSV column without its `_deg` suffix)
  SourceMark mark;          ///< where it is written (file, line, column)
  std::size_t offset = 0;   ///< its first byte in the text (inside the quotes of a quoted YAML name)
  std::size_t length = 0;   ///< its length in the text
};

/// The joint names a motion file's text writes, in column order: the CSV header's columns
/// after `t`, or the profile's `joints:` items. Throws SceneError when the text shows none.
std::vector<MotionJointName> motionJointNames(const std::string& text, bool is_csv, const std::string& path);

/// The text with every joint name that `renames` maps (old full name → new) replaced where the
/// file names its joints (CSV header columns, `_deg` kept; profile `joints:` items), every other
/// byte unchanged. A new profile name that YAML would misread unquoted is written quoted.
/// Throws SceneError (at the name) when a name cannot be rewritten: a quoted name with escapes,
/// or a CSV column name with a comma.
std::string renameJointsInMotionText(const std::string& text, bool is_csv,
                                     const std::map<std::string, std::string>& renames, const std::string& path = "");

/// The text of a scene's motion: its edited_text when an edit renamed joints in it, else the
/// file's contents. Throws SceneError when the file cannot be read.
std::string sceneMotionText(const Scene::NamedMotion& motion);

/// The motion a scene names (`motions:`), or its first when `name` is empty, from its
/// edited_text when set. Throws SceneError naming the scene when it has no such motion (with a
/// did-you-mean hint), and naming the motion file's line and column for every joint it names
/// that the scene does not have (with a did-you-mean hint).
Motion loadSceneMotion(const Scene& scene, const std::string& name);

}  // namespace rs
