#include "io_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/off_reader.h>

#include <gtest/gtest.h>

using namespace pcl_grasp;
using namespace pcl_grasp_test;
using io::Geometry;

namespace
{
const char* kTetraBody = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}  // namespace

TEST(OffReader, ReadsAFile)
{
  TempDir dir;
  const std::string path = dir.file("tetra.off");
  writeFile(path, std::string("OFF\n4 4 6\n") + kTetraBody);
  const Geometry geometry = io::readGeometry(path);
  expectTetra(geometry);
  EXPECT_EQ(geometry.format, io::FileFormat::off);
}

TEST(OffReader, AcceptsCountsOnTheHeaderLineAndComments)
{
  expectTetra(
      io::readOff(std::string("# made by hand\nOFF 4 4 0 # counts\n\n# vertices\n") + kTetraBody,
                  "inline.off"));
}

TEST(OffReader, ReadsColoursAndIgnoresFaceColours)
{
  const std::string text = "COFF\n4 4 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                           "0 1 0 0 0 255 255\n0 0 1 0.5 0.5 0.5 1\n"
                           "3 0 2 1 10 20 30\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const Geometry geometry = io::readOff(text, "colour.off");
  expectTetra(geometry);
  ASSERT_EQ(geometry.colors.size(), 4u);
  EXPECT_EQ(geometry.colors[1].cast<int>(), Eigen::Vector3i(0, 255, 0));
  EXPECT_EQ(geometry.colors[3].cast<int>(), Eigen::Vector3i(128, 128, 128));
}

TEST(OffReader, ReadsNormals)
{
  const Geometry geometry = io::readOff("NOFF\n2 0 0\n1 2 3 0 0 1\n4 5 6 0 1 0\n", "normals.off");
  ASSERT_EQ(geometry.normals.size(), 2u);
  EXPECT_EQ(geometry.normals[1], Eigen::Vector3f(0, 1, 0));
  EXPECT_FALSE(geometry.isMesh());
}

TEST(OffReader, FanTriangulatesQuads)
{
  const Geometry geometry =
      io::readOff("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", "quad.off");
  const std::vector<Eigen::Vector3i> expected = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_EQ(geometry.triangles, expected);
}

TEST(OffReader, DropsAndCountsNonFiniteVertices)
{
  std::string text = std::string("OFF\n4 4 0\n") + kTetraBody;
  text.replace(text.find("0 0 1\n3"), 5, "0 0 inf");
  const Geometry geometry = io::readOff(text, "inf.off");
  EXPECT_EQ(geometry.dropped_non_finite, 1u);
  EXPECT_EQ(geometry.triangles.size(), 1u);
}

TEST(OffReader, RejectsCountsThatTheFileCannotHold)
{
  EXPECT_INPUT_ERROR(io::readOff("OFF\n3000000000 1 0\n0 0 0\n", "huge.off"), "huge.off",
                     "OFF header declares 3000000000 vertices and 1 faces but the file holds only");
}

TEST(OffReader, ReportsTruncatedVertices)
{
  EXPECT_INPUT_ERROR(io::readOff("OFF\n8 0 0\n0.000 0.000 0.000\n1.000 0.000 0.000\n"
                                 "0.000 1.000 0.000\n0.000 0.000 1.000\n1.000 1.000 1.000\n",
                                 "short.off"),
                     "short.off", "truncated: expected 8 vertices, found 5");
}

TEST(OffReader, ReportsTruncatedFaces)
{
  std::string text = std::string("OFF\n4 6 0\n") + kTetraBody;
  EXPECT_INPUT_ERROR(io::readOff(text, "faces.off"), "faces.off",
                     "truncated: expected 6 faces, found 4");
}

TEST(OffReader, RejectsAFaceIndexOutOfRange)
{
  std::string text = std::string("OFF\n4 4 0\n") + kTetraBody;
  text.replace(text.find("3 0 3 2"), 7, "3 0 3 4");
  EXPECT_INPUT_ERROR(io::readOff(text, "range.off"), "range.off",
                     "face 2 references vertex 4, but the file has 4 vertices");
}

TEST(OffReader, RejectsAFaceWithFewerIndicesThanItsCount)
{
  std::string text = std::string("OFF\n4 4 0\n") + kTetraBody;
  text.replace(text.find("3 0 1 3"), 7, "5 0 1 3");
  EXPECT_INPUT_ERROR(io::readOff(text, "count.off"), "count.off",
                     "line 8: face 1 lists 5 corners but has only 3");
}

TEST(OffReader, RejectsAnotherHeader)
{
  EXPECT_INPUT_ERROR(io::readOff("PLY\n4 4 0\n", "header.off"), "header.off", "not an OFF file");
}

TEST(OffReader, RejectsBinaryOff)
{
  EXPECT_INPUT_ERROR(io::readOff("OFF BINARY\n", "binary.off"), "binary.off",
                     "binary OFF files are not supported");
}

TEST(OffReader, RejectsMissingCounts)
{
  EXPECT_INPUT_ERROR(io::readOff("OFF\n", "counts.off"), "counts.off", "no vertex and face counts");
}

TEST(OffReader, RejectsAVertexWithTooFewNumbers)
{
  EXPECT_INPUT_ERROR(io::readOff("OFF\n1 0 0\n1 2       \n", "few.off"), "few.off",
                     "line 3: vertex 0 has 2 numbers, expected at least 3");
}

TEST(OffReader, RejectsBinaryGarbage)
{
  std::string text = "OFF\n1 0 0\n";
  text += std::string("\x01\x02\x03\x00\xff", 5);
  EXPECT_INPUT_ERROR(io::readOff(text, "garbage.off"), "garbage.off", "binary data");
}

TEST(OffReader, RejectsAFileWithNoVertices)
{
  EXPECT_INPUT_ERROR(io::readOff("OFF\n0 0 0\n", "empty.off"), "empty.off", "no geometry");
}
