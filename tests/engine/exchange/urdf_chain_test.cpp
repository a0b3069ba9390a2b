// A URDF that is one long chain of links: imported without recursion (a recursive walk
// overflowed the stack at about 75,000 links), with the chain's end as the flange; and the
// MJCF exporter, which nests one body in the next, writes such a chain whole.
#include "engine/exchange/mjcf_export.hpp"
#include "engine/exchange/urdf_import.hpp"
#include "engine/format/model.hpp"
#include "exchange_test_util.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace rs {
namespace {

// A chain of `links` links l0 … l(n−1), each hanging from the one before by a revolute joint
// 0.1 m along x; each link 1 kg with a small positive inertia.
std::string writeChainUrdf(const std::string& name, int links) {
  const std::string path = rs::testing::scratchDir("urdf_chain") + "/" + name;
  std::ofstream out(path);
  out << "<robot name=\"chain\">\n";
  for (int i = 0; i < links; ++i)
    out << "<link name=\"l" << i << "\"><inertial><mass value=\"1\"/>"
        << "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
  for (int i = 1; i < links; ++i)
    out << "<joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"l" << i - 1 << "\"/><child link=\"l" << i
        << "\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  out << "</robot>\n";
  return path;
}

TEST(UrdfChain, AHundredThousandLinkChainImportsWithItsLastLinkAsTheFlange) {
  constexpr int kLinks = 100000;
  UrdfImportNotes notes;
  const Scene scene = importUrdf(writeChainUrdf("chain100k.urdf", kLinks), {}, &notes);
  EXPECT_EQ(scene.top.links.size(), static_cast<size_t>(kLinks));
  EXPECT_EQ(scene.top.joints.size(), static_cast<size_t>(kLinks - 1));
  EXPECT_EQ(scene.ground, "l0");
  EXPECT_EQ(notes.flange, "l99999");
  const FlatGraph graph = flatten(scene);
  EXPECT_EQ(graph.joints.size(), static_cast<size_t>(kLinks - 1));
}

TEST(UrdfChain, ATwoThousandLinkChainExportsToMjcfAsBodiesNestedTwoThousandDeep) {
  constexpr int kLinks = 2000;
  const Scene scene = importUrdf(writeChainUrdf("chain2k.urdf", kLinks));
  const FlatGraph graph = flatten(scene);
  const Model model = compile(graph);
  ExportOptions options;
  options.name = "chain";
  ExportReport report;
  const std::string xml = exportMjcf(model, graph, options, report);
  // Every moving link is a body, each opened inside the one before and closed after it.
  size_t opened = 0, closed = 0;
  for (size_t at = xml.find("<body"); at != std::string::npos; at = xml.find("<body", at + 1)) ++opened;
  for (size_t at = xml.find("</body>"); at != std::string::npos; at = xml.find("</body>", at + 1)) ++closed;
  EXPECT_EQ(opened, static_cast<size_t>(kLinks - 1));
  EXPECT_EQ(closed, opened);
  const size_t last = xml.find("name=\"l1999\"");
  ASSERT_NE(last, std::string::npos);
  // The innermost body closes first: between it and </worldbody> there are only closing tags.
  const size_t worldbody_end = xml.find("</worldbody>");
  ASSERT_NE(worldbody_end, std::string::npos);
  const std::string tail = xml.substr(xml.find("</body>", last), worldbody_end - xml.find("</body>", last));
  size_t tail_closes = 0;
  for (size_t at = tail.find("</body>"); at != std::string::npos; at = tail.find("</body>", at + 1)) ++tail_closes;
  EXPECT_EQ(tail_closes, static_cast<size_t>(kLinks - 1));
}

}  // namespace
}  // namespace rs
