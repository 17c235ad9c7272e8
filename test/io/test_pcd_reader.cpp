#include "io_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/pcd_reader.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>

using namespace pcl_grasp;
using namespace pcl_grasp_test;
using io::Geometry;

namespace
{
enum class Encoding
{
  ascii,
  binary,
  binary_compressed
};

template <typename PointT>
std::string
savePcd(const TempDir& dir, const pcl::PointCloud<PointT>& cloud, Encoding encoding)
{
  const std::string path = dir.file("cloud" + std::to_string(static_cast<int>(encoding)) + ".pcd");
  if (encoding == Encoding::binary_compressed)
    pcl::io::savePCDFileBinaryCompressed(path, cloud);
  else
    pcl::io::savePCDFile(path, cloud, encoding == Encoding::binary);
  return path;
}

// Values with few binary digits, so that PCL's 8-digit ascii output is exact too.
pcl::PointCloud<pcl::PointNormal>
normalCloud()
{
  pcl::PointCloud<pcl::PointNormal> cloud;
  for (int i = 0; i < 7; ++i) {
    pcl::PointNormal p;
    p.x = 0.125f * i;
    p.y = -0.5f * i;
    p.z = 3.0f + 0.25f * i;
    p.normal_x = (i % 2) ? 1.f : 0.f;
    p.normal_y = (i % 2) ? 0.f : 1.f;
    p.normal_z = 0.f;
    p.curvature = 0.5f;
    cloud.push_back(p);
  }
  return cloud;
}

std::string
asciiHeader(const std::string& fields_size_type, std::size_t width, std::size_t height,
            std::size_t points, const std::string& data = "ascii")
{
  return "# .PCD v0.7\nVERSION 0.7\n" + fields_size_type + "WIDTH " + std::to_string(width) +
         "\nHEIGHT " + std::to_string(height) + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
         std::to_string(points) + "\nDATA " + data + "\n";
}

const std::string kXyz = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
}  // namespace

TEST(PcdReader, ReadsEachPclEncodingBackExactly)
{
  TempDir dir;
  const auto cloud = normalCloud();
  for (const auto encoding : {Encoding::ascii, Encoding::binary, Encoding::binary_compressed}) {
    SCOPED_TRACE(static_cast<int>(encoding));
    const Geometry geometry = io::readGeometry(savePcd(dir, cloud, encoding));
    EXPECT_EQ(geometry.format, io::FileFormat::pcd);
    ASSERT_EQ(geometry.points.size(), cloud.size());
    ASSERT_EQ(geometry.normals.size(), cloud.size());
    EXPECT_FALSE(geometry.isMesh());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      EXPECT_EQ(geometry.points[i], cloud[i].getVector3fMap());
      EXPECT_EQ(geometry.normals[i], cloud[i].getNormalVector3fMap());
    }
  }
}

TEST(PcdReader, ReadsColoursInEachEncoding)
{
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  for (int i = 0; i < 5; ++i) {
    pcl::PointXYZRGB p(static_cast<std::uint8_t>(50 * i), 255, static_cast<std::uint8_t>(7 * i));
    p.x = static_cast<float>(i);
    p.y = 1.f;
    p.z = 2.f;
    cloud.push_back(p);
  }
  for (const auto encoding : {Encoding::ascii, Encoding::binary, Encoding::binary_compressed}) {
    SCOPED_TRACE(static_cast<int>(encoding));
    const Geometry geometry = io::readGeometry(savePcd(dir, cloud, encoding));
    ASSERT_EQ(geometry.colors.size(), cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      EXPECT_EQ(geometry.points[i], cloud[i].getVector3fMap());
      EXPECT_EQ(geometry.colors[i].cast<int>(),
                Eigen::Vector3i(cloud[i].r, cloud[i].g, cloud[i].b));
    }
  }
}

TEST(PcdReader, DropsAndCountsTheNanPointsOfAnOrganisedCloud)
{
  TempDir dir;
  pcl::PointCloud<pcl::PointXYZ> cloud(3, 2);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    cloud[i] = pcl::PointXYZ(static_cast<float>(i), 0.f, 1.f);
  cloud[1].x = std::numeric_limits<float>::quiet_NaN();
  cloud[4].z = std::numeric_limits<float>::infinity();
  cloud.is_dense = false;
  for (const auto encoding : {Encoding::ascii, Encoding::binary, Encoding::binary_compressed}) {
    const Geometry geometry = io::readGeometry(savePcd(dir, cloud, encoding));
    EXPECT_EQ(geometry.dropped_non_finite, 2u);
    const std::vector<Eigen::Vector3f> expected = {{0, 0, 1}, {2, 0, 1}, {3, 0, 1}, {5, 0, 1}};
    EXPECT_EQ(geometry.points, expected);
  }
}

TEST(PcdReader, ReadsAnOldHeaderWithoutPointsAndCount)
{
  const Geometry geometry = io::readPcd(
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nDATA ascii\n1 2 3\n4 5 6\n",
      "old.pcd");
  const std::vector<Eigen::Vector3f> expected = {{1, 2, 3}, {4, 5, 6}};
  EXPECT_EQ(geometry.points, expected);
}

TEST(PcdReader, ReadsIntegerCoordinatesMultiCountFieldsAndPadding)
{
  std::string bytes = asciiHeader("FIELDS hist x y z _\nSIZE 4 2 1 8 1\nTYPE F I U F U\n"
                                  "COUNT 3 1 1 1 2\n",
                                  2, 1, 2, "binary");
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 3; ++k)
      appendBytes<float>(bytes, 9.f);
    appendBytes<std::int16_t>(bytes, static_cast<std::int16_t>(-300 * (i + 1)));
    appendBytes<std::uint8_t>(bytes, static_cast<std::uint8_t>(200 + i));
    appendBytes<double>(bytes, 0.5 * i);
    appendBytes<std::uint16_t>(bytes, 0);
  }
  const Geometry geometry = io::readPcd(bytes, "types.pcd");
  const std::vector<Eigen::Vector3f> expected = {{-300, 200, 0}, {-600, 201, 0.5}};
  EXPECT_EQ(geometry.points, expected);
}

TEST(PcdReader, ReadsAnAsciiRgbWrittenAsAFloat)
{
  const std::uint32_t packed = 0x00ff8010u;
  float as_float;
  std::memcpy(&as_float, &packed, 4);
  std::ostringstream text;
  text << std::setprecision(std::numeric_limits<float>::max_digits10) << "0 0 0 " << as_float
       << "\n";
  const Geometry geometry = io::readPcd(
      asciiHeader("FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n", 1, 1, 1) +
          text.str(),
      "rgbfloat.pcd");
  ASSERT_EQ(geometry.colors.size(), 1u);
  EXPECT_EQ(geometry.colors[0].cast<int>(), Eigen::Vector3i(255, 128, 16));
}

TEST(PcdReader, RejectsWidthTimesHeightOtherThanPoints)
{
  EXPECT_INPUT_ERROR(io::readPcd(asciiHeader(kXyz, 4, 1, 5) + "0 0 0\n", "wh.pcd"), "wh.pcd",
                     "inconsistent PCD header: WIDTH * HEIGHT = 4 * 1 but POINTS = 5");
}

TEST(PcdReader, RejectsABinaryHeaderDeclaringMorePointsThanFollow)
{
  const std::string bytes =
      asciiHeader(kXyz, 3000000000u, 1, 3000000000u, "binary") + std::string(48, '\0');
  EXPECT_INPUT_ERROR(io::readPcd(bytes, "lie.pcd"), "lie.pcd",
                     "PCD header declares 3000000000 points but the file holds only 48 bytes");
}

TEST(PcdReader, RejectsAnAsciiHeaderDeclaringMorePointsThanTheTextCanHold)
{
  EXPECT_INPUT_ERROR(io::readPcd(asciiHeader(kXyz, 1000000, 1, 1000000) + "0 0 0\n", "lie.pcd"),
                     "lie.pcd",
                     "PCD header declares 1000000 points but the file holds only 6 bytes");
}

TEST(PcdReader, ReportsTruncatedAsciiPoints)
{
  EXPECT_INPUT_ERROR(io::readPcd(asciiHeader(kXyz, 5, 1, 5) +
                                     "0.0000 0.0000 0.0000\n1.0000 1.0000 1.0000\n"
                                     "2.0000 2.0000 2.0000\n",
                                 "short.pcd"),
                     "short.pcd", "truncated: expected 5 points, found 3");
}

TEST(PcdReader, RejectsCorruptCompressedData)
{
  TempDir dir;
  const std::string path = savePcd(dir, normalCloud(), Encoding::binary_compressed);
  std::string bytes = readFile(path);
  const std::size_t data = bytes.find("DATA binary_compressed\n") + 23;
  bytes[data + 8] = static_cast<char>(0xe0);  // a back reference before any output
  writeFile(path, bytes);
  EXPECT_INPUT_ERROR(io::readGeometry(path), path, "corrupt binary_compressed PCD data");
}

TEST(PcdReader, RejectsAWrongUncompressedSize)
{
  TempDir dir;
  const std::string path = savePcd(dir, normalCloud(), Encoding::binary_compressed);
  std::string bytes = readFile(path);
  const std::size_t data = bytes.find("DATA binary_compressed\n") + 23;
  const std::uint32_t huge = 4000000000u;
  std::memcpy(&bytes[data + 4], &huge, 4);
  writeFile(path, bytes);
  EXPECT_INPUT_ERROR(io::readGeometry(path), path, "4000000000 uncompressed bytes declared");
}

TEST(PcdReader, RejectsACompressedSizeBeyondTheFile)
{
  TempDir dir;
  const std::string path = savePcd(dir, normalCloud(), Encoding::binary_compressed);
  std::string bytes = readFile(path);
  const std::size_t data = bytes.find("DATA binary_compressed\n") + 23;
  const std::uint32_t huge = 4000000000u;
  std::memcpy(&bytes[data], &huge, 4);
  writeFile(path, bytes);
  EXPECT_INPUT_ERROR(io::readGeometry(path), path,
                     "truncated: 4000000000 bytes of compressed PCD data declared");
}

TEST(PcdReader, RejectsACompressionRatioLzfCannotReach)
{
  // 10 million points of 12 bytes cannot come from 4 compressed bytes.
  std::string bytes = asciiHeader(kXyz, 10000000, 1, 10000000, "binary_compressed");
  appendBytes<std::uint32_t>(bytes, 4);
  appendBytes<std::uint32_t>(bytes, 120000000);
  bytes += std::string(4, '\0');
  EXPECT_INPUT_ERROR(io::readPcd(bytes, "ratio.pcd"), "ratio.pcd",
                     "PCD header declares 10000000 points but the file holds only 12 bytes");
}

TEST(PcdReader, RejectsACloudWithoutCoordinates)
{
  EXPECT_INPUT_ERROR(
      io::readPcd(asciiHeader("FIELDS x y intensity\nSIZE 4 4 4\nTYPE F F F\n", 1, 1, 1) +
                      "0 0 0\n",
                  "noz.pcd"),
      "noz.pcd", "no x, y and z fields");
}

TEST(PcdReader, RejectsAnUnknownDataEncoding)
{
  EXPECT_INPUT_ERROR(io::readPcd(asciiHeader(kXyz, 1, 1, 1, "lzma") + "0 0 0\n", "enc.pcd"),
                     "enc.pcd", "unknown DATA encoding 'lzma'");
}

TEST(PcdReader, RejectsSizeListsThatDoNotMatchTheFields)
{
  EXPECT_INPUT_ERROR(
      io::readPcd(asciiHeader("FIELDS x y z\nSIZE 4 4\nTYPE F F F\n", 1, 1, 1) + "0 0 0\n",
                  "sizes.pcd"),
      "sizes.pcd", "3 FIELDS but SIZE, TYPE or COUNT lists another number");
}

TEST(PcdReader, RejectsABadFieldType)
{
  EXPECT_INPUT_ERROR(
      io::readPcd(asciiHeader("FIELDS x y z\nSIZE 4 4 4\nTYPE F F Q\n", 1, 1, 1) + "0 0 0\n",
                  "type.pcd"),
      "type.pcd", "field 'z' has a bad TYPE 'Q'");
}

TEST(PcdReader, RejectsAHeaderWithoutData)
{
  EXPECT_INPUT_ERROR(io::readPcd("VERSION 0.7\n" + kXyz + "WIDTH 1\n", "nodata.pcd"), "nodata.pcd",
                     "no DATA line");
}

TEST(PcdReader, RejectsBinaryGarbage)
{
  std::string bytes;
  for (int k = 0; k < 200; ++k)
    bytes += static_cast<char>((k * 91 + 7) % 256);
  EXPECT_INPUT_ERROR(io::readPcd(bytes, "garbage.pcd"), "garbage.pcd", "not a PCD file");
}

TEST(PcdReader, RejectsACloudOfOnlyNans)
{
  EXPECT_INPUT_ERROR(io::readPcd(asciiHeader(kXyz, 2, 1, 2) + "nan nan nan\nnan 0 0\n", "nan.pcd"),
                     "nan.pcd", "no finite points");
}

TEST(PcdReader, RejectsAnEmptyCloud)
{
  EXPECT_INPUT_ERROR(io::readPcd(asciiHeader(kXyz, 0, 1, 0), "empty.pcd"), "empty.pcd",
                     "no geometry");
}

TEST(PcdReader, EnforcesTheElementLimit)
{
  io::ReadLimits limits;
  limits.max_elements = 1;
  EXPECT_INPUT_ERROR(
      io::readPcd(asciiHeader(kXyz, 2, 1, 2) + "0 0 0\n1 1 1\n", "limit.pcd", limits), "limit.pcd",
      "2 points is over ReadLimits::max_elements = 1");
}

namespace
{
/** A camera 0.6 m from the origin, looking at it: PCL's sensor_origin_ and sensor_orientation_. */
pcl::PointCloud<pcl::PointXYZ>
cloudSeenFromACamera()
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 4; ++i)
    cloud.push_back(pcl::PointXYZ(0.125f * i, 0.25f, 0.5f));
  cloud.sensor_origin_ = Eigen::Vector4f(-0.5f, 0.25f, 0.375f, 0.f);
  cloud.sensor_orientation_ =
      Eigen::Quaternionf(Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1.f, -2.f, 0.5f).normalized()));
  return cloud;
}
}  // namespace

TEST(PcdReader, ReadsTheViewpointAsPclDoesFromTheSameBytes)
{
  TempDir dir;
  const auto cloud = cloudSeenFromACamera();
  for (const auto encoding : {Encoding::ascii, Encoding::binary, Encoding::binary_compressed}) {
    SCOPED_TRACE(static_cast<int>(encoding));
    const std::string path = savePcd(dir, cloud, encoding);
    const Geometry geometry = io::readGeometry(path);
    ASSERT_TRUE(geometry.viewpoint.has_value());
    pcl::PointCloud<pcl::PointXYZ> by_pcl;
    ASSERT_EQ(pcl::io::loadPCDFile(path, by_pcl), 0);
    // The origin's text is parsed to the same float; the quaternion is normalised here (PCL keeps
    // its six printed digits as they are), so it agrees to their precision.
    EXPECT_EQ(geometry.viewpoint->origin, by_pcl.sensor_origin_.head<3>());
    EXPECT_TRUE(geometry.viewpoint->orientation.coeffs().isApprox(
        by_pcl.sensor_orientation_.coeffs(), 1e-5f));
    EXPECT_TRUE(geometry.viewpoint->orientation.coeffs().isApprox(
        cloud.sensor_orientation_.coeffs(), 1e-5f));
    EXPECT_NEAR(geometry.viewpoint->orientation.norm(), 1.f, 1e-6f);
  }
}

TEST(PcdReader, ReadsPclsDefaultViewpointAsAZeroOrigin)
{
  const Geometry geometry = io::readPcd(asciiHeader(kXyz, 1, 1, 1) + "1 2 3\n", "default.pcd");
  ASSERT_TRUE(geometry.viewpoint.has_value());
  EXPECT_TRUE(geometry.viewpoint->origin.isZero(0.f));
  EXPECT_TRUE(geometry.viewpoint->orientation.coeffs().isApprox(
      Eigen::Quaternionf::Identity().coeffs(), 0.f));
  const Geometry without = io::readPcd(
      "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 2 3\n", "old.pcd");
  EXPECT_FALSE(without.viewpoint.has_value());
}

TEST(PcdReader, RejectsAMalformedViewpointNamingItsLine)
{
  const std::string head = "# .PCD v0.7\nVERSION 0.7\n" + kXyz + "WIDTH 1\nHEIGHT 1\n";
  const std::string tail = "\nPOINTS 1\nDATA ascii\n1 2 3\n";
  // The VIEWPOINT is the header's eighth line.
  EXPECT_INPUT_ERROR(io::readPcd(head + "VIEWPOINT 0 0 0 1 0 0" + tail, "v.pcd"), "v.pcd",
                     "PCD header line 9: expected 'VIEWPOINT tx ty tz qw qx qy qz' (7 numbers), "
                     "got 6");
  EXPECT_INPUT_ERROR(io::readPcd(head + "VIEWPOINT 0 0 0 1 0 0 0 0" + tail, "v.pcd"), "v.pcd",
                     "got 8");
  EXPECT_INPUT_ERROR(io::readPcd(head + "VIEWPOINT 0 nan 0 1 0 0 0" + tail, "v.pcd"), "v.pcd",
                     "PCD header line 9: VIEWPOINT value 'nan' is not a finite number");
  EXPECT_INPUT_ERROR(io::readPcd(head + "VIEWPOINT 0 0 1e39 1 0 0 0" + tail, "v.pcd"), "v.pcd",
                     "VIEWPOINT value '1e39' is not a finite number");
  EXPECT_INPUT_ERROR(io::readPcd(head + "VIEWPOINT 0 0 0 one 0 0 0" + tail, "v.pcd"), "v.pcd",
                     "VIEWPOINT value 'one'");
  EXPECT_INPUT_ERROR(io::readPcd(head + "VIEWPOINT 0 0 0 2 0 0 0" + tail, "v.pcd"), "v.pcd",
                     "PCD header line 9: VIEWPOINT quaternion (w x y z) has length 2.000000, not 1");
  EXPECT_INPUT_ERROR(io::readPcd(head + "VIEWPOINT 0 0 0 0 0 0 0" + tail, "v.pcd"), "v.pcd",
                     "has length 0.000000, not 1");
}
