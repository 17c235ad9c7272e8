#include <pcl_grasp_ros/cloud_message_reader.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_conversions/pcl_conversions.h>
#include <sensor_msgs/PointField.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace
{
using pcl_grasp_ros::CloudMessageError;
using pcl_grasp_ros::CloudMessageReader;
using XYZCloud = pcl::PointCloud<pcl::PointXYZ>;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/** A 3 x 2 organized XYZRGB cloud with one NaN pixel, as a camera driver publishes it. */
pcl::PointCloud<pcl::PointXYZRGB>
smallColouredCloud()
{
  pcl::PointCloud<pcl::PointXYZRGB> cloud(3, 2);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    cloud[i].x = 0.1f * i;
    cloud[i].y = -0.2f * i;
    cloud[i].z = 1.f + 0.01f * i;
    cloud[i].r = static_cast<std::uint8_t>(10 * i);
  }
  cloud[4].x = cloud[4].y = cloud[4].z = kNaN;
  cloud.is_dense = false;
  return cloud;
}

sensor_msgs::PointCloud2
messageOf(const pcl::PointCloud<pcl::PointXYZRGB>& cloud)
{
  sensor_msgs::PointCloud2 message;
  pcl::toROSMsg(cloud, message);
  message.header.frame_id = "camera_optical";
  message.header.stamp = ros::Time(12, 345678000);
  return message;
}

/** Runs the reader and returns the kind of error it threw ("" if none). */
std::string
errorKind(const sensor_msgs::PointCloud2& message, std::string* text = nullptr)
{
  XYZCloud cloud;
  try {
    CloudMessageReader().read(message, cloud);
  }
  catch (const CloudMessageError& e) {
    if (text)
      *text = e.what();
    return e.kind();
  }
  return "";
}

void
expectSamePoints(const XYZCloud& a, const XYZCloud& b)
{
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      if (std::isnan(a[i].data[k]))
        EXPECT_TRUE(std::isnan(b[i].data[k])) << i;
      else
        EXPECT_EQ(a[i].data[k], b[i].data[k]) << i;
    }
}

TEST(CloudMessageReader, ColouredOrganizedCloudGivesPclConversionsCoordinatesAndLayout)
{
  const auto coloured = smallColouredCloud();
  const sensor_msgs::PointCloud2 message = messageOf(coloured);
  XYZCloud cloud;
  EXPECT_EQ(CloudMessageReader().read(message, cloud), 5u);
  XYZCloud reference;
  pcl::fromROSMsg(message, reference);
  expectSamePoints(cloud, reference);
  EXPECT_EQ(cloud.width, 3u);
  EXPECT_EQ(cloud.height, 2u);
  EXPECT_FALSE(cloud.is_dense);
  EXPECT_EQ(cloud.header.frame_id, "camera_optical");
  EXPECT_EQ(cloud.header.stamp, reference.header.stamp);
  EXPECT_EQ(cloud.header.stamp, 12345678u);
}

TEST(CloudMessageReader, DoubleCoordinatesAndPaddedRowsAreRead)
{
  // x, y, z as FLOAT64 after a 4-byte intensity, 32-byte points, rows padded by 16 bytes.
  sensor_msgs::PointCloud2 message;
  message.width = 2;
  message.height = 2;
  message.point_step = 32;
  message.row_step = 2 * 32 + 16;
  const char* names[] = {"x", "y", "z"};
  sensor_msgs::PointField intensity;
  intensity.name = "intensity";
  intensity.offset = 0;
  intensity.datatype = sensor_msgs::PointField::FLOAT32;
  intensity.count = 1;
  message.fields.push_back(intensity);
  for (int k = 0; k < 3; ++k) {
    sensor_msgs::PointField field;
    field.name = names[k];
    field.offset = 8 + 8 * k;
    field.datatype = sensor_msgs::PointField::FLOAT64;
    field.count = 1;
    message.fields.push_back(field);
  }
  message.data.assign(message.row_step * message.height, 0xAB);
  for (int row = 0; row < 2; ++row)
    for (int column = 0; column < 2; ++column)
      for (int k = 0; k < 3; ++k) {
        const double value = 100 * row + 10 * column + k + 0.5;
        std::memcpy(&message.data[row * message.row_step + column * 32 + 8 + 8 * k], &value, 8);
      }
  XYZCloud cloud;
  EXPECT_EQ(CloudMessageReader().read(message, cloud), 4u);
  ASSERT_EQ(cloud.size(), 4u);
  EXPECT_TRUE(cloud.is_dense);
  EXPECT_EQ(cloud[3].x, 110.5f);
  EXPECT_EQ(cloud[3].y, 111.5f);
  EXPECT_EQ(cloud[3].z, 112.5f);
  EXPECT_EQ(cloud[2].x, 100.5f);
}

TEST(CloudMessageReader, EachBrokenDescriptionIsNamed)
{
  const sensor_msgs::PointCloud2 good = messageOf(smallColouredCloud());
  ASSERT_EQ(errorKind(good), "");
  std::string text;

  sensor_msgs::PointCloud2 no_z = good;
  no_z.fields.erase(no_z.fields.begin() + 2);
  EXPECT_EQ(errorKind(no_z, &text), "fields");
  EXPECT_NE(text.find("no 'z' field (fields: x, y, rgb)"), std::string::npos) << text;

  sensor_msgs::PointCloud2 integer_x = good;
  integer_x.fields[0].datatype = sensor_msgs::PointField::INT16;
  EXPECT_EQ(errorKind(integer_x, &text), "fields");
  EXPECT_NE(text.find("field 'x' has datatype 3"), std::string::npos) << text;

  sensor_msgs::PointCloud2 short_points = good;
  short_points.point_step = 8;
  EXPECT_EQ(errorKind(short_points, &text), "point_step");
  EXPECT_NE(text.find("field 'z' at offset 8 reaches byte 12 beyond point_step 8"),
            std::string::npos) << text;

  sensor_msgs::PointCloud2 short_rows = good;
  short_rows.row_step = good.row_step - 1;
  EXPECT_EQ(errorKind(short_rows, &text), "row_step");

  sensor_msgs::PointCloud2 truncated = good;
  truncated.data.resize(good.data.size() - good.point_step);
  EXPECT_EQ(errorKind(truncated, &text), "data_size");
  EXPECT_NE(text.find("data has " + std::to_string(truncated.data.size()) + " bytes, but height 2"),
            std::string::npos) << text;

  sensor_msgs::PointCloud2 taller = good;
  taller.height = 3;
  EXPECT_EQ(errorKind(taller), "data_size");

  sensor_msgs::PointCloud2 empty = good;
  empty.width = 0;
  empty.data.clear();
  EXPECT_EQ(errorKind(empty), "empty");

  sensor_msgs::PointCloud2 big_endian = good;
  big_endian.is_bigendian = true;
  EXPECT_EQ(errorKind(big_endian), "endianness");
}

TEST(CloudMessageReader, OnlyNaNPointsIsAnError)
{
  auto cloud = smallColouredCloud();
  for (auto& p : cloud)
    p.x = p.y = p.z = kNaN;
  std::string text;
  EXPECT_EQ(errorKind(messageOf(cloud), &text), "no_finite_points");
  EXPECT_NE(text.find("no finite point among 6"), std::string::npos) << text;
}

TEST(CloudMessageReader, MorePointsThanTheLimitAreRefusedBeforeReading)
{
  const sensor_msgs::PointCloud2 message = messageOf(smallColouredCloud());
  XYZCloud cloud;
  try {
    CloudMessageReader(5).read(message, cloud);
    FAIL() << "6 points read with a limit of 5";
  }
  catch (const CloudMessageError& e) {
    EXPECT_EQ(e.kind(), "too_large");
    EXPECT_TRUE(cloud.empty());
  }
}

TEST(CloudMessageReader, WidthTimesHeightOverflowingIsDataSizeNotACrash)
{
  // 2^16 x 2^16 points with a huge row_step: the products must not wrap to the data's size.
  sensor_msgs::PointCloud2 message = messageOf(smallColouredCloud());
  message.width = 1u << 16;
  message.height = 1u << 16;
  message.row_step = message.width * message.point_step;
  XYZCloud cloud;
  try {
    CloudMessageReader(std::numeric_limits<std::size_t>::max()).read(message, cloud);
    FAIL() << "read a message whose data is far smaller than its description";
  }
  catch (const CloudMessageError& e) {
    EXPECT_EQ(e.kind(), "data_size") << e.what();
  }
}

}  // namespace
