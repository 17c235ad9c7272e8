#include "io_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/ply_reader.h>
#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace pcl_grasp;
using namespace pcl_grasp_test;
using io::Geometry;

namespace
{
void
expectSameMesh(const Geometry& geometry, const TriangleMesh& mesh)
{
  ASSERT_EQ(geometry.points.size(), mesh.vertices.size());
  ASSERT_EQ(geometry.triangles.size(), mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    EXPECT_EQ(geometry.points[i], mesh.vertices[i]) << "vertex " << i;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    EXPECT_EQ(geometry.triangles[i], mesh.triangles[i]) << "triangle " << i;
}

const char* kTetraVertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const char* kTetraFaces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

std::string
asciiTetra(const std::string& face_property = "property list uchar int vertex_indices\n")
{
  return std::string("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 4\n") +
         face_property + "end_header\n" + kTetraVertices + kTetraFaces;
}
}  // namespace

TEST(PlyReader, ReadsEachWriterEncodingBackExactly)
{
  TempDir dir;
  const TriangleMesh box = synthetic::makeBox(0.1f, 0.2f, 0.3f);
  for (const auto encoding : {io::PlyEncoding::ascii, io::PlyEncoding::binary_little_endian,
                              io::PlyEncoding::binary_big_endian}) {
    const std::string path = dir.file("box" + std::to_string(static_cast<int>(encoding)) + ".ply");
    io::writePlyMesh(path, box, encoding);
    const Geometry geometry = io::readGeometry(path);
    SCOPED_TRACE(static_cast<int>(encoding));
    expectSameMesh(geometry, box);
    EXPECT_EQ(geometry.format, io::FileFormat::ply);
    EXPECT_TRUE(geometry.normals.empty());
    EXPECT_TRUE(geometry.colors.empty());
  }
}

TEST(PlyReader, ReadsBigEndianDoublesShortsAndUintLists)
{
  std::string bytes = "ply\nformat binary_big_endian 1.0\ncomment mixed types\nelement vertex 4\n"
                      "property double x\nproperty double y\nproperty double z\nproperty int16 t\n"
                      "element face 4\nproperty list uint ushort vertex_indices\nend_header\n";
  const TriangleMesh tetra = unitTetrahedron();
  for (const auto& v : tetra.vertices) {
    for (int k = 0; k < 3; ++k)
      appendBytes<double>(bytes, v[k], true);
    appendBytes<std::int16_t>(bytes, -7, true);
  }
  for (const auto& t : tetra.triangles) {
    appendBytes<std::uint32_t>(bytes, 3, true);
    for (int k = 0; k < 3; ++k)
      appendBytes<std::uint16_t>(bytes, static_cast<std::uint16_t>(t[k]), true);
  }
  expectSameMesh(io::readPly(bytes, "mixed.ply"), tetra);
}

TEST(PlyReader, ReadsSignedCharCoordinatesAndIntCountLists)
{
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty char x\n"
                      "property int8 y\nproperty uint8 z\nelement face 4\n"
                      "property list int uint32 vertex_index\nend_header\n";
  const TriangleMesh tetra = unitTetrahedron();
  for (const auto& v : tetra.vertices)
    for (int k = 0; k < 3; ++k)
      appendBytes<std::int8_t>(bytes, static_cast<std::int8_t>(v[k]));
  for (const auto& t : tetra.triangles) {
    appendBytes<std::int32_t>(bytes, 3);
    for (int k = 0; k < 3; ++k)
      appendBytes<std::uint32_t>(bytes, static_cast<std::uint32_t>(t[k]));
  }
  expectSameMesh(io::readPly(bytes, "chars.ply"), tetra);
}

TEST(PlyReader, AcceptsVertexIndexAsTheFaceListName)
{
  expectSameMesh(io::readPly(asciiTetra("property list uchar int vertex_index\n"), "a.ply"),
                 unitTetrahedron());
}

TEST(PlyReader, SkipsExtraElementsAndExtraListProperties)
{
  // A texcoord list on each face (as the YCB scans have) and elements before and after.
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nobj_info generated\n"
      "element material 2\nproperty uchar ambient\nproperty list uchar float coeffs\n"
      "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 4\nproperty list uchar int vertex_indices\n"
      "property list uchar float texcoord\nproperty uchar red\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for (int m = 0; m < 2; ++m) {
    appendBytes<std::uint8_t>(bytes, 9);
    appendBytes<std::uint8_t>(bytes, 2);
    appendBytes<float>(bytes, 0.5f);
    appendBytes<float>(bytes, 0.25f);
  }
  const TriangleMesh tetra = unitTetrahedron();
  for (const auto& v : tetra.vertices)
    for (int k = 0; k < 3; ++k)
      appendBytes<float>(bytes, v[k]);
  for (const auto& t : tetra.triangles) {
    appendBytes<std::uint8_t>(bytes, 3);
    for (int k = 0; k < 3; ++k)
      appendBytes<std::int32_t>(bytes, t[k]);
    appendBytes<std::uint8_t>(bytes, 6);
    for (int k = 0; k < 6; ++k)
      appendBytes<float>(bytes, 0.1f * k);
    appendBytes<std::uint8_t>(bytes, 200);
  }
  appendBytes<std::int32_t>(bytes, 0);
  appendBytes<std::int32_t>(bytes, 1);
  expectSameMesh(io::readPly(bytes, "extra.ply"), tetra);
}

TEST(PlyReader, FanTriangulatesQuadsAndPentagons)
{
  const std::string bytes = "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 2\n"
                            "property list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n1 0 0\n1 1 0\n0 1 0\n-1 0.5 0\n4 0 1 2 3\n5 0 1 2 3 4\n";
  const Geometry geometry = io::readPly(bytes, "poly.ply");
  const std::vector<Eigen::Vector3i> expected = {
      {0, 1, 2}, {0, 2, 3}, {0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  EXPECT_EQ(geometry.triangles, expected);
}

TEST(PlyReader, ReadsNormalsAndColours)
{
  const std::string bytes = "ply\nformat ascii 1.0\ncomment a point set\nelement vertex 2\n"
                            "property float x\nproperty float y\nproperty float z\n"
                            "property float nx\nproperty float ny\nproperty float nz\n"
                            "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                            "end_header\n1 2 3 0 0 1 255 128 0\n4 5 6 1 0 0 1 2 3\n";
  const Geometry geometry = io::readPly(bytes, "normals.ply");
  ASSERT_EQ(geometry.points.size(), 2u);
  EXPECT_FALSE(geometry.isMesh());
  EXPECT_EQ(geometry.points[1], Eigen::Vector3f(4, 5, 6));
  ASSERT_EQ(geometry.normals.size(), 2u);
  EXPECT_EQ(geometry.normals[0], Eigen::Vector3f(0, 0, 1));
  ASSERT_EQ(geometry.colors.size(), 2u);
  EXPECT_EQ(geometry.colors[0].cast<int>(), Eigen::Vector3i(255, 128, 0));
  EXPECT_EQ(geometry.colors[1].cast<int>(), Eigen::Vector3i(1, 2, 3));
}

TEST(PlyReader, AcceptsCrLfHeaderLines)
{
  std::string bytes = asciiTetra();
  std::string crlf;
  for (const char c : bytes)
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  expectSameMesh(io::readPly(crlf, "crlf.ply"), unitTetrahedron());
}

TEST(PlyReader, DropsAndCountsNonFiniteVerticesWithTheirFaces)
{
  std::string bytes = asciiTetra();
  bytes.replace(bytes.find("0 0 1\n3"), 5, "nan 0 1");  // vertex 3
  const Geometry geometry = io::readPly(bytes, "nan.ply");
  EXPECT_EQ(geometry.points.size(), 3u);
  EXPECT_EQ(geometry.dropped_non_finite, 1u);
  EXPECT_EQ(geometry.dropped_faces, 3u);  // every face but {0, 2, 1} uses vertex 3
  ASSERT_EQ(geometry.triangles.size(), 1u);
  EXPECT_EQ(geometry.triangles[0], Eigen::Vector3i(0, 2, 1));
}

TEST(PlyReader, RejectsAFileWithNoFinitePoints)
{
  const std::string bytes = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                            "property float y\nproperty float z\nend_header\nnan 0 0\n0 inf 0\n";
  EXPECT_INPUT_ERROR(io::readPly(bytes, "allnan.ply"), "allnan.ply", "no finite points");
}

TEST(PlyReader, RejectsAHeaderDeclaringBillionsOfVertices)
{
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 3000000000\n"
                      "property float x\nproperty float y\nproperty float z\nend_header\n";
  bytes += std::string(1200, '\0');
  EXPECT_INPUT_ERROR(io::readPly(bytes, "huge.ply"), "huge.ply",
                     "PLY header declares 3000000000 vertices but the file holds only 1200 bytes");
}

TEST(PlyReader, RejectsAnAsciiHeaderDeclaringMoreVerticesThanTheTextCanHold)
{
  std::string bytes = asciiTetra();
  bytes.replace(bytes.find("vertex 4"), 8, "vertex 18446744073709551615");
  EXPECT_INPUT_ERROR(io::readPly(bytes, "hugeascii.ply"), "hugeascii.ply",
                     "PLY header declares 18446744073709551615 vertices");
}

TEST(PlyReader, ReportsTruncatedAsciiVertices)
{
  const std::string bytes = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\n"
                            "property float y\nproperty float z\nend_header\n"
                            "0.000000 0.000000 0.000000\n1.000000 0.000000 0.000000\n"
                            "0.000000 1.000000 0.000000\n0.000000 0.000000 1.000000\n"
                            "1.000000 1.000000 1.000000\n";
  EXPECT_INPUT_ERROR(io::readPly(bytes, "short.ply"), "short.ply",
                     "truncated: expected 8 vertices, found 5");
}

TEST(PlyReader, ReportsTruncatedBinaryFaces)
{
  TempDir dir;
  const std::string path = dir.file("cut.ply");
  io::writePlyMesh(path, unitTetrahedron(), io::PlyEncoding::binary_little_endian);
  std::string bytes = readFile(path);
  bytes.resize(bytes.size() - 13);  // one face record of the four
  writeFile(path, bytes);
  EXPECT_INPUT_ERROR(io::readGeometry(path), path, "truncated: expected 4 faces, found 3");
}

TEST(PlyReader, RejectsAFaceIndexOutOfRange)
{
  std::string bytes = asciiTetra();
  bytes.replace(bytes.find("3 0 1 3"), 7, "3 0 1 9");
  EXPECT_INPUT_ERROR(io::readPly(bytes, "index.ply"), "index.ply",
                     "face 1 references vertex 9, but the file has 4 vertices");
}

TEST(PlyReader, RejectsANegativeFaceIndex)
{
  std::string bytes = asciiTetra();
  bytes.replace(bytes.find("3 1 2 3"), 7, "3 1 -2 3");
  EXPECT_INPUT_ERROR(io::readPly(bytes, "negative.ply"), "negative.ply",
                     "face 3 references vertex -2");
}

TEST(PlyReader, RejectsAnAbsurdListLength)
{
  std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
                      "property float y\nproperty float z\nelement face 1\n"
                      "property list uint int vertex_indices\nend_header\n";
  for (int k = 0; k < 3; ++k)
    appendBytes<float>(bytes, 0.f);
  appendBytes<std::uint32_t>(bytes, 4000000000u);
  bytes += std::string(64, '\0');
  EXPECT_INPUT_ERROR(io::readPly(bytes, "list.ply"), "list.ply",
                     "face 0 has a list 'vertex_indices' of 4000000000 entries");
}

TEST(PlyReader, RejectsAFileWithoutThePlyMagicLine)
{
  EXPECT_INPUT_ERROR(io::readPly("solid cube\nfacet normal 0 0 1\n", "magic.ply"), "magic.ply",
                     "not a PLY file");
}

TEST(PlyReader, RejectsAHeaderWithoutEndHeader)
{
  EXPECT_INPUT_ERROR(io::readPly("ply\nformat ascii 1.0\nelement vertex 1\n", "open.ply"),
                     "open.ply", "no end_header");
}

TEST(PlyReader, RejectsBinaryGarbageInTheHeader)
{
  std::string bytes = "ply\n";
  for (int k = 0; k < 64; ++k)
    bytes += static_cast<char>((k * 37) % 256);
  EXPECT_INPUT_ERROR(io::readPly(bytes, "garbage.ply"), "garbage.ply", "binary data in the header");
}

TEST(PlyReader, RejectsAnUnknownPropertyType)
{
  std::string bytes = asciiTetra();
  bytes.replace(bytes.find("property float y"), 16, "property quad y");
  EXPECT_INPUT_ERROR(io::readPly(bytes, "type.ply"), "type.ply", "unknown property type 'quad'");
}

TEST(PlyReader, RejectsAVertexElementWithoutCoordinates)
{
  const std::string bytes = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float u\n"
                            "end_header\n1\n";
  EXPECT_INPUT_ERROR(io::readPly(bytes, "nox.ply"), "nox.ply", "no x, y and z properties");
}

TEST(PlyReader, RejectsAFileWithNoVertices)
{
  const std::string bytes = "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                            "property float y\nproperty float z\nend_header\n";
  EXPECT_INPUT_ERROR(io::readPly(bytes, "empty.ply"), "empty.ply", "no geometry");
}

TEST(PlyReader, RejectsABadAsciiNumberNamingTheLine)
{
  std::string bytes = asciiTetra();
  bytes.replace(bytes.find("0 1 0\n"), 5, "0 x 0");
  EXPECT_INPUT_ERROR(io::readPly(bytes, "bad.ply"), "bad.ply", "line 12: bad number 'x'");
}

TEST(PlyReader, EnforcesTheElementLimit)
{
  io::ReadLimits limits;
  limits.max_elements = 3;
  EXPECT_INPUT_ERROR(io::readPly(asciiTetra(), "limit.ply", limits), "limit.ply",
                     "4 vertices is over ReadLimits::max_elements = 3");
}
