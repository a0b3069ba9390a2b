// Bad input the readers must refuse with file:line rather than pass on: invalid UTF-8 (which
// would break `info --json`), coordinates beyond ±1e6 m, modules nested past 100 levels, an
// empty file (reported without a line, there being none); and a module file included many
// times, which is read once.
#include "engine/exchange/urdf_import.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/model/text_check.hpp"

#include "../../test_util.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rs {
namespace {

// A fresh directory of this test's own, removed at the end.
struct TempDir : test::TempDir {
  TempDir() : test::TempDir("rstation_hardening_") {}
};

// The first diagnostic of loading `path` (a scene), or an empty one when it loads.
Diagnostic firstError(const std::string& path) {
  try {
    loadScene(path);
  } catch (const SceneError& e) {
    return e.diagnostics().front();
  }
  return {};
}

// A one-link scene whose ground link is named `name` and has a port at `xyz`.
std::string oneLinkScene(const std::string& name, const std::string& xyz = "[0, 0, 0]") {
  return "module: m\nground: " + name + "\nlinks:\n  - name: " + name + "\n    ports:\n      - {name: p, xyz: " +
         xyz + "}\n";
}

TEST(TextCheck, FindsTheFirstByteThatIsNotWellFormedUtf8) {
  EXPECT_EQ(firstInvalidUtf8("plain ascii"), std::string_view::npos);
  EXPECT_EQ(firstInvalidUtf8("Gelenk \xC3\xBC \xE2\x82\xAC \xF0\x9F\xA4\x96"), std::string_view::npos);  // ü € 🤖
  EXPECT_EQ(firstInvalidUtf8("ab\xFF"), 2u);                 // never in UTF-8
  EXPECT_EQ(firstInvalidUtf8("a\x80"), 1u);                  // a continuation byte first
  EXPECT_EQ(firstInvalidUtf8("a\xC3"), 1u);                  // cut short by the end
  EXPECT_EQ(firstInvalidUtf8("\xC0\xAF"), 0u);               // overlong '/'
  EXPECT_EQ(firstInvalidUtf8("\xE0\x80\xAF"), 0u);           // overlong, three bytes
  EXPECT_EQ(firstInvalidUtf8("x\xED\xA0\x80"), 1u);          // U+D800, a surrogate
  EXPECT_EQ(firstInvalidUtf8("\xF4\x90\x80\x80"), 0u);       // past U+10FFFF
  EXPECT_EQ(firstInvalidUtf8("\xE2\x82" "A"), 0u);           // a continuation byte missing
}

TEST(InputHardening, InvalidUtf8InALinkNameIsRefusedAtItsLine) {
  TempDir dir;
  const std::string path = dir.write("bad.yaml", oneLinkScene("gr\xFF" "und"));
  const Diagnostic d = firstError(path);
  EXPECT_EQ(d.mark.file, path);
  EXPECT_EQ(d.mark.line, 2);    // "ground: gr?und" comes first
  EXPECT_EQ(d.mark.column, 11);
  EXPECT_NE(d.message.find("invalid UTF-8 (byte 0xFF)"), std::string::npos) << d.str();
}

TEST(InputHardening, AnEscapeOfALoneSurrogateIsRefusedAtItsLine) {
  TempDir dir;
  // The file itself is ASCII; the escape would be the bytes of a lone surrogate, not UTF-8.
  const std::string path =
      dir.write("escape.yaml", oneLinkScene("g") + "joints:\n  - {name: \"j\\uD800\", type: fixed, parent: g.p, child: g}\n");
  const Diagnostic d = firstError(path);
  EXPECT_EQ(d.mark.line, 8) << d.str();
  EXPECT_NE(d.message.find("malformed YAML"), std::string::npos) << d.str();
}

TEST(InputHardening, APortFartherThanAThousandKilometresIsRefused) {
  TempDir dir;
  const Diagnostic d = firstError(dir.write("far.yaml", oneLinkScene("g", "[1e19, 0, 0]")));
  EXPECT_EQ(d.mark.line, 6) << d.str();
  EXPECT_NE(d.message.find("out of range"), std::string::npos) << d.str();
  EXPECT_NE(d.message.find("1e+19"), std::string::npos) << d.str();
  // The limit itself is accepted.
  EXPECT_NO_THROW(loadScene(dir.write("edge.yaml", oneLinkScene("g", "[-1e6, 1e6, 0]"))));
}

TEST(InputHardening, AnEmptyFileIsReportedWithoutALine) {
  TempDir dir;
  const std::string path = dir.write("empty.yaml", "");
  const Diagnostic d = firstError(path);
  EXPECT_EQ(d.mark.file, path);
  EXPECT_EQ(d.mark.line, 0);  // an empty file has no line to point at
  EXPECT_NE(d.message.find("is empty"), std::string::npos) << d.str();
}

TEST(InputHardening, AModuleFileIncludedTenThousandTimesGivesTenThousandModules) {
  TempDir dir;
  dir.write("part.yaml",
            "module: part\nlinks:\n  - name: body\n    ports:\n      - {name: mount}\n"
            "gateways:\n  - {name: mount, port: body.mount}\n");
  std::string scene = "module: top\nground: g\nlinks:\n  - name: g\n    ports:\n";
  constexpr int kCopies = 10000;
  for (int i = 0; i < kCopies; ++i) scene += "      - {name: p" + std::to_string(i) + "}\n";
  scene += "modules:\n";
  for (int i = 0; i < kCopies; ++i) scene += "  - {name: m" + std::to_string(i) + ", file: part.yaml}\n";
  scene += "joints:\n";
  for (int i = 0; i < kCopies; ++i)
    scene += "  - {name: j" + std::to_string(i) + ", type: fixed, parent: g.p" + std::to_string(i) + ", child: m" +
             std::to_string(i) + ".mount}\n";
  const Scene s = loadScene(dir.write("many.yaml", scene));
  ASSERT_EQ(s.top.modules.size(), static_cast<size_t>(kCopies));
  EXPECT_EQ(s.top.modules.back().name, "m9999");
  EXPECT_EQ(s.top.modules.back().links.size(), 1u);
}

TEST(InputHardening, ModulesNestedDeeperThanAHundredLevelsAreRefused) {
  TempDir dir;
  // level k.yaml includes k+1.yaml; the deepest is a plain module.
  auto nested = [&](int levels) {
    for (int k = 0; k < levels; ++k)
      dir.write("level" + std::to_string(k) + ".yaml",
                "module: l" + std::to_string(k) + "\nlinks:\n  - {name: b}\nmodules:\n  - {name: sub, file: level" +
                    std::to_string(k + 1) + ".yaml}\n");
    dir.write("level" + std::to_string(levels) + ".yaml", "module: leaf\nlinks:\n  - {name: b}\n");
    return dir.write("top.yaml", "module: top\nground: g\nlinks:\n  - {name: g}\nmodules:\n  - {name: sub, file: level0.yaml}\n");
  };
  Diagnostic d = firstError(nested(100));  // 101 levels of modules below the top
  EXPECT_NE(d.message.find("modules nest at most 100 deep"), std::string::npos) << d.str();
  EXPECT_NE(d.mark.file.find("level99.yaml"), std::string::npos) << d.str();
  EXPECT_EQ(d.mark.line, 5) << d.str();
  // 100 levels below the top are read (the sub-modules are left unconnected: flatten's own errors).
  try {
    loadScene(nested(99));
  } catch (const SceneError& e) {
    for (const Diagnostic& x : e.diagnostics()) EXPECT_EQ(x.message.find("nest at most"), std::string::npos) << x.str();
  }
}

TEST(InputHardening, AUrdfWithInvalidUtf8IsRefusedAtItsLine) {
  TempDir dir;
  const std::string path = dir.write("bad.urdf", "<robot name=\"r\">\n  <link name=\"b\xE9se\"/>\n</robot>\n");
  try {
    importUrdf(path);
    FAIL() << "a Latin-1 byte in a URDF was accepted";
  } catch (const SceneError& e) {
    const Diagnostic& d = e.diagnostics().front();
    EXPECT_EQ(d.mark.file, path);
    EXPECT_EQ(d.mark.line, 2);
    EXPECT_NE(d.message.find("invalid UTF-8 (byte 0xE9)"), std::string::npos) << d.str();
  }
}

TEST(InputHardening, AUrdfJointOriginAtOneE19MetresIsRefused) {
  TempDir dir;
  const std::string path =
      dir.write("far.urdf",
                "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n"
                "  <joint name=\"j\" type=\"fixed\">\n    <parent link=\"a\"/>\n    <child link=\"b\"/>\n"
                "    <origin xyz=\"1e19 0 0\"/>\n  </joint>\n</robot>\n");
  try {
    importUrdf(path);
    FAIL() << "a joint 1e19 m away was accepted";
  } catch (const SceneError& e) {
    const Diagnostic& d = e.diagnostics().front();
    EXPECT_EQ(d.mark.line, 7) << d.str();
    EXPECT_NE(d.message.find("out of range"), std::string::npos) << d.str();
  }
}

}  // namespace
}  // namespace rs
