#include "io_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/io/file_format.h>

#include <gtest/gtest.h>

using namespace pcl_grasp;
using namespace pcl_grasp_test;
using io::FileFormat;

TEST(FileFormat, DetectsEachExtensionCaseInsensitively)
{
  EXPECT_EQ(io::detectFileFormat("/no/such/a.pcd"), FileFormat::pcd);
  EXPECT_EQ(io::detectFileFormat("/no/such/a.PLY"), FileFormat::ply);
  EXPECT_EQ(io::detectFileFormat("/no/such/a.Obj"), FileFormat::obj);
  EXPECT_EQ(io::detectFileFormat("/no/such/a.stl"), FileFormat::stl);
  EXPECT_EQ(io::detectFileFormat("/no/such/a.OFF"), FileFormat::off);
}

TEST(FileFormat, RecognisesMagicLinesWithoutAKnownExtension)
{
  TempDir dir;
  writeFile(dir.file("mesh.dat"), "ply\nformat ascii 1.0\n");
  writeFile(dir.file("cloud"), "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\n");
  writeFile(dir.file("shape.txt"), "# comment\nCOFF\n0 0 0\n");
  writeFile(dir.file("part.asc"), "solid part\n  facet normal 0 0 1\n");
  EXPECT_EQ(io::detectFileFormat(dir.file("mesh.dat")), FileFormat::ply);
  EXPECT_EQ(io::detectFileFormat(dir.file("cloud")), FileFormat::pcd);
  EXPECT_EQ(io::detectFileFormat(dir.file("shape.txt")), FileFormat::off);
  EXPECT_EQ(io::detectFileFormat(dir.file("part.asc")), FileFormat::stl);
}

TEST(FileFormat, RejectsAnUnknownExtension)
{
  TempDir dir;
  const std::string path = dir.file("points.xyz");
  writeFile(path, "1 2 3\n4 5 6\n");
  EXPECT_INPUT_ERROR(io::detectFileFormat(path), path, "unknown format (extension '.xyz')");
}

TEST(FileFormat, RejectsAFileWithoutExtensionOrMagic)
{
  TempDir dir;
  const std::string path = dir.file("README");
  writeFile(path, "hello\n");
  EXPECT_INPUT_ERROR(io::detectFileFormat(path), path, "unknown format (no extension)");
}

TEST(FileFormat, RejectsContentOfAnotherFormatThanTheExtension)
{
  TempDir dir;
  const std::string path = dir.file("mesh.obj");
  writeFile(path, "ply\nformat ascii 1.0\nend_header\n");
  EXPECT_INPUT_ERROR(io::detectFileFormat(path), path,
                     "the extension says OBJ but the content is PLY");
}

TEST(FileFormat, NamesEachFormat)
{
  EXPECT_STREQ(io::formatName(FileFormat::pcd), "PCD");
  EXPECT_STREQ(io::formatName(FileFormat::off), "OFF");
}
