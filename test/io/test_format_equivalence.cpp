// The same geometry written in every format and encoding must read back identically, bit for bit,
// whether the file is read by readGeometry or is already in memory (readGeometryFromBuffer).
#include "io_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/ply_writer.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <charconv>
#include <cstring>
#include <map>
#include <vector>

using namespace pcl_grasp;
using namespace pcl_grasp_test;
using io::Geometry;

namespace
{
std::string
number(float value)
{
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

/** A grid of m x m quads (two triangles each) on a bumpy surface; coordinates are multiples of
 * 1/64 (exact in every text format). Vertices are numbered in the order the triangles first use
 * them, which is the order STL's welding recovers. */
TriangleMesh
gridMesh(int m)
{
  std::vector<Eigen::Vector3i> triangles;
  auto id = [m](int i, int j) { return i * (m + 1) + j; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      triangles.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      triangles.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  std::map<int, int> renumbered;
  TriangleMesh mesh;
  for (auto& t : triangles) {
    for (int c = 0; c < 3; ++c) {
      const auto inserted = renumbered.emplace(t[c], static_cast<int>(renumbered.size()));
      if (inserted.second) {
        const int i = t[c] / (m + 1), j = t[c] % (m + 1);
        mesh.vertices.emplace_back(i / 8.f - 2.f, j / 16.f + 0.5f, ((i * 7 + j * 3) % 11) / 64.f);
      }
      t[c] = inserted.first->second;
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

std::string
objText(const TriangleMesh& mesh)
{
  std::string text = "# grid\n";
  for (const auto& v : mesh.vertices)
    text += "v " + number(v.x()) + " " + number(v.y()) + " " + number(v.z()) + "\n";
  for (const auto& t : mesh.triangles)
    text += "f " + std::to_string(t[0] + 1) + "/1 " + std::to_string(t[1] + 1) + "//2 " +
            std::to_string(t[2] + 1) + "\n";
  return text;
}

std::string
offText(const TriangleMesh& mesh)
{
  std::string text = "OFF\n" + std::to_string(mesh.vertices.size()) + " " +
                     std::to_string(mesh.triangles.size()) + " 0\n";
  for (const auto& v : mesh.vertices)
    text += number(v.x()) + " " + number(v.y()) + " " + number(v.z()) + "\n";
  for (const auto& t : mesh.triangles)
    text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
            "\n";
  return text;
}

std::string
stlBinary(const TriangleMesh& mesh)
{
  std::string bytes(80, ' ');
  appendBytes(bytes, static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k)
      appendBytes(bytes, 0.f);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k)
        appendBytes(bytes, mesh.vertices[t[c]][k]);
    appendBytes(bytes, std::uint16_t{0});
  }
  return bytes;
}

std::string
stlAscii(const TriangleMesh& mesh)
{
  std::string text = "solid grid\n";
  for (const auto& t : mesh.triangles) {
    text += "facet normal 0 0 1\nouter loop\n";
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3f& v = mesh.vertices[t[c]];
      text += "vertex " + number(v.x()) + " " + number(v.y()) + " " + number(v.z()) + "\n";
    }
    text += "endloop\nendfacet\n";
  }
  return text + "endsolid grid\n";
}

std::string
save(const std::string& path, const std::string& bytes)
{
  writeFile(path, bytes);
  return path;
}

/** readGeometry of the file, after checking that reading its bytes from memory gives the same. */
Geometry
readBothWays(const std::string& path)
{
  const Geometry read = io::readGeometry(path);
  const std::string bytes = readFile(path);
  const Geometry buffered = io::readGeometryFromBuffer(bytes, read.format, path);
  EXPECT_EQ(buffered.points, read.points);
  EXPECT_EQ(buffered.triangles, read.triangles);
  EXPECT_EQ(buffered.normals, read.normals);
  EXPECT_EQ(buffered.colors, read.colors);
  return read;
}

/** Exactly representable point values: multiples of 1/16 (coordinates) and 1/8 (normals). */
template <typename PointT>
pcl::PointCloud<PointT>
pointCloud(int n)
{
  pcl::PointCloud<PointT> cloud;
  for (int i = 0; i < n; ++i) {
    PointT p;
    p.x = (i % 97) / 16.f - 3.f;
    p.y = (i % 31) / 16.f;
    p.z = -((i * 13) % 61) / 16.f;
    if constexpr (pcl::traits::has_normal_v<PointT>) {
      p.normal_x = (i % 3) / 8.f;
      p.normal_y = -(i % 5) / 8.f;
      p.normal_z = 1.f;
      p.curvature = (i % 4) / 4.f;
    }
    if constexpr (pcl::traits::has_color_v<PointT>) {
      p.r = static_cast<std::uint8_t>(i % 251);
      p.g = static_cast<std::uint8_t>((i * 7) % 256);
      p.b = 9;
    }
    cloud.push_back(p);
  }
  return cloud;
}

template <typename PointT>
void
expectSameCloud(const Geometry& geometry, const pcl::PointCloud<PointT>& cloud)
{
  ASSERT_EQ(geometry.points.size(), cloud.size());
  EXPECT_FALSE(geometry.isMesh());
  EXPECT_EQ(geometry.normals.size(), pcl::traits::has_normal_v<PointT> ? cloud.size() : 0u);
  EXPECT_EQ(geometry.colors.size(), pcl::traits::has_color_v<PointT> ? cloud.size() : 0u);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_EQ(geometry.points[i], cloud[i].getVector3fMap()) << i;
    if constexpr (pcl::traits::has_normal_v<PointT>)
      ASSERT_EQ(geometry.normals[i], cloud[i].getNormalVector3fMap()) << i;
    if constexpr (pcl::traits::has_color_v<PointT>)
      ASSERT_EQ(geometry.colors[i].template cast<int>(),
                Eigen::Vector3i(cloud[i].r, cloud[i].g, cloud[i].b))
          << i;
  }
}

/** Every PCL PCD encoding of the cloud reads back as the cloud. */
template <typename PointT>
void
expectEveryPcdEncodingExact(const TempDir& dir, const pcl::PointCloud<PointT>& cloud,
                            const std::string& stem)
{
  const std::string ascii = dir.file(stem + "_ascii.pcd");
  const std::string binary = dir.file(stem + "_binary.pcd");
  const std::string compressed = dir.file(stem + "_compressed.pcd");
  ASSERT_EQ(pcl::io::savePCDFileASCII(ascii, cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary(binary, cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(compressed, cloud), 0);
  for (const auto& path : {ascii, binary, compressed}) {
    SCOPED_TRACE(path);
    expectSameCloud(readBothWays(path), cloud);
  }
}

/** LZF data for raw: literal runs, and back references (distance 1, 4 and 8192) where they
 * match, so that overlapping runs and the longest distance are both decoded. */
std::string
lzfEncode(const std::string& raw)
{
  std::string out;
  std::size_t i = 0;
  while (i < raw.size()) {
    std::size_t best_length = 0, best_distance = 0;
    for (const std::size_t distance : {std::size_t{1}, std::size_t{4}, std::size_t{8192}}) {
      if (distance > i)
        continue;
      std::size_t length = 0;
      while (i + length < raw.size() && length < 264 && raw[i + length] == raw[i + length - distance])
        ++length;
      if (length > best_length) {
        best_length = length;
        best_distance = distance;
      }
    }
    if (best_length >= 3) {
      const std::size_t length = best_length - 2, d = best_distance - 1;
      if (length < 7) {
        out += static_cast<char>((length << 5) | (d >> 8));
      }
      else {
        out += static_cast<char>((7 << 5) | (d >> 8));
        out += static_cast<char>(length - 7);
      }
      out += static_cast<char>(d & 0xff);
      i += best_length;
      continue;
    }
    const std::size_t run = std::min<std::size_t>(32, raw.size() - i);
    out += static_cast<char>(run - 1);
    out.append(raw, i, run);
    i += run;
  }
  return out;
}
}  // namespace

TEST(FormatEquivalence, EveryMeshFormatReadsBackTheSameMesh)
{
  TempDir dir;
  const TriangleMesh mesh = gridMesh(40);  // 1681 vertices: the STL welder's table grows
  std::vector<std::string> paths;
  for (const auto encoding : {io::PlyEncoding::ascii, io::PlyEncoding::binary_little_endian,
                              io::PlyEncoding::binary_big_endian}) {
    paths.push_back(dir.file("grid" + std::to_string(static_cast<int>(encoding)) + ".ply"));
    io::writePlyMesh(paths.back(), mesh, encoding);
  }
  paths.push_back(save(dir.file("grid.obj"), objText(mesh)));
  paths.push_back(save(dir.file("grid.off"), offText(mesh)));
  paths.push_back(save(dir.file("grid_ascii.stl"), stlAscii(mesh)));
  paths.push_back(save(dir.file("grid_binary.stl"), stlBinary(mesh)));
  for (const auto& path : paths) {
    SCOPED_TRACE(path);
    const Geometry geometry = readBothWays(path);
    EXPECT_EQ(geometry.points, mesh.vertices);
    EXPECT_EQ(geometry.triangles, mesh.triangles);
    EXPECT_TRUE(geometry.normals.empty());
    EXPECT_TRUE(geometry.colors.empty());
    EXPECT_EQ(geometry.dropped_faces, 0u);
    EXPECT_EQ(geometry.dropped_non_finite, 0u);
  }
}

TEST(FormatEquivalence, EveryPointFormatReadsBackTheSamePoints)
{
  TempDir dir;
  const auto cloud = pointCloud<pcl::PointXYZ>(3000);
  TriangleMesh points_only;
  points_only.vertices.reserve(cloud.size());
  for (const auto& p : cloud)
    points_only.vertices.push_back(p.getVector3fMap());
  std::vector<std::string> paths;
  paths.push_back(save(dir.file("points.obj"), objText(points_only)));
  paths.push_back(save(dir.file("points.off"), offText(points_only)));
  for (const auto encoding : {io::PlyEncoding::ascii, io::PlyEncoding::binary_big_endian}) {
    paths.push_back(dir.file("points" + std::to_string(static_cast<int>(encoding)) + ".ply"));
    io::writePlyMesh(paths.back(), points_only, encoding);
  }
  for (const auto& path : paths) {
    SCOPED_TRACE(path);
    expectSameCloud(readBothWays(path), cloud);
  }
  expectEveryPcdEncodingExact(dir, cloud, "xyz");
}

// Over 64 KiB of decompressed data, so that the compressed reader's window slides many times.
TEST(FormatEquivalence, EveryPcdEncodingOfEveryPointTypeReadsBackExactly)
{
  TempDir dir;
  expectEveryPcdEncodingExact(dir, pointCloud<pcl::PointXYZ>(20000), "xyz");
  expectEveryPcdEncodingExact(dir, pointCloud<pcl::PointNormal>(9000), "normal");
  expectEveryPcdEncodingExact(dir, pointCloud<pcl::PointXYZRGB>(9000), "rgb");
  expectEveryPcdEncodingExact(dir, pointCloud<pcl::PointXYZRGBNormal>(7000), "rgbnormal");
}

// Fields of 1, 2, 4 and 8 bytes, with counts above 1, so that values straddle the pieces the
// compressed reader streams (over 2 MiB of data) or not (less); the binary encoding of the same
// records is the reference.
class MixedFieldPcd : public ::testing::TestWithParam<int>
{};

TEST_P(MixedFieldPcd, CompressedReadsAsItsBinaryEncoding)
{
  const int n = GetParam();
  struct Field
  {
    const char* name;
    int size;
    char type;
    int count;
  };
  const std::vector<Field> fields = {{"id", 1, 'U', 1},       {"x", 8, 'F', 1},
                                     {"y", 4, 'F', 1},        {"hist", 2, 'I', 3},
                                     {"z", 2, 'U', 1},        {"normal_x", 4, 'F', 1},
                                     {"normal_y", 8, 'F', 2}, {"normal_z", 1, 'I', 1},
                                     {"rgb", 4, 'U', 1}};
  std::string header = "VERSION 0.7\nFIELDS", sizes = "SIZE", types = "TYPE", counts = "COUNT";
  for (const auto& f : fields) {
    header += std::string(" ") + f.name;
    sizes += " " + std::to_string(f.size);
    types += std::string(" ") + f.type;
    counts += " " + std::to_string(f.count);
  }
  header += "\n" + sizes + "\n" + types + "\n" + counts + "\nWIDTH " + std::to_string(n) +
            "\nHEIGHT 1\nPOINTS " + std::to_string(n) + "\nDATA ";
  // Each field's values for point i: small patterns with runs, so that back references occur.
  auto valueBytes = [](const Field& f, int i, int c) {
    std::string bytes;
    const int v = (i / 3 + c) % 50;
    if (f.type == 'F' && f.size == 4)
      appendBytes(bytes, v / 8.f);
    else if (f.type == 'F')
      appendBytes(bytes, -v / 4.0);
    else if (f.size == 1)
      appendBytes(bytes, static_cast<std::uint8_t>(v));
    else if (f.size == 2)
      appendBytes(bytes, static_cast<std::uint16_t>(v * 300));
    else
      appendBytes(bytes, static_cast<std::uint32_t>(0x10203 * v));
    return bytes;
  };
  std::string point_major, field_major;
  for (int i = 0; i < n; ++i)
    for (const auto& f : fields)
      for (int c = 0; c < f.count; ++c)
        point_major += valueBytes(f, i, c);
  for (const auto& f : fields)
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < f.count; ++c)
        field_major += valueBytes(f, i, c);
  const std::string compressed = lzfEncode(field_major);
  std::string compressed_file = header + "binary_compressed\n";
  appendBytes(compressed_file, static_cast<std::uint32_t>(compressed.size()));
  appendBytes(compressed_file, static_cast<std::uint32_t>(field_major.size()));
  compressed_file += compressed;

  const Geometry reference = io::readGeometryFromBuffer(header + "binary\n" + point_major,
                                                        io::FileFormat::pcd, "binary.pcd");
  const Geometry geometry =
      io::readGeometryFromBuffer(compressed_file, io::FileFormat::pcd, "compressed.pcd");
  ASSERT_EQ(reference.points.size(), static_cast<std::size_t>(n));
  ASSERT_EQ(reference.normals.size(), static_cast<std::size_t>(n));
  ASSERT_EQ(reference.colors.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(reference.points[5], Eigen::Vector3f(-0.25f, 0.125f, 300.f));
  EXPECT_EQ(geometry.points, reference.points);
  EXPECT_EQ(geometry.normals, reference.normals);
  EXPECT_EQ(geometry.colors, reference.colors);

  // One byte short of the declared data: rejected as before, whatever was decoded so far.
  std::string cut = header + "binary_compressed\n";
  const std::string short_data = lzfEncode(field_major.substr(0, field_major.size() - 1));
  appendBytes(cut, static_cast<std::uint32_t>(short_data.size()));
  appendBytes(cut, static_cast<std::uint32_t>(field_major.size()));
  cut += short_data;
  EXPECT_INPUT_ERROR(io::readGeometryFromBuffer(cut, io::FileFormat::pcd, "cut.pcd"), "cut.pcd",
                     "corrupt binary_compressed PCD data (LZF decompression failed)");
}

INSTANTIATE_TEST_SUITE_P(FormatEquivalence, MixedFieldPcd, ::testing::Values(6007, 50021));

// Over 16 MiB, so that readGeometry reads the file onto huge pages, not into its retained buffer.
TEST(FormatEquivalence, ALargeFileReadsAsItsBytes)
{
  TempDir dir;
  const TriangleMesh mesh = gridMesh(420);
  const std::string bytes = stlBinary(mesh);
  ASSERT_GT(bytes.size(), 16u << 20);
  const std::string path = save(dir.file("large.stl"), bytes);
  const Geometry geometry = readBothWays(path);
  EXPECT_EQ(geometry.points, mesh.vertices);
  EXPECT_EQ(geometry.triangles, mesh.triangles);
}
