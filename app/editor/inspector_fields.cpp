// The inspector's fields, checked as typed (see inspector_fields.hpp).
#include "app/editor/inspector_fields.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

namespace rs::app::editor {

std::string formatNumber(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string formatVector(const Vec3& v) {
  return formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z());
}

namespace {

/// Parses a whole number from typed text; nullopt when it is not one.
std::optional<double> parseNumber(const std::string& text) {
  std::istringstream s(text);
  double v;
  if (!(s >> v)) return std::nullopt;
  s >> std::ws;
  if (!s.eof()) return std::nullopt;
  return v;
}

/// Three numbers separated by commas or spaces; nullopt otherwise.
std::optional<Vec3> parseVector(std::string text) {
  std::replace(text.begin(), text.end(), ',', ' ');
  std::istringstream s(text);
  Vec3 v;
  if (!(s >> v.x() >> v.y() >> v.z())) return std::nullopt;
  s >> std::ws;
  if (!s.eof()) return std::nullopt;
  return v;
}

}  // namespace

bool InspectorFields::numberField(const char* label, const std::string& name, double current, const std::string& unit,
                                  const std::function<std::string(double)>& validate,
                                  const std::function<void(double)>& apply) {
  FieldState& f = fields_[name];
  if (!f.active && f.error.empty()) f.text = formatNumber(current);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s", f.text.c_str());
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  ImGui::InputText(label, buf, sizeof buf, ImGuiInputTextFlags_AutoSelectAll | ImGuiInputTextFlags_CharsScientific);
  f.active = ImGui::IsItemActive();
  const bool done = ImGui::IsItemDeactivated();
  f.text = buf;
  record_(name, f.text);
  if (!unit.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s", unit.c_str());
  }
  // Validate as typed.
  if (f.active || done) {
    const std::optional<double> v = parseNumber(f.text);
    f.error = !v ? "'" + f.text + "' is not a number" : validate(*v);
  }
  bool applied = false;
  if (done) {
    const std::optional<double> v = parseNumber(f.text);
    if (!f.error.empty()) {
      status_(std::string(label) + " refused: " + f.error + " (not applied)", true);
    } else if (v && *v != current) {
      last_refusal_.clear();
      apply(*v);
      if (!last_refusal_.empty()) f.error = last_refusal_;  // the edited scene would not compile
      else applied = true;
    }
    if (f.error.empty()) f.text = formatNumber(applied ? *v : current);
  }
  if (!f.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.80f, 0.10f, 0.08f, 1));
    ImGui::TextWrapped("%s", f.error.c_str());
    ImGui::PopStyleColor();
    record_(name + "/error", f.error);
    if (!f.active && !done && ImGui::IsMouseClicked(0)) f.error.clear();  // refused value dropped
  }
  return applied;
}

bool InspectorFields::textEdit(const char* label, const std::string& name, const std::string& current,
                               const std::string& unit, const std::function<std::string(const std::string&)>& validate,
                               const std::function<void(const std::string&)>& apply) {
  FieldState& f = fields_[name];
  if (!f.active && f.error.empty()) f.text = current;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s", f.text.c_str());
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  ImGui::InputText(label, buf, sizeof buf, ImGuiInputTextFlags_AutoSelectAll);
  f.active = ImGui::IsItemActive();
  const bool done = ImGui::IsItemDeactivated();
  f.text = buf;
  record_(name, f.text);
  if (!unit.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s", unit.c_str());
  }
  if (f.active || done) f.error = validate(f.text);  // validate as typed
  bool applied = false;
  if (done) {
    if (!f.error.empty()) {
      status_(std::string(label) + " refused: " + f.error + " (not applied)", true);
    } else if (f.text != current) {
      last_refusal_.clear();
      apply(f.text);
      if (!last_refusal_.empty()) f.error = last_refusal_;  // the scene would not compile
      else applied = true;
    }
  }
  if (!f.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.80f, 0.10f, 0.08f, 1));
    ImGui::TextWrapped("%s", f.error.c_str());
    ImGui::PopStyleColor();
    record_(name + "/error", f.error);
    if (!f.active && !done && ImGui::IsMouseClicked(0)) f.error.clear();  // refused value dropped
  }
  return applied;
}

bool InspectorFields::vectorField(const char* label, const std::string& name, const Vec3& current, const std::string& unit,
                                  const std::function<std::string(const Vec3&)>& validate,
                                  const std::function<void(const Vec3&)>& apply) {
  const std::string now = formatVector(current);
  return textEdit(label, name, now, unit,
                  [&](const std::string& t) {
                    const std::optional<Vec3> v = parseVector(t);
                    if (!v) return "'" + t + "' is not three numbers (x, y, z)";
                    if (!v->allFinite()) return std::string("must be finite");
                    return validate(*v);
                  },
                  [&](const std::string& t) {
                    const Vec3 v = *parseVector(t);
                    if (formatVector(v) != now) apply(v);
                  });
}

bool InspectorFields::comboField(const char* label, const std::string& name, const std::vector<std::string>& options,
                                 int current, const std::function<void(int)>& apply) {
  bool applied = false;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  const std::string shown_text = current >= 0 && current < int(options.size()) ? options[std::size_t(current)] : "";
  if (ImGui::BeginCombo(label, shown_text.c_str())) {
    record_(name, shown_text);
    for (int i = 0; i < int(options.size()); ++i) {
      if (ImGui::Selectable(options[std::size_t(i)].c_str(), i == current) && i != current) {
        last_refusal_.clear();
        apply(i);
        applied = last_refusal_.empty();
        if (!applied) fields_[name].error = last_refusal_;
        else fields_[name].error.clear();
      }
      record_(name + "/" + options[std::size_t(i)], options[std::size_t(i)]);
    }
    ImGui::EndCombo();
  } else {
    record_(name, shown_text);
  }
  const std::string& error = fields_[name].error;
  if (!error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.80f, 0.10f, 0.08f, 1));
    ImGui::TextWrapped("%s", error.c_str());
    ImGui::PopStyleColor();
    record_(name + "/error", error);
  }
  return applied;
}

bool InspectorFields::checkField(const char* label, const std::string& name, bool current,
                                 const std::function<void(bool)>& apply) {
  bool v = current;
  const bool clicked = ImGui::Checkbox(label, &v);
  record_(name, current ? "on" : "off");
  if (clicked && v != current) {
    last_refusal_.clear();
    apply(v);
    return last_refusal_.empty();
  }
  return false;
}
}  // namespace rs::app::editor
