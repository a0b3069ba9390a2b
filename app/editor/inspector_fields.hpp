// The inspector's fields, checked as the designer types: a number, a text, a vector
// ("x, y, z"), a combo and a check box. Each registers itself under its widget name with the
// text it shows; a value refused (by the field's own check, or by the document when the edit
// was applied) is shown beside the field as "<name>/error" and said in the status bar, and
// nothing is applied. A value is applied only when the field is left (or the choice made) and
// it differs from the current one. Also the number format every field shows (formatNumber).
// ImGui stays inside inspector_fields.cpp.
#pragma once

#include "engine/lie/se3.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rs::app::editor {

/// A number as typed in a field: up to 6 significant digits, no trailing zeros ("%.6g").
std::string formatNumber(double v);

/// "x, y, z" as typed in a vector field (each as formatNumber).
std::string formatVector(const Vec3& v);

/// The state of the inspector's fields (see the header comment): what each is being typed to.
class InspectorFields {
 public:
  /// Registers the last ImGui item under a widget name with the text it shows.
  using Record = std::function<void(const std::string& name, std::string text)>;
  /// Sets the status bar's message (error: drawn in red).
  using Status = std::function<void(std::string text, bool error)>;

  /// Fields registering their widgets through `record`, saying refusals through `status`.
  InspectorFields(Record record, Status status) : record_(std::move(record)), status_(std::move(status)) {}

  /// A number field showing `current` in `unit`; `validate` gives "" for an acceptable value,
  /// else the reason; `apply` is called with a new acceptable value when the field is left.
  /// True when a value was applied (and the document did not refuse it).
  bool numberField(const char* label, const std::string& name, double current, const std::string& unit,
                   const std::function<std::string(double)>& validate, const std::function<void(double)>& apply);
  /// A text field, as numberField.
  bool textEdit(const char* label, const std::string& name, const std::string& current, const std::string& unit,
                const std::function<std::string(const std::string&)>& validate,
                const std::function<void(const std::string&)>& apply);
  /// Three numbers "x, y, z" (finite), as numberField.
  bool vectorField(const char* label, const std::string& name, const Vec3& current, const std::string& unit,
                   const std::function<std::string(const Vec3&)>& validate, const std::function<void(const Vec3&)>& apply);
  /// A combo over `options` (each registered as "<name>/<option>"); `apply` gets the index chosen.
  bool comboField(const char* label, const std::string& name, const std::vector<std::string>& options, int current,
                  const std::function<void(int)>& apply);
  /// A check box (registered "on" / "off").
  bool checkField(const char* label, const std::string& name, bool current, const std::function<void(bool)>& apply);

  /// Why the edit an `apply` just made was refused ("" when it was applied): the field shows it.
  void refuse(std::string why) { last_refusal_ = std::move(why); }
  /// Forgets what every field is being typed to (the selection or the document changed).
  void clear() { fields_.clear(); }

 private:
  /// A text field being edited: what is typed, and why it is refused.
  struct FieldState {
    std::string text;    ///< the field's text
    std::string error;   ///< "" when the typed value is acceptable
    bool active = false; ///< being edited
  };

  Record record_;
  Status status_;
  std::map<std::string, FieldState> fields_;
  std::string last_refusal_;  ///< why the last apply was refused ("" when it was applied)
};

}  // namespace rs::app::editor
