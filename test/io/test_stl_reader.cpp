#include "io_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/stl_reader.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <gtest/gtest.h>

#include <iomanip>
#include <limits>
#include <sstream>

using namespace pcl_grasp;
using namespace pcl_grasp_test;
using io::Geometry;

namespace
{
std::string
binaryStl(const TriangleMesh& mesh, const std::string& header_text = "binary stl")
{
  std::string bytes = header_text;
  bytes.resize(80, ' ');
  appendBytes<std::uint32_t>(bytes, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3f n = mesh.triangleNormal(t);
    for (int k = 0; k < 3; ++k)
      appendBytes<float>(bytes, n[k]);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        appendBytes<float>(bytes, mesh.vertices[mesh.triangles[t][c]][k]);
    appendBytes<std::uint16_t>(bytes, 0);
  }
  return bytes;
}

std::string
asciiStl(const TriangleMesh& mesh, const std::string& name = "part")
{
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<float>::max_digits10);
  out << "solid " << name << "\n";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3f n = mesh.triangleNormal(t);
    out << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3f& v = mesh.vertices[mesh.triangles[t][c]];
      out << "      vertex " << v.x() << ' ' << v.y() << ' ' << v.z() << "\n";
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << "\n";
  return out.str();
}

// STL stores corners, not shared vertices: compare each triangle's corner positions, and expect
// the welded vertex count of the original mesh.
void
expectSameSurface(const Geometry& geometry, const TriangleMesh& mesh)
{
  ASSERT_EQ(geometry.triangles.size(), mesh.triangles.size());
  EXPECT_EQ(geometry.points.size(), mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(geometry.points[geometry.triangles[t][c]], mesh.vertices[mesh.triangles[t][c]])
          << "triangle " << t << " corner " << c;
}
}  // namespace

TEST(StlReader, ReadsBinaryBackExactlyAndWeldsVertices)
{
  TempDir dir;
  const std::string path = dir.file("box.stl");
  const TriangleMesh box = synthetic::makeBox(0.1f, 0.2f, 0.3f);
  writeFile(path, binaryStl(box));
  const Geometry geometry = io::readGeometry(path);
  expectSameSurface(geometry, box);
  EXPECT_EQ(geometry.format, io::FileFormat::stl);
}

TEST(StlReader, ReadsAsciiBackExactly)
{
  TempDir dir;
  const std::string path = dir.file("box.STL");
  const TriangleMesh box = synthetic::makeBox(0.1f, 0.2f, 0.3f);
  writeFile(path, asciiStl(box));
  expectSameSurface(io::readGeometry(path), box);
}

TEST(StlReader, ReadsABinaryFileWhoseHeaderStartsWithSolid)
{
  const TriangleMesh tetra = unitTetrahedron();
  expectSameSurface(io::readStl(binaryStl(tetra, "solid exported by a CAD tool"), "solid.stl"),
                    tetra);
}

TEST(StlReader, AcceptsUpperCaseKeywordsAndSeveralSolids)
{
  const TriangleMesh tetra = unitTetrahedron();
  std::string text = asciiStl(tetra, "a");
  for (auto& c : text)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const TriangleMesh box = synthetic::makeBox(1.f, 1.f, 1.f);
  const Geometry geometry = io::readStl(text + asciiStl(box, "b"), "two.stl");
  EXPECT_EQ(geometry.triangles.size(), tetra.triangles.size() + box.triangles.size());
}

TEST(StlReader, DropsAndCountsNonFiniteCorners)
{
  TriangleMesh mesh = unitTetrahedron();
  mesh.vertices[3].x() = std::numeric_limits<float>::quiet_NaN();
  const Geometry geometry = io::readStl(binaryStl(mesh), "nan.stl");
  EXPECT_EQ(geometry.dropped_non_finite, 1u);
  EXPECT_EQ(geometry.triangles.size(), 1u);
  EXPECT_EQ(geometry.dropped_faces, 3u);
}

TEST(StlReader, RejectsABinaryHeaderDeclaringMoreTrianglesThanFollow)
{
  std::string bytes = binaryStl(unitTetrahedron());
  const std::uint32_t lie = 3000000000u;
  std::memcpy(&bytes[80], &lie, 4);
  EXPECT_INPUT_ERROR(io::readStl(bytes, "lie.stl"), "lie.stl",
                     "STL header declares 3000000000 triangles but the file holds only 200 bytes");
}

TEST(StlReader, RejectsAFileShorterThanTheBinaryHeader)
{
  EXPECT_INPUT_ERROR(io::readStl(std::string(40, '\x01'), "tiny.stl"), "tiny.stl",
                     "truncated: a binary STL needs an 84-byte header");
}

TEST(StlReader, RejectsATruncatedAsciiFile)
{
  std::string text = asciiStl(unitTetrahedron());
  text.resize(text.find("endloop"));
  EXPECT_INPUT_ERROR(io::readStl(text, "cut.stl"), "cut.stl",
                     "truncated: the file ends inside facet 0");
}

TEST(StlReader, RejectsAnAsciiFileWithoutEndsolid)
{
  std::string text = asciiStl(unitTetrahedron());
  text.resize(text.find("endsolid"));
  EXPECT_INPUT_ERROR(io::readStl(text, "open.stl"), "open.stl",
                     "truncated: no 'endsolid' after 4 facets");
}

TEST(StlReader, RejectsAnUnexpectedKeyword)
{
  std::string text = asciiStl(unitTetrahedron());
  text.replace(text.find("outer loop"), 10, "outer ring");
  EXPECT_INPUT_ERROR(io::readStl(text, "ring.stl"), "ring.stl",
                     "line 3: expected 'loop' in facet 0, found 'ring'");
}

TEST(StlReader, RejectsABadAsciiNumber)
{
  std::string text = asciiStl(unitTetrahedron());
  text.replace(text.find("vertex 0"), 8, "vertex 0x");
  EXPECT_INPUT_ERROR(io::readStl(text, "num.stl"), "num.stl", "bad number '0x' in facet 0");
}

TEST(StlReader, RejectsAFileWithoutTriangles)
{
  EXPECT_INPUT_ERROR(io::readStl(binaryStl(TriangleMesh()), "empty.stl"), "empty.stl",
                     "no geometry");
  EXPECT_INPUT_ERROR(io::readStl("solid nothing\nendsolid nothing\n", "empty2.stl"), "empty2.stl",
                     "no geometry");
}

TEST(StlReader, EnforcesTheElementLimit)
{
  io::ReadLimits limits;
  limits.max_elements = 3;
  EXPECT_INPUT_ERROR(io::readStl(binaryStl(unitTetrahedron()), "limit.stl", limits), "limit.stl",
                     "4 triangles is over ReadLimits::max_elements = 3");
}
