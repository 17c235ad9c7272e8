#include <pcl_grasp_ros/cloud_message_reader.h>

#include <sensor_msgs/PointField.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>

namespace pcl_grasp_ros
{
namespace
{
struct Coordinate
{
  std::uint32_t offset = 0;
  bool is_double = false;
};

std::string
fieldList(const sensor_msgs::PointCloud2& message)
{
  std::string out;
  for (const auto& field : message.fields)
    out += (out.empty() ? "" : ", ") + field.name;
  return out.empty() ? "none" : out;
}

Coordinate
findCoordinate(const sensor_msgs::PointCloud2& message, const std::string& name)
{
  for (const auto& field : message.fields) {
    if (field.name != name)
      continue;
    std::ostringstream where;
    where << "field '" << name << "'";
    if (field.datatype != sensor_msgs::PointField::FLOAT32 &&
        field.datatype != sensor_msgs::PointField::FLOAT64) {
      where << " has datatype " << static_cast<int>(field.datatype)
            << " (FLOAT32 = 7 or FLOAT64 = 8 expected)";
      throw CloudMessageError("fields", where.str());
    }
    if (field.count != 1) {
      where << " has count " << field.count << " (1 expected)";
      throw CloudMessageError("fields", where.str());
    }
    Coordinate coordinate;
    coordinate.offset = field.offset;
    coordinate.is_double = field.datatype == sensor_msgs::PointField::FLOAT64;
    const std::uint64_t end =
        static_cast<std::uint64_t>(field.offset) + (coordinate.is_double ? 8u : 4u);
    if (end > message.point_step) {
      where << " at offset " << field.offset << " reaches byte " << end
            << " beyond point_step " << message.point_step;
      throw CloudMessageError("point_step", where.str());
    }
    return coordinate;
  }
  throw CloudMessageError("fields", "no '" + name + "' field (fields: " + fieldList(message) +
                                        "); x, y and z are needed");
}

float
readCoordinate(const std::uint8_t* point, const Coordinate& coordinate)
{
  if (coordinate.is_double) {
    double value;
    std::memcpy(&value, point + coordinate.offset, sizeof value);
    return static_cast<float>(value);
  }
  float value;
  std::memcpy(&value, point + coordinate.offset, sizeof value);
  return value;
}
}  // namespace

void
CloudMessageReader::checkLayout(const sensor_msgs::PointCloud2& message) const
{
  std::ostringstream problem;
  const std::uint64_t points = static_cast<std::uint64_t>(message.width) * message.height;
  if (points == 0) {
    problem << "empty cloud (width " << message.width << " x height " << message.height << ")";
    throw CloudMessageError("empty", problem.str());
  }
  if (points > max_points_) {
    problem << points << " points (width " << message.width << " x height " << message.height
            << ") exceed the limit of " << max_points_;
    throw CloudMessageError("too_large", problem.str());
  }
  if (message.is_bigendian) {
    throw CloudMessageError("endianness", "big-endian data (is_bigendian true) is not supported");
  }
  for (const char* name : {"x", "y", "z"})
    findCoordinate(message, name);
  const std::uint64_t row_bytes = static_cast<std::uint64_t>(message.width) * message.point_step;
  if (message.row_step < row_bytes) {
    problem << "row_step " << message.row_step << " is less than width " << message.width
            << " x point_step " << message.point_step << " = " << row_bytes;
    throw CloudMessageError("row_step", problem.str());
  }
  const std::uint64_t expected = static_cast<std::uint64_t>(message.row_step) * message.height;
  if (message.data.size() != expected) {
    problem << "data has " << message.data.size() << " bytes, but height " << message.height
            << " x row_step " << message.row_step << " = " << expected << " (width "
            << message.width << ", point_step " << message.point_step << ")";
    throw CloudMessageError("data_size", problem.str());
  }
}

std::size_t
CloudMessageReader::read(const sensor_msgs::PointCloud2& message,
                         pcl::PointCloud<pcl::PointXYZ>& cloud) const
{
  checkLayout(message);
  const Coordinate x = findCoordinate(message, "x");
  const Coordinate y = findCoordinate(message, "y");
  const Coordinate z = findCoordinate(message, "z");

  cloud.resize(static_cast<std::size_t>(message.width) * message.height);
  cloud.width = message.width;
  cloud.height = message.height;
  cloud.header.frame_id = message.header.frame_id;
  cloud.header.stamp = message.header.stamp.toNSec() / 1000u;
  cloud.header.seq = message.header.seq;
  cloud.sensor_origin_.setZero();
  cloud.sensor_orientation_.setIdentity();

  const bool packed_floats = !x.is_double && !y.is_double && !z.is_double && x.offset + 4 == y.offset &&
                             y.offset + 4 == z.offset;
  std::size_t finite = 0;
  std::size_t i = 0;
  for (std::uint32_t row = 0; row < message.height; ++row) {
    const std::uint8_t* point = message.data.data() + static_cast<std::size_t>(row) * message.row_step;
    for (std::uint32_t column = 0; column < message.width; ++column, ++i, point += message.point_step) {
      pcl::PointXYZ& p = cloud[i];
      if (packed_floats) {
        std::memcpy(p.data, point + x.offset, 3 * sizeof(float));
      }
      else {
        p.x = readCoordinate(point, x);
        p.y = readCoordinate(point, y);
        p.z = readCoordinate(point, z);
      }
      p.data[3] = 1.f;
      finite += std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    }
  }
  cloud.is_dense = finite == cloud.size();
  if (finite == 0) {
    std::ostringstream problem;
    problem << "no finite point among " << cloud.size() << " (every x, y or z is NaN or inf)";
    throw CloudMessageError("no_finite_points", problem.str());
  }
  return finite;
}

}  // namespace pcl_grasp_ros
