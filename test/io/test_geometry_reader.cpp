#include "io_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/ply_writer.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace pcl_grasp;
using namespace pcl_grasp_test;

TEST(GeometryReader, ReportsAMissingFile)
{
  TempDir dir;
  const std::string path = dir.file("missing.ply");
  EXPECT_INPUT_ERROR(io::readGeometry(path), path, "file not found");
}

TEST(GeometryReader, ReportsADirectory)
{
  TempDir dir;
  const std::string path = dir.file("folder.ply");
  std::filesystem::create_directory(path);
  EXPECT_INPUT_ERROR(io::readGeometry(path), path, "is a directory");
}

TEST(GeometryReader, ReportsAnEmptyFile)
{
  TempDir dir;
  const std::string path = dir.file("empty.obj");
  writeFile(path, "");
  EXPECT_INPUT_ERROR(io::readGeometry(path), path, "empty file");
}

TEST(GeometryReader, ReportsAnUnknownFormat)
{
  TempDir dir;
  const std::string path = dir.file("cloud.xyz");
  writeFile(path, "1 2 3\n");
  EXPECT_INPUT_ERROR(io::readGeometry(path), path, "unknown format (extension '.xyz')");
}

TEST(GeometryReader, EnforcesTheFileSizeLimit)
{
  TempDir dir;
  const std::string path = dir.file("tetra.ply");
  io::writePlyMesh(path, unitTetrahedron());
  io::ReadLimits limits;
  limits.max_file_bytes = 100;
  EXPECT_INPUT_ERROR(io::readGeometry(path, limits), path, "over ReadLimits::max_file_bytes = 100");
}

TEST(GeometryReader, ReadsWhatTheWriterWrote)
{
  TempDir dir;
  const std::string path = dir.file("tetra.ply");
  io::writePlyMesh(path, unitTetrahedron());
  const io::Geometry geometry = io::readGeometry(path);
  EXPECT_EQ(geometry.points, unitTetrahedron().vertices);
  EXPECT_EQ(geometry.triangles, unitTetrahedron().triangles);
}

// Random bytes under every extension: each reader must fail with a message naming the file
// (never crash, hang or succeed on noise that has no structure of its format).
TEST(GeometryReader, RejectsRandomBytesUnderEveryExtension)
{
  TempDir dir;
  std::mt19937 engine(7);
  std::string noise(4096, '\0');
  for (auto& c : noise)
    c = static_cast<char>(engine() & 0xff);
  noise[0] = '\x01';
  for (const std::string ext : {".ply", ".obj", ".off", ".pcd", ".stl"}) {
    const std::string path = dir.file("noise" + ext);
    writeFile(path, noise);
    EXPECT_INPUT_ERROR(io::readGeometry(path), path, ": ");
  }
}
