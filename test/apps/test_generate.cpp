#include "test_support.h"

#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

using pcl_grasp_test::appPath;
using pcl_grasp_test::readFile;
using pcl_grasp_test::runCommand;
using pcl_grasp_test::TempDir;

namespace
{
struct PlyHeader
{
  std::string format;
  std::size_t vertices = 0, faces = 0;
  std::size_t header_bytes = 0;
};

/** Just enough of PLY to check what the generator writes. */
PlyHeader
parseHeader(const std::string& bytes)
{
  PlyHeader header;
  const std::size_t end = bytes.find("end_header\n");
  if (bytes.rfind("ply\n", 0) != 0 || end == std::string::npos)
    return header;
  header.header_bytes = end + std::string("end_header\n").size();
  std::istringstream lines(bytes.substr(0, end));
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string keyword, name;
    words >> keyword;
    if (keyword == "format")
      words >> header.format;
    else if (keyword == "element") {
      std::size_t count = 0;
      words >> name >> count;
      (name == "vertex" ? header.vertices : header.faces) = count;
    }
  }
  return header;
}

std::string
generate(const std::string& arguments, int& status)
{
  std::string output;
  status = runCommand(appPath("pcl_grasp_generate") + " " + arguments, output);
  return output;
}
}  // namespace

TEST(GenerateApp, WritesTheKindAsBinaryPly)
{
  TempDir dir;
  int status = -1;
  const std::string output = generate("mug -o '" + dir.file("mug.ply") + "'", status);
  ASSERT_EQ(status, 0) << output;
  const std::string bytes = readFile(dir.file("mug.ply"));
  const PlyHeader header = parseHeader(bytes);
  const auto mug = pcl_grasp::synthetic::makeMug();
  EXPECT_EQ(header.format, "binary_little_endian");
  EXPECT_EQ(header.vertices, mug.vertices.size());
  EXPECT_EQ(header.faces, mug.triangles.size());
  // float x y z per vertex; uchar count + 3 int indices per face.
  EXPECT_EQ(bytes.size(), header.header_bytes + 12 * header.vertices + 13 * header.faces);
}

TEST(GenerateApp, AsciiFlagWritesAsciiPly)
{
  TempDir dir;
  int status = -1;
  const std::string output = generate("plate --ascii -o '" + dir.file("plate.ply") + "'", status);
  ASSERT_EQ(status, 0) << output;
  const std::string bytes = readFile(dir.file("plate.ply"));
  const PlyHeader header = parseHeader(bytes);
  EXPECT_EQ(header.format, "ascii");
  EXPECT_EQ(header.vertices, pcl_grasp::synthetic::makePlate().vertices.size());
  std::size_t body_lines = 0;
  for (std::size_t i = header.header_bytes; i < bytes.size(); ++i)
    body_lines += bytes[i] == '\n';
  EXPECT_EQ(body_lines, header.vertices + header.faces);
}

TEST(GenerateApp, SegmentsSetTheDivisionsAroundTheAxis)
{
  TempDir dir;
  int status = -1;
  const std::string output = generate("can --segments 8 -o '" + dir.file("can.ply") + "'", status);
  ASSERT_EQ(status, 0) << output;
  const PlyHeader header = parseHeader(readFile(dir.file("can.ply")));
  EXPECT_EQ(header.vertices, 2u + 2u * 8u);  // two poles and two rings
  EXPECT_EQ(header.faces, 4u * 8u);
}

TEST(GenerateApp, AllWritesEveryKind)
{
  TempDir dir;
  const std::string out_dir = dir.file("objects");
  int status = -1;
  const std::string output = generate("--all '" + out_dir + "'", status);
  ASSERT_EQ(status, 0) << output;
  for (const auto& kind : pcl_grasp::synthetic::objectKinds()) {
    const std::string path = out_dir + "/" + kind + ".ply";
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_EQ(parseHeader(readFile(path)).vertices,
              pcl_grasp::synthetic::makeObject(kind).vertices.size())
        << kind;
  }
}

TEST(GenerateApp, ListPrintsEveryKindOnItsOwnLine)
{
  int status = -1;
  const std::string output = generate("--list", status);
  EXPECT_EQ(status, 0);
  std::string expected;
  for (const auto& kind : pcl_grasp::synthetic::objectKinds())
    expected += kind + "\n";
  EXPECT_EQ(output, expected);
}

TEST(GenerateApp, UnknownKindIsAOneLineErrorNamingIt)
{
  TempDir dir;
  int status = -1;
  const std::string output = generate("teapot -o '" + dir.file("teapot.ply") + "'", status);
  EXPECT_NE(status, 0);
  EXPECT_EQ(output.rfind("pcl_grasp_generate: error: ", 0), 0u) << output;
  EXPECT_NE(output.find("teapot"), std::string::npos) << output;
  ASSERT_FALSE(output.empty());
  EXPECT_EQ(output.find('\n'), output.size() - 1) << output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("teapot.ply")));
}

TEST(GenerateApp, MissingOutputIsAnError)
{
  int status = -1;
  const std::string output = generate("mug", status);
  EXPECT_NE(status, 0);
  EXPECT_EQ(output.rfind("pcl_grasp_generate: error: ", 0), 0u) << output;
}

TEST(GenerateApp, TooFewSegmentsIsAnError)
{
  TempDir dir;
  int status = -1;
  const std::string output = generate("can --segments 2 -o '" + dir.file("can.ply") + "'", status);
  EXPECT_NE(status, 0);
  EXPECT_NE(output.find("segments"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("can.ply")));
}
