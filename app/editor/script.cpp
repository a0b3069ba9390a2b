// Scripted editor input (see script.hpp).
#include "app/editor/script.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

namespace rs::app::editor {

namespace {

/// Frames a missing or hidden widget is waited for before the step fails.
constexpr int kWidgetRetries = 8;
/// Frames `wait` allows a background analysis, with a 2 ms pause each (at least 10 min): a
/// count, not a clock, so a slow machine only waits longer; past it the script fails, naming
/// the line, instead of going on to a confusing failure at the next `expect`.
constexpr int kWaitFrames = 300000;

/// Number of words each verb takes: {fewest, most}.
const std::map<std::string, std::pair<std::size_t, std::size_t>>& verbs() {
  static const std::map<std::string, std::pair<std::size_t, std::size_t>> v = {
      {"click", {1, 5}},  {"double-click", {1, 1}}, {"drag", {3, 5}},   {"scroll", {2, 2}},
      {"key", {1, 1}},    {"type", {1, 1}},         {"set", {2, 2}},    {"slide", {2, 2}},
      {"combo", {2, 2}},  {"menu", {1, 1}},         {"frames", {1, 1}}, {"wait", {0, 0}},
      {"expect", {2, 3}}, {"screenshot", {1, 1}},   {"quit", {0, 0}}};
  return v;
}

/// Splits a line into words; "quoted text" is one word (\" and \\ escape).
std::vector<std::string> words(const std::string& line, const std::string& where) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i >= line.size() || line[i] == '#') break;
    std::string w;
    if (line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '\\' && i + 1 < line.size()) {
          w += line[i + 1];
          i += 2;
        } else if (line[i] == '"') {
          ++i;
          closed = true;
          break;
        } else {
          w += line[i++];
        }
      }
      if (!closed) throw ScriptError(where + ": unterminated quote");
    } else {
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) w += line[i++];
    }
    out.push_back(w);
  }
  return out;
}

/// UTF-8 to code points (invalid bytes pass through as themselves).
std::u32string decodeUtf8(const std::string& s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (n < 0 || i + static_cast<std::size_t>(n) >= s.size() + (n == 0 ? 1 : 0)) {
      out += c;
      ++i;
      continue;
    }
    char32_t cp = n == 0 ? c : n == 1 ? (c & 0x1F) : n == 2 ? (c & 0x0F) : (c & 0x07);
    for (int k = 1; k <= n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out += cp;
    i += static_cast<std::size_t>(n) + 1;
  }
  return out;
}

/// A key combination ("ctrl+shift+z", "enter").
struct KeyCombo {
  bool ctrl = false, shift = false, alt = false;
  int key = -1;
};

std::optional<KeyCombo> parseKey(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  KeyCombo k;
  std::stringstream s(text);
  std::string part;
  static const std::map<std::string, int> named = {
      {"enter", key::Enter},   {"return", key::Enter},   {"escape", key::Escape}, {"esc", key::Escape},
      {"tab", key::Tab},       {"backspace", key::Backspace}, {"delete", key::Delete}, {"insert", key::Insert},
      {"left", key::Left},     {"right", key::Right},    {"up", key::Up},         {"down", key::Down},
      {"pageup", key::PageUp}, {"pagedown", key::PageDown}, {"home", key::Home},   {"end", key::End},
      {"space", key::Space}};
  while (std::getline(s, part, '+')) {
    if (part == "ctrl" || part == "control") {
      k.ctrl = true;
    } else if (part == "shift") {
      k.shift = true;
    } else if (part == "alt") {
      k.alt = true;
    } else if (part.size() == 1 && std::isalpha(static_cast<unsigned char>(part[0]))) {
      k.key = std::toupper(static_cast<unsigned char>(part[0]));
    } else if (part.size() == 1 && std::isdigit(static_cast<unsigned char>(part[0]))) {
      k.key = part[0];
    } else if (auto it = named.find(part); it != named.end()) {
      k.key = it->second;
    } else {
      return std::nullopt;
    }
  }
  if (k.key < 0) return std::nullopt;
  return k;
}

std::optional<double> number(const std::string& s) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size()) return std::nullopt;
    return v;
  } catch (...) {
    return std::nullopt;
  }
}

}  // namespace

std::vector<ScriptCommand> parseScript(const std::string& text, const std::string& file) {
  std::vector<ScriptCommand> out;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string where = file + ":" + std::to_string(n);
    std::vector<std::string> w = words(line, where);
    if (w.empty()) continue;
    ScriptCommand c;
    c.file = file;
    c.line = n;
    c.verb = w.front();
    c.args.assign(w.begin() + 1, w.end());
    const auto it = verbs().find(c.verb);
    if (it == verbs().end()) throw ScriptError(where + ": unknown command '" + c.verb + "'");
    if (c.args.size() < it->second.first || c.args.size() > it->second.second)
      throw ScriptError(where + ": '" + c.verb + "' takes " + std::to_string(it->second.first) +
                        (it->second.first == it->second.second ? "" : " to " + std::to_string(it->second.second)) +
                        " argument(s), got " + std::to_string(c.args.size()));
    if (c.verb == "key" && !parseKey(c.args[0])) throw ScriptError(where + ": unknown key '" + c.args[0] + "'");
    if (c.verb == "frames" && (!number(c.args[0]) || *number(c.args[0]) < 0))
      throw ScriptError(where + ": frames needs a count");
    if (c.verb == "expect") {
      const std::string& how = c.args[1];
      const bool needs_text = how == "contains" || how == "equals";
      if (!needs_text && how != "exists" && how != "missing")
        throw ScriptError(where + ": expect NAME contains|equals TEXT, or expect NAME exists|missing");
      if (needs_text != (c.args.size() == 3)) throw ScriptError(where + ": expect " + how + " needs " +
                                                                (needs_text ? "a text" : "no text"));
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<ScriptCommand> loadScript(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ScriptError(path + ": cannot read the script");
  std::stringstream s;
  s << f.rdbuf();
  return parseScript(s.str(), path);
}

ScriptRunner::ScriptRunner(std::vector<ScriptCommand> commands) : commands_(commands.begin(), commands.end()) {}

void ScriptRunner::fail(const ScriptCommand& c, const std::string& message) {
  failure_ = c.where() + ": " + message;
  commands_.clear();
  steps_.clear();
}

void ScriptRunner::clickSteps(float x, float y, int button, bool ctrl, int clicks) {
  steps_.push_back({[=](FrameInput& held, FrameInput&) {
                      held.mouse_x = x;
                      held.mouse_y = y;
                      held.ctrl = ctrl;
                    },
                    nullptr, 0});
  for (int k = 0; k < clicks; ++k) {
    steps_.push_back({[=](FrameInput& held, FrameInput&) { held.mouse_down[button] = true; }, nullptr, 0});
    steps_.push_back({[=](FrameInput& held, FrameInput&) { held.mouse_down[button] = false; }, nullptr, 0});
  }
  steps_.push_back({[](FrameInput& held, FrameInput&) { held.ctrl = false; }, nullptr, 0});
}

bool ScriptRunner::execute(Editor& editor, const ScriptCommand& c, const ScriptHost& host) {
  const std::vector<std::string>& a = c.args;
  // A widget by name; null while it is missing or hidden (retried a few frames).
  auto find = [&](const std::string& name) -> const WidgetInfo* {
    const WidgetInfo* w = editor.widget(name);
    if (w && w->visible) return w;
    if (w) editor.reveal(name);
    if (++retries_ > kWidgetRetries) {
      std::string near;
      for (const auto& [n, info] : editor.widgets())
        if (n.rfind(name.substr(0, name.find('/') + 1), 0) == 0 && near.size() < 300) near += " \"" + n + "\"";
      fail(c, std::string(w ? "widget \"" + name + "\" stays hidden" : "no widget \"" + name + "\"") +
                  (near.empty() ? "" : "; similar:" + near));
    }
    return nullptr;
  };
  auto expand = [&](std::vector<std::string> lines) {
    std::vector<ScriptCommand> cmds;
    for (const std::string& l : lines) {
      ScriptCommand sub = parseScript(l, c.file).front();
      sub.line = c.line;
      cmds.push_back(std::move(sub));
    }
    commands_.insert(commands_.begin(), cmds.begin(), cmds.end());
  };
  auto quote = [](const std::string& s) {
    std::string q = "\"";
    for (char ch : s) q += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
    return q + "\"";
  };

  if (c.verb == "click" || c.verb == "double-click") {
    const WidgetInfo* w = find(a[0]);
    if (!w) return false;
    float fx = 0.5f, fy = 0.5f;
    int button = 0;
    bool ctrl = false;
    for (std::size_t i = 1; i < a.size(); ++i) {
      if (a[i] == "right") button = 1;
      else if (a[i] == "middle") button = 2;
      else if (a[i] == "ctrl") ctrl = true;
      else if (a[i] == "at" && i + 2 < a.size() && number(a[i + 1]) && number(a[i + 2])) {
        fx = float(*number(a[i + 1]));
        fy = float(*number(a[i + 2]));
        i += 2;
      } else {
        fail(c, "click NAME [at FX FY] [right|middle] [ctrl]: unknown word '" + a[i] + "'");
        return true;
      }
    }
    clickSteps(w->x0 + fx * (w->x1 - w->x0), w->y0 + fy * (w->y1 - w->y0), button, ctrl,
               c.verb == "double-click" ? 2 : 1);
    return true;
  }
  if (c.verb == "drag") {
    const WidgetInfo* w = find(a[0]);
    if (!w) return false;
    const auto dx = number(a[1]), dy = number(a[2]);
    if (!dx || !dy) {
      fail(c, "drag NAME DX DY [right|middle] [shift]");
      return true;
    }
    int button = 0;
    bool shift = false;
    for (std::size_t i = 3; i < a.size(); ++i) {
      if (a[i] == "right") button = 1;
      else if (a[i] == "middle") button = 2;
      else if (a[i] == "shift") shift = true;
      else {
        fail(c, "drag NAME DX DY [right|middle] [shift]: unknown word '" + a[i] + "'");
        return true;
      }
    }
    const float x = 0.5f * (w->x0 + w->x1), y = 0.5f * (w->y0 + w->y1);
    steps_.push_back({[=](FrameInput& held, FrameInput&) {
                        held.mouse_x = x;
                        held.mouse_y = y;
                        held.shift = shift;
                      },
                      nullptr, 0});
    steps_.push_back({[=](FrameInput& held, FrameInput&) { held.mouse_down[button] = true; }, nullptr, 0});
    constexpr int kMoves = 6;
    for (int k = 1; k <= kMoves; ++k)
      steps_.push_back({[=](FrameInput& held, FrameInput&) {
                          held.mouse_x = x + float(*dx) * float(k) / kMoves;
                          held.mouse_y = y + float(*dy) * float(k) / kMoves;
                        },
                        nullptr, 0});
    steps_.push_back({[=](FrameInput& held, FrameInput&) {
                        held.mouse_down[button] = false;
                        held.shift = false;
                      },
                      nullptr, 0});
    return true;
  }
  if (c.verb == "scroll") {
    const WidgetInfo* w = find(a[0]);
    if (!w) return false;
    const auto amount = number(a[1]);
    if (!amount) {
      fail(c, "scroll NAME AMOUNT");
      return true;
    }
    const float x = 0.5f * (w->x0 + w->x1), y = 0.5f * (w->y0 + w->y1);
    steps_.push_back({[=](FrameInput& held, FrameInput&) {
                        held.mouse_x = x;
                        held.mouse_y = y;
                      },
                      nullptr, 0});
    steps_.push_back({[=](FrameInput&, FrameInput& now) { now.wheel = float(*amount); }, nullptr, 0});
    return true;
  }
  if (c.verb == "key") {
    const KeyCombo k = *parseKey(a[0]);
    steps_.push_back({[=](FrameInput& held, FrameInput&) {
                        held.ctrl = k.ctrl;
                        held.shift = k.shift;
                        held.alt = k.alt;
                        held.keys_down = {k.key};
                      },
                      nullptr, 0});
    steps_.push_back({[](FrameInput& held, FrameInput&) {
                        held.keys_down.clear();
                        held.ctrl = held.shift = held.alt = false;
                      },
                      nullptr, 0});
    return true;
  }
  if (c.verb == "type") {
    const std::u32string text = decodeUtf8(a[0]);
    steps_.push_back({[=](FrameInput&, FrameInput& now) { now.text = text; }, nullptr, 0});
    return true;
  }
  if (c.verb == "set") {
    expand({"click " + quote(a[0]), "key ctrl+a", "type " + quote(a[1]), "key enter", "frames 1"});
    return true;
  }
  if (c.verb == "slide") {
    expand({"click " + quote(a[0]) + " ctrl", "frames 1", "key ctrl+a", "type " + quote(a[1]), "key enter",
            "frames 1"});
    return true;
  }
  if (c.verb == "combo") {
    expand({"click " + quote(a[0]), "frames 1", "click " + quote(a[0] + "/" + a[1]), "frames 1"});
    return true;
  }
  if (c.verb == "menu") {
    std::vector<std::string> parts;
    std::stringstream s(a[0]);
    std::string p;
    while (std::getline(s, p, '/')) parts.push_back(p);
    std::vector<std::string> lines;
    std::string path = "Menu";
    for (std::size_t i = 0; i < parts.size(); ++i) {
      path += "/" + parts[i];
      lines.push_back("click " + quote(path));
      lines.push_back("frames 1");
    }
    expand(lines);
    return true;
  }
  if (c.verb == "frames") {
    for (int k = 0, n = int(*number(a[0])); k < n; ++k) steps_.push_back({[](FrameInput&, FrameInput&) {}, nullptr, 0});
    return true;
  }
  if (c.verb == "wait") {
    steps_.push_back({[](FrameInput&, FrameInput&) { std::this_thread::sleep_for(std::chrono::milliseconds(2)); },
                      [&editor] { return !editor.busy(); }, kWaitFrames,
                      c.where() + ": wait: the background analysis did not finish within " +
                          std::to_string(kWaitFrames) + " frames"});
    steps_.push_back({[](FrameInput&, FrameInput&) {}, nullptr, 0});  // one frame to show the result
    return true;
  }
  if (c.verb == "expect") {
    const WidgetInfo* w = editor.widget(a[0]);
    const std::string& how = a[1];
    if (how == "missing") {
      if (w) fail(c, "expected no widget \"" + a[0] + "\", but it shows \"" + w->text + "\"");
      else ++met_;
      return true;
    }
    if (!w) {
      // A widget may appear a frame or two late (a popup, a panel after an analysis).
      if (++retries_ <= kWidgetRetries) return false;
      fail(c, "expected a widget \"" + a[0] + "\", there is none");
      return true;
    }
    if (how == "exists" || (how == "contains" && w->text.find(a[2]) != std::string::npos) ||
        (how == "equals" && w->text == a[2]))
      ++met_;
    else
      fail(c, "expected \"" + a[0] + "\" to " + (how == "contains" ? "contain" : "equal") + " \"" + a[2] +
                  "\", it shows \"" + w->text + "\"");
    return true;
  }
  if (c.verb == "screenshot") {
    if (host.screenshot) {
      try {
        host.screenshot(a[0]);
      } catch (const std::exception& e) {
        fail(c, std::string("screenshot: ") + e.what());
      }
    }
    return true;
  }
  if (c.verb == "quit") {
    editor.requestQuit();
    steps_.push_back({[](FrameInput&, FrameInput&) {}, nullptr, 0});
    return true;
  }
  fail(c, "unknown command '" + c.verb + "'");
  return true;
}

bool ScriptRunner::next(Editor& editor, FrameInput& input, const ScriptHost& host) {
  while (failure_.empty()) {
    if (!steps_.empty()) {
      Step& s = steps_.front();
      FrameInput now;
      s.apply(held_, now);
      input = held_;
      input.wheel = now.wheel;
      input.text = now.text;
      if (s.until && !s.until()) {
        if (--s.limit > 0) return true;  // repeat this step next frame
        if (!s.on_limit.empty()) {
          failure_ = s.on_limit;
          commands_.clear();
          steps_.clear();
          return false;
        }
      }
      steps_.pop_front();
      return true;
    }
    if (commands_.empty()) return false;
    const ScriptCommand c = commands_.front();
    commands_.pop_front();
    if (!execute(editor, c, host)) {
      // Not ready: try again after an idle frame.
      if (!failure_.empty()) return false;
      commands_.push_front(c);
      input = held_;
      return true;
    }
    retries_ = 0;
  }
  return false;
}

}  // namespace rs::app::editor
