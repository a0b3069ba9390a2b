// Comment-preserving rewrite of a YAML file: a three-way merge of the file's own text with
// two emissions of its content by the same emitter, before and after an edit. Internal to the
// engine (the saver, engine/model/scene_save.cpp); knows nothing of scenes.
#pragma once

#include <string>

namespace rs {

/// The text of `original` changed as `emitted_old` changes into `emitted_new`: the two
/// emissions are diffed structurally (sequence items that are maps matched by `name`, else by
/// index; flow collections patched in place only when their keys and lengths stay), and each
/// change is applied at its place in `original`: a changed scalar replaces only that scalar's
/// text; added keys and items are inserted after their predecessor at the original's
/// indentation; removed ones are deleted with their lines; anything the original writes
/// differently re-emits the smallest enclosing element that exists there. Comments and layout
/// outside the changed elements stay byte for byte; equal emissions return `original` as it
/// is. Throws std::runtime_error when one of the texts is not YAML.
std::string patchYaml(const std::string& original, const std::string& emitted_old, const std::string& emitted_new);

}  // namespace rs
