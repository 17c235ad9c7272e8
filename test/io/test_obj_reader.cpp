#include "io_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/obj_reader.h>

#include <gtest/gtest.h>

using namespace pcl_grasp;
using namespace pcl_grasp_test;
using io::Geometry;

namespace
{
const char* kTetraVertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n";
}  // namespace

TEST(ObjReader, ReadsTrianglesFromAFile)
{
  TempDir dir;
  const std::string path = dir.file("tetra.OBJ");
  writeFile(path, std::string("# a tetrahedron\n") + kTetraVertices +
                      "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const Geometry geometry = io::readGeometry(path);
  expectTetra(geometry);
  EXPECT_EQ(geometry.format, io::FileFormat::obj);
}

TEST(ObjReader, ReadsEveryCornerSyntax)
{
  const std::string bytes = std::string(kTetraVertices) +
                            "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
                            "f 1/1 3/2 2/3\nf 1/1/1 2/2/1 4/3/1\nf 1//1 4//1 3//1\nf 2 3/1 4//1\n";
  expectTetra(io::readObj(bytes, "corners.obj"));
}

TEST(ObjReader, ResolvesNegativeIndicesRelativeToTheVerticesSoFar)
{
  // The last face comes after one more vertex, so -1 is vertex 5 there.
  const std::string bytes = std::string(kTetraVertices) +
                            "f -4 -2 -3\nf -4 -3 -1\nf -4 -1 -2\nf -3 -2 -1\nv 2 2 2\nf -1 -2 -3\n";
  const Geometry geometry = io::readObj(bytes, "relative.obj");
  const TriangleMesh tetra = unitTetrahedron();
  ASSERT_EQ(geometry.triangles.size(), 5u);
  for (int t = 0; t < 4; ++t)
    EXPECT_EQ(geometry.triangles[t], tetra.triangles[t]);
  EXPECT_EQ(geometry.triangles[4], Eigen::Vector3i(4, 3, 2));
}

TEST(ObjReader, FanTriangulatesQuadsAndNGons)
{
  const std::string bytes = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\nf 1 2 3 4\n"
                            "f 1 2 3 4 5\n";
  const std::vector<Eigen::Vector3i> expected = {
      {0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  EXPECT_EQ(io::readObj(bytes, "ngon.obj").triangles, expected);
}

TEST(ObjReader, IgnoresOtherStatementsAndComments)
{
  const std::string bytes = std::string("mtllib tetra.mtl\no tetra\ng body\ns 1\nusemtl red\n") +
                            kTetraVertices +
                            "l 1 2\np 3\nf 1 3 2 # first\nf 1 2 4\nf 1 4 3\n"
                            "f 2 3 4\ncurv 0 1 1 2\n";
  expectTetra(io::readObj(bytes, "statements.obj"));
}

TEST(ObjReader, AcceptsCrLfLineEndingsAndContinuations)
{
  const std::string bytes = "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nv 0 0 \\\r\n1\r\nf 1 3 2\r\n"
                            "f 1 2 4\r\nf 1 4 3\r\nf 2 3 4";
  expectTetra(io::readObj(bytes, "crlf.obj"));
}

TEST(ObjReader, ReadsVertexColours)
{
  const Geometry geometry = io::readObj("v 0 0 0 1 0 0.5\nv 1 0 0 0 1 0\n", "colour.obj");
  ASSERT_EQ(geometry.colors.size(), 2u);
  EXPECT_EQ(geometry.colors[0].cast<int>(), Eigen::Vector3i(255, 0, 128));
  EXPECT_EQ(geometry.colors[1].cast<int>(), Eigen::Vector3i(0, 255, 0));
}

TEST(ObjReader, ReadsAVertexOnlyFileAsAPointSet)
{
  const Geometry geometry = io::readObj(kTetraVertices, "points.obj");
  EXPECT_EQ(geometry.points.size(), 4u);
  EXPECT_FALSE(geometry.isMesh());
}

TEST(ObjReader, DropsAndCountsNonFiniteVertices)
{
  const Geometry geometry =
      io::readObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 1\nf 1 2 3\nf 1 2 4\n", "nan.obj");
  EXPECT_EQ(geometry.points.size(), 3u);
  EXPECT_EQ(geometry.dropped_non_finite, 1u);
  EXPECT_EQ(geometry.dropped_faces, 1u);
  EXPECT_EQ(geometry.triangles.size(), 1u);
}

TEST(ObjReader, CountsFacesWithFewerThanThreeCornersAsDropped)
{
  const Geometry geometry = io::readObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\nf 1 2 3\n", "two.obj");
  EXPECT_EQ(geometry.triangles.size(), 1u);
  EXPECT_EQ(geometry.dropped_faces, 1u);
}

TEST(ObjReader, RejectsAFaceIndexOutOfRange)
{
  EXPECT_INPUT_ERROR(io::readObj(std::string(kTetraVertices) + "f 1 2 3\nf 1 2 9\n", "range.obj"),
                     "range.obj",
                     "line 6: face 1 references vertex 9, but only 4 vertices are defined");
}

TEST(ObjReader, RejectsANegativeIndexBeforeTheFirstVertex)
{
  EXPECT_INPUT_ERROR(io::readObj(std::string(kTetraVertices) + "f -1 -2 -5\n", "before.obj"),
                     "before.obj", "face 0 references vertex -5");
}

TEST(ObjReader, RejectsIndexZero)
{
  EXPECT_INPUT_ERROR(io::readObj(std::string(kTetraVertices) + "f 0 1 2\n", "zero.obj"), "zero.obj",
                     "face 0 uses vertex index 0");
}

TEST(ObjReader, RejectsABadCoordinate)
{
  EXPECT_INPUT_ERROR(io::readObj("v 0 0 0\nv 1 zero 0\n", "coord.obj"), "coord.obj",
                     "line 2: bad vertex coordinate 'zero'");
}

TEST(ObjReader, RejectsAVertexWithTooFewCoordinates)
{
  EXPECT_INPUT_ERROR(io::readObj("v 0 0\n", "few.obj"), "few.obj", "fewer than 3 coordinates");
}

TEST(ObjReader, RejectsBinaryGarbage)
{
  std::string bytes = "v 0 0 0\n";
  for (int k = 0; k < 256; ++k)
    bytes += static_cast<char>(k);
  EXPECT_INPUT_ERROR(io::readObj(bytes, "garbage.obj"), "garbage.obj",
                     "line 2: binary data (byte 0) in a text file");
}

TEST(ObjReader, RejectsAFileWithoutVertices)
{
  EXPECT_INPUT_ERROR(io::readObj("# nothing here\ng empty\n", "none.obj"), "none.obj",
                     "no geometry");
}

TEST(ObjReader, RejectsAnOverlongLine)
{
  EXPECT_INPUT_ERROR(io::readObj("v " + std::string(2u << 20, '1') + "\n", "long.obj"), "long.obj",
                     "line 1: line longer than");
}
