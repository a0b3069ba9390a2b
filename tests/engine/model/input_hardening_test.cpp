// Bad input the readers must refuse with file:line rather than pass on: invalid UTF-8 (which
// would break `info --json`), coordinates beyond ±1e6 m, modules nested past 100 levels, an
// empty file (reported without a line, there being none); and a module file included many
// times, which is read once. And the YAML document every reader walks (yaml_doc.hpp): aliases,
// NUL bytes, second documents, nulls and marks.
#include "engine/exchange/urdf_import.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/model/text_check.hpp"
#include "engine/model/yaml_doc.hpp"

#include "../../test_util.hpp"

#include <gtest/gtest.h>

#include <optional>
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

using yamlutil::Document;
using yamlutil::Node;
using yamlutil::ParseError;

// The ParseError of parsing `text`, or nullopt when it parses.
std::optional<ParseError> parseError(const std::string& text) {
  try {
    Document::parse(text);
  } catch (const ParseError& e) {
    return e;
  }
  return std::nullopt;
}

TEST(YamlDocument, AnAliasIsTheNodeItsAnchorNames) {
  const Document d = Document::parse("a: &p [1, 2, 3]\nb: *p\n");
  const Node b = d.root()["b"];
  ASSERT_TRUE(b.isSequence());
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[2].scalar(), "3");
  EXPECT_EQ(b.line(), 1);  // the anchored node's mark, where it was written
}

TEST(YamlDocument, ABillionLaughsOfAliasesIsHeldWithoutExpandingIt) {
  // Ten levels of nine aliases each stand for 9^10 ≈ 3.5e9 leaves; the document holds 91 items.
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 10; ++i) {
    const std::string prev = "*l" + std::to_string(i - 1);
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [" + prev;
    for (int k = 1; k < 9; ++k) text += ", " + prev;
    text += "]\n";
  }
  const Document d = Document::parse(text);
  Node n = d.root()["l10"];
  for (int i = 0; i <= 10; ++i) n = n[8];  // l10 → l9 → … → l0 → x
  EXPECT_EQ(n.scalar(), "x");
}

TEST(YamlDocument, AnAliasOfAnUnknownAnchorOrOfItsOwnCollectionIsRefusedAtItsLine) {
  const auto unknown = parseError("a: 1\nb: *nowhere\n");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->line, 2);
  EXPECT_NE(std::string(unknown->what()).find("'*nowhere'"), std::string::npos) << unknown->what();
  const auto inside = parseError("a: &loop\n  b: *loop\n");
  ASSERT_TRUE(inside);
  EXPECT_EQ(inside->line, 2);
  EXPECT_NE(std::string(inside->what()).find("inside the collection"), std::string::npos) << inside->what();
}

TEST(YamlDocument, ASecondDocumentIsRefusedAtItsLine) {
  const auto e = parseError("module: a\n---\nmodule: b\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line, 2);
  EXPECT_FALSE(parseError("---\nmodule: a\n...\n"));  // one document, with its markers
}

TEST(YamlDocument, ANulByteIsRefusedAtItsLineAndColumnNotTakenForTheEnd) {
  // libfyaml would stop reading at the NUL and see an empty file.
  const auto e = parseError(std::string("module: a\n# com\0ment\nlinks: []\n", 30));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->line, 2);
  EXPECT_EQ(e->column, 6);
}

TEST(YamlDocument, NullIsTheUnquotedNullWordsOrNothing) {
  const Document d = Document::parse("a: ~\nb: null\nc:\nd: 'null'\ne: \"\"\nf: Nil\n");
  const Node r = d.root();
  for (const char* k : {"a", "b", "c"}) EXPECT_TRUE(r[k].isNull()) << k;
  for (const char* k : {"d", "e", "f"}) EXPECT_TRUE(r[k].isScalar()) << k;
  EXPECT_EQ(r["e"].scalar(), "");
  EXPECT_FALSE(r["missing"]);
  EXPECT_TRUE(Document::parse("# only a comment\n").root().isNull());
}

TEST(YamlDocument, MarksAreOneBasedAndAQuotedScalarStartsAtItsQuote) {
  const std::string text = "links:\n  - {name: \"b\", mass: 2}\n";
  const Document d = Document::parse(text);
  const Node item = d.root()["links"][0];
  EXPECT_EQ(item.line(), 2);
  EXPECT_EQ(item.column(), 5);  // the '{'
  const Node name = item["name"];
  EXPECT_TRUE(name.quoted());
  EXPECT_EQ(name.column(), 12);
  EXPECT_EQ(text[name.offset()], '"');
  EXPECT_FALSE(item["mass"].quoted());
}

TEST(YamlDocument, ASyntaxErrorCarriesTheParsersLineAndColumn) {
  const auto e = parseError("a: [1, 2\nb: 3\n");
  ASSERT_TRUE(e);
  EXPECT_GE(e->line, 1);
  EXPECT_GE(e->column, 1);
}

}  // namespace
}  // namespace rs
