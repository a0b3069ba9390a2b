// `rstation import` says which link became the flange and why, takes --flange (a wrong name
// is an error with a did-you-mean), sums up a warning repeated on many joints, and `rstation export --format mjcf` converts COLLADA
// meshes to STL beside the file and says so, with the fixed links it merged.
#include "app/exchange_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace rs::app;

const std::string kData = std::string(RSTATION_SOURCE_DIR) + "/tests/engine/exchange/data/";

std::string scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(RSTATION_BINARY_DIR) / "exchange_command_test" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST(ImportCommand, SaysTheFlangeIsTheHandAndWhy) {
  ImportCommandOptions o;
  o.urdf = kData + "panda_like.urdf";
  o.output = scratch("panda") + "/panda.yaml";
  std::ostringstream out, err;
  ASSERT_EQ(runImport(o, out, err), kDone) << err.str();
  EXPECT_NE(out.str().find("flange: 'panda_hand', the end of the longest chain not on a gripper"), std::string::npos) << out.str();
}

TEST(ImportCommand, FlangeOptionChoosesTheLinkAndAWrongNameIsAnError) {
  ImportCommandOptions o;
  o.urdf = kData + "panda_like.urdf";
  o.output = scratch("panda_flange") + "/panda.yaml";
  o.flange = "panda_link8";
  std::ostringstream out, err;
  ASSERT_EQ(runImport(o, out, err), kDone) << err.str();
  EXPECT_NE(out.str().find("flange: 'panda_link8', as asked"), std::string::npos) << out.str();
  o.flange = "panda_lnk8";
  o.output = scratch("panda_wrong") + "/panda.yaml";
  std::ostringstream out2, err2;
  EXPECT_NE(runImport(o, out2, err2), kDone);
  EXPECT_NE(err2.str().find("(did you mean 'panda_link8'?)"), std::string::npos) << err2.str();
  EXPECT_FALSE(std::filesystem::exists(o.output));  // nothing written
}

TEST(ImportCommand, AWarningRepeatedOnTwelveJointsIsShownFiveTimesAndSummedUp) {
  // A 13-link chain whose 12 revolute joints have no <limit>: one warning each.
  const std::string dir = scratch("chain13");
  {
    std::ofstream urdf(dir + "/chain.urdf");
    urdf << "<robot name=\"chain\">\n";
    for (int i = 0; i < 13; ++i)
      urdf << "<link name=\"l" << i << "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" "
           << "izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
    for (int i = 1; i < 13; ++i)
      urdf << "<joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"l" << i - 1 << "\"/><child link=\"l" << i
           << "\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 1\"/></joint>\n";
    urdf << "</robot>\n";
  }
  ImportCommandOptions o;
  o.urdf = dir + "/chain.urdf";
  o.output = dir + "/chain.yaml";
  std::ostringstream out, err;
  ASSERT_EQ(runImport(o, out, err), kDone) << err.str();
  std::istringstream lines(err.str());
  std::vector<std::string> limit_lines;
  for (std::string line; std::getline(lines, line);)
    if (line.find("without <limit>") != std::string::npos) limit_lines.push_back(line);
  ASSERT_EQ(limit_lines.size(), 6u) << err.str();
  EXPECT_NE(limit_lines[0].find("joint 'j1'"), std::string::npos) << limit_lines[0];
  EXPECT_NE(limit_lines[5].find("7 more the same (from joint 'j6')"), std::string::npos) << limit_lines[5];
}

TEST(ExportCommand, MjcfConvertsColladaMeshesToStlBesideTheFileAndSaysSo) {
  const std::string dir = scratch("dae");
  ImportCommandOptions in;
  in.urdf = kData + "dae_arm.urdf";
  in.output = dir + "/dae_arm.yaml";
  std::ostringstream out, err;
  ASSERT_EQ(runImport(in, out, err), kDone) << err.str();
  ExportCommandOptions ex;
  ex.scene = in.output;
  ex.format = "mjcf";
  ex.output = dir + "/model.xml";
  std::ostringstream out2, err2;
  ASSERT_EQ(runExport(ex, out2, err2), kDone) << err2.str();
  EXPECT_NE(out2.str().find("mesh files converted to binary STL for MuJoCo, which reads binary STL, OBJ and MSH (2)"), std::string::npos)
      << out2.str();
  EXPECT_NE(out2.str().find("-> model_meshes/wedge_2.stl"), std::string::npos) << out2.str();
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/model_meshes/wedge.stl"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/model_meshes/wedge_2.stl"));
}

}  // namespace
