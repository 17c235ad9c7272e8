#include <pcl_grasp/io/pcd_reader.h>

#include "lzf.h"
#include "reader_detail.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

namespace pcl_grasp
{
namespace io
{
namespace
{
using detail::fail;
using detail::toFloat;

constexpr std::size_t kMaxHeaderBytes = 1u << 20;
constexpr std::size_t kMaxFields = 1024;
constexpr std::uint64_t kMaxFieldCount = 1u << 16;  // entries of one field (e.g. a histogram)
// binary_compressed data up to this size is decompressed into a buffer, then transposed (fastest
// while the buffer's memory is recycled from load to load); larger data is streamed.
constexpr std::uint64_t kMaxBufferedBytes = 2u << 20;

enum class PcdEncoding
{
  ascii,
  binary,
  binary_compressed
};

struct PcdField
{
  std::string name;
  std::size_t size = 4;
  char type = 'F';
  std::size_t count = 1;
  std::size_t offset = 0;  // of the field in a point record, bytes
};

struct PcdHeader
{
  std::vector<PcdField> fields;
  std::uint64_t points = 0;
  std::size_t record_bytes = 0;
  PcdEncoding encoding = PcdEncoding::ascii;
  std::size_t data_offset = 0;
  std::size_t data_line = 1;
  std::optional<Viewpoint> viewpoint;
  std::uint64_t width = 0;
  std::uint64_t height = 1;
};

/** "VIEWPOINT tx ty tz qw qx qy qz": seven finite numbers, the quaternion of unit length (within
 * kUnitTolerance: PCL writes six significant digits); stored normalised. */
Viewpoint
parseViewpoint(const std::vector<std::string_view>& tokens, const std::string& name,
               const std::string& where)
{
  constexpr double kUnitTolerance = 1e-3;
  if (tokens.size() != 8)
    fail(name, where + "expected 'VIEWPOINT tx ty tz qw qx qy qz' (7 numbers), got " +
                   std::to_string(tokens.size() - 1));
  double v[7];
  for (std::size_t k = 0; k < 7; ++k)
    if (!detail::parseDouble(tokens[k + 1], v[k]) || !std::isfinite(v[k]) ||
        std::abs(v[k]) > std::numeric_limits<float>::max())
      fail(name, where + "VIEWPOINT value " + detail::quote(tokens[k + 1]) +
                     " is not a finite number");
  const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (!(std::abs(norm - 1.0) <= kUnitTolerance))
    fail(name, where + "VIEWPOINT quaternion (w x y z) has length " + std::to_string(norm) +
                   ", not 1");
  Viewpoint viewpoint;
  viewpoint.origin = Eigen::Vector3d(v[0], v[1], v[2]).cast<float>();
  viewpoint.orientation =
      Eigen::Quaterniond(v[3] / norm, v[4] / norm, v[5] / norm, v[6] / norm).cast<float>();
  return viewpoint;
}

PcdHeader
parseHeader(std::string_view bytes, const std::string& name)
{
  PcdHeader header;
  std::vector<std::string_view> tokens, sizes, types, counts;
  bool have_fields = false, have_size = false, have_type = false, have_count = false;
  bool have_width = false, have_height = false, have_points = false;
  std::uint64_t width = 0, height = 1, points = 0;
  std::size_t pos = 0, line_number = 0;
  std::string keep_sizes, keep_types, keep_counts;  // the token views point into these lines
  for (;;) {
    if (pos >= bytes.size())
      fail(name, line_number == 0 ? "empty file" : "truncated PCD header (no DATA line)");
    if (pos > kMaxHeaderBytes)
      fail(name, "PCD header longer than " + std::to_string(kMaxHeaderBytes) + " bytes");
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos)
      end = bytes.size();
    std::string_view line(bytes.data() + pos, end - pos);
    pos = std::min(end + 1, bytes.size());
    ++line_number;
    const std::string where = "PCD header line " + std::to_string(line_number) + ": ";
    for (const char c : line)
      if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r')
        fail(name, line_number == 1 ? std::string("not a PCD file (binary data in the header)")
                                    : where + "binary data in the header");
    detail::splitTokens(line, tokens);
    if (tokens.empty() || tokens[0][0] == '#')
      continue;
    const std::string_view key = tokens[0];
    auto one_number = [&](std::uint64_t& value) {
      if (tokens.size() != 2 || !detail::parseUint64(tokens[1], value))
        fail(name, where + "expected '" + std::string(key) + " <number>'");
    };
    if (key == "VERSION") {
    }
    else if (key == "FIELDS" || key == "COLUMNS") {
      if (tokens.size() < 2 || tokens.size() - 1 > kMaxFields)
        fail(name, where + "expected 1 to " + std::to_string(kMaxFields) + " field names");
      header.fields.clear();
      for (std::size_t k = 1; k < tokens.size(); ++k) {
        PcdField field;
        field.name = std::string(tokens[k]);
        header.fields.push_back(field);
      }
      have_fields = true;
    }
    else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      std::string& keep = key == "SIZE" ? keep_sizes : key == "TYPE" ? keep_types : keep_counts;
      std::vector<std::string_view>& values = key == "SIZE"   ? sizes
                                              : key == "TYPE" ? types
                                                              : counts;
      keep.assign(line);
      detail::splitTokens(keep, values);
      values.erase(values.begin());
      (key == "SIZE" ? have_size : key == "TYPE" ? have_type : have_count) = true;
    }
    else if (key == "WIDTH") {
      one_number(width);
      have_width = true;
    }
    else if (key == "HEIGHT") {
      one_number(height);
      have_height = true;
    }
    else if (key == "POINTS") {
      one_number(points);
      have_points = true;
    }
    else if (key == "VIEWPOINT") {
      header.viewpoint = parseViewpoint(tokens, name, where);
    }
    else if (key == "DATA") {
      if (tokens.size() != 2)
        fail(name, where + "expected 'DATA ascii|binary|binary_compressed'");
      if (tokens[1] == "ascii")
        header.encoding = PcdEncoding::ascii;
      else if (tokens[1] == "binary")
        header.encoding = PcdEncoding::binary;
      else if (tokens[1] == "binary_compressed")
        header.encoding = PcdEncoding::binary_compressed;
      else
        fail(name, where + "unknown DATA encoding " + detail::quote(tokens[1]));
      header.data_offset = pos;
      header.data_line = line_number + 1;
      break;
    }
    else {
      fail(name, line_number == 1
                     ? "not a PCD file (unknown header line " + detail::quote(line) + ")"
                     : where + "unknown keyword " + detail::quote(key));
    }
  }

  if (!have_fields || !have_size || !have_type)
    fail(name, "PCD header lacks FIELDS, SIZE or TYPE");
  const std::size_t n_fields = header.fields.size();
  if (sizes.size() != n_fields || types.size() != n_fields ||
      (have_count && counts.size() != n_fields))
    fail(name, "inconsistent PCD header: " + std::to_string(n_fields) +
                   " FIELDS but SIZE, TYPE or COUNT lists another number of entries");
  std::uint64_t record = 0;
  for (std::size_t k = 0; k < n_fields; ++k) {
    PcdField& field = header.fields[k];
    std::uint64_t size = 0, count = 1;
    if (!detail::parseUint64(sizes[k], size) || (size != 1 && size != 2 && size != 4 && size != 8))
      fail(name, "PCD field '" + field.name + "' has a bad SIZE " + detail::quote(sizes[k]));
    if (types[k].size() != 1 || std::string_view("FIU").find(types[k][0]) == std::string_view::npos)
      fail(name, "PCD field '" + field.name + "' has a bad TYPE " + detail::quote(types[k]));
    if (types[k][0] == 'F' && size != 4 && size != 8)
      fail(name, "PCD field '" + field.name + "' is a float of " + std::to_string(size) + " bytes");
    if (have_count &&
        (!detail::parseUint64(counts[k], count) || count == 0 || count > kMaxFieldCount))
      fail(name, "PCD field '" + field.name + "' has a bad COUNT " + detail::quote(counts[k]));
    field.size = static_cast<std::size_t>(size);
    field.type = types[k][0];
    field.count = static_cast<std::size_t>(count);
    field.offset = static_cast<std::size_t>(record);
    record += size * count;
  }
  header.record_bytes = static_cast<std::size_t>(record);

  if (!have_width && !have_points)
    fail(name, "PCD header lacks WIDTH and POINTS");
  if (!have_width)
    width = points;
  if (!have_height)
    height = 1;
  std::uint64_t width_height = 0;
  const bool product_ok = detail::multiplyChecked(width, height, width_height);
  if (!have_points)
    points = width_height;
  if (!product_ok || width_height != points)
    fail(name, "inconsistent PCD header: WIDTH * HEIGHT = " + std::to_string(width) + " * " +
                   std::to_string(height) + " but POINTS = " + std::to_string(points));
  header.points = points;
  header.width = width;
  header.height = height;
  return header;
}

/** Reads one value of a field from raw little-endian bytes. */
double
loadValue(const unsigned char* p, const PcdField& field)
{
  auto load = [p](auto value) {
    std::memcpy(&value, p, sizeof(value));
    return static_cast<double>(value);
  };
  if (field.type == 'F')
    return field.size == 4 ? load(float()) : load(double());
  if (field.type == 'U') {
    switch (field.size) {
    case 1:
      return load(std::uint8_t());
    case 2:
      return load(std::uint16_t());
    case 4:
      return load(std::uint32_t());
    default:
      return load(std::uint64_t());
    }
  }
  switch (field.size) {
  case 1:
    return load(std::int8_t());
  case 2:
    return load(std::int16_t());
  case 4:
    return load(std::int32_t());
  default:
    return load(std::int64_t());
  }
}

Eigen::Matrix<std::uint8_t, 3, 1>
unpackColor(std::uint32_t packed)
{
  return {static_cast<std::uint8_t>((packed >> 16) & 0xff),
          static_cast<std::uint8_t>((packed >> 8) & 0xff),
          static_cast<std::uint8_t>(packed & 0xff)};
}

// The fields the geometry needs, as indices into PcdHeader::fields (-1: absent).
struct FieldRoles
{
  int xyz[3] = {-1, -1, -1};
  int normal[3] = {-1, -1, -1};
  int rgb = -1;
  int label = -1;  // only when asked for (readOrganizedPcd)
};

FieldRoles
findRoles(const PcdHeader& header, const std::string& name, bool with_label)
{
  FieldRoles roles;
  auto find = [&header](const char* field_name) {
    for (std::size_t k = 0; k < header.fields.size(); ++k)
      if (header.fields[k].name == field_name)
        return static_cast<int>(k);
    return -1;
  };
  const char* xyz[3] = {"x", "y", "z"};
  const char* normal[3] = {"normal_x", "normal_y", "normal_z"};
  for (int k = 0; k < 3; ++k) {
    roles.xyz[k] = find(xyz[k]);
    roles.normal[k] = find(normal[k]);
  }
  if (roles.xyz[0] < 0 || roles.xyz[1] < 0 || roles.xyz[2] < 0)
    fail(name, "the PCD file has no x, y and z fields");
  if (roles.normal[0] < 0 || roles.normal[1] < 0 || roles.normal[2] < 0)
    roles.normal[0] = -1;
  roles.rgb = find("rgb");
  if (roles.rgb < 0)
    roles.rgb = find("rgba");
  if (roles.rgb >= 0 && header.fields[roles.rgb].size != 4)
    roles.rgb = -1;
  if (with_label) {
    roles.label = find("label");
    if (roles.label >= 0 && header.fields[roles.label].type == 'F')
      roles.label = -1;
  }
  return roles;
}

/** A label field's value: its integer, negative ones and values beyond 32 bits as 0. */
std::uint32_t
labelValue(double value)
{
  return value >= 0.0 && value <= 4294967295.0 ? static_cast<std::uint32_t>(value) : 0u;
}

/** Appends one point to geometry from a function giving the first value of field k. */
template <typename ValueOf, typename ColorOf>
void
appendPoint(Geometry& geometry, const FieldRoles& roles, ValueOf value_of, ColorOf color_of)
{
  geometry.points.emplace_back(toFloat(value_of(roles.xyz[0])), toFloat(value_of(roles.xyz[1])),
                               toFloat(value_of(roles.xyz[2])));
  if (roles.normal[0] >= 0)
    geometry.normals.emplace_back(toFloat(value_of(roles.normal[0])),
                                  toFloat(value_of(roles.normal[1])),
                                  toFloat(value_of(roles.normal[2])));
  if (roles.rgb >= 0)
    geometry.colors.push_back(unpackColor(color_of(roles.rgb)));
  if (roles.label >= 0)
    geometry.labels.push_back(labelValue(value_of(roles.label)));
}

/** Reserves room for n points; callers pass a count already checked against the data bytes. */
void
reservePoints(Geometry& geometry, const FieldRoles& roles, std::size_t n)
{
  detail::reserveLarge(geometry.points, n);
  if (roles.normal[0] >= 0)
    detail::reserveLarge(geometry.normals, n);
  if (roles.rgb >= 0)
    detail::reserveLarge(geometry.colors, n);
  if (roles.label >= 0)
    detail::reserveLarge(geometry.labels, n);
}

/** True when x, y and z are 4-byte floats and nothing else is wanted: a plain copy suffices. */
bool
isPlainXyz(const PcdHeader& header, const FieldRoles& roles)
{
  if (roles.normal[0] >= 0 || roles.rgb >= 0 || roles.label >= 0)
    return false;
  for (const int k : roles.xyz)
    if (header.fields[k].type != 'F' || header.fields[k].size != 4)
      return false;
  return true;
}

[[noreturn]] void
failDeclared(const std::string& name, std::uint64_t points, std::size_t available)
{
  fail(name, "PCD header declares " + std::to_string(points) + " points but the file holds only " +
                 std::to_string(available) + " bytes of data");
}

void
readAscii(std::string_view bytes, const PcdHeader& header, const FieldRoles& roles,
          const std::string& name, const ReadLimits& limits, Geometry& geometry)
{
  const std::size_t available = bytes.size() - header.data_offset;
  std::uint64_t tokens_per_point = 0, needed = 0;
  for (const auto& f : header.fields)
    tokens_per_point += f.count;
  if (!detail::multiplyChecked(header.points, 2 * tokens_per_point, needed) ||
      needed > available + 1)
    failDeclared(name, header.points, available);
  detail::checkElementLimit(header.points, limits, name, "points");

  reservePoints(geometry, roles, static_cast<std::size_t>(header.points));
  detail::TokenReader reader(std::string_view(bytes).substr(header.data_offset), name,
                             header.data_line);
  std::vector<double> first_values(header.fields.size());
  std::vector<std::uint32_t> color_bits(header.fields.size());
  std::string_view token;
  for (std::uint64_t i = 0; i < header.points; ++i) {
    for (std::size_t k = 0; k < header.fields.size(); ++k) {
      const PcdField& field = header.fields[k];
      for (std::size_t c = 0; c < field.count; ++c) {
        if (!reader.next(token))
          fail(name, "truncated: expected " + std::to_string(header.points) + " points, found " +
                         std::to_string(i));
        if (c > 0)
          continue;
        double value = 0.0;
        if (static_cast<int>(k) == roles.rgb) {
          // PCL writes a float rgb field as the integer of its bits; older files as the float.
          std::uint64_t integer = 0;
          float as_float = 0.f;
          if (detail::parseUint64(token, integer) && integer <= 0xffffffffull)
            color_bits[k] = static_cast<std::uint32_t>(integer);
          else if (field.type == 'F' && detail::parseFloat(token, as_float))
            std::memcpy(&color_bits[k], &as_float, sizeof(float));
          else
            fail(name, detail::atLine(reader.lineNumber()) + "bad colour " + detail::quote(token));
          continue;
        }
        if (!detail::parseDouble(token, value))
          fail(name, detail::atLine(reader.lineNumber()) + "bad number " + detail::quote(token));
        first_values[k] = value;
      }
    }
    appendPoint(
        geometry, roles, [&](int k) { return first_values[k]; },
        [&](int k) { return color_bits[k]; });
  }
}

void
readBinary(std::string_view bytes, const PcdHeader& header, const FieldRoles& roles,
           const std::string& name, const ReadLimits& limits, Geometry& geometry)
{
  const std::size_t available = bytes.size() - header.data_offset;
  std::uint64_t needed = 0;
  if (!detail::multiplyChecked(header.points, header.record_bytes, needed) || needed > available)
    failDeclared(name, header.points, available);
  detail::checkElementLimit(header.points, limits, name, "points");
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + header.data_offset;
  const std::size_t n = static_cast<std::size_t>(header.points);
  const std::size_t stride = header.record_bytes;
  if (isPlainXyz(header, roles)) {
    const std::size_t ox = header.fields[roles.xyz[0]].offset;
    const std::size_t oy = header.fields[roles.xyz[1]].offset;
    const std::size_t oz = header.fields[roles.xyz[2]].offset;
    detail::reserveLarge(geometry.points, n);
    geometry.points.resize(n);
    Eigen::Vector3f* out = geometry.points.data();
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned char* record = data + i * stride;
      float xyz[3];
      std::memcpy(&xyz[0], record + ox, sizeof(float));
      std::memcpy(&xyz[1], record + oy, sizeof(float));
      std::memcpy(&xyz[2], record + oz, sizeof(float));
      out[i] = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]);
    }
    return;
  }
  reservePoints(geometry, roles, n);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char* record = data + i * stride;
    appendPoint(
        geometry, roles,
        [&](int k) { return loadValue(record + header.fields[k].offset, header.fields[k]); },
        [&](int k) {
          std::uint32_t bits;
          std::memcpy(&bits, record + header.fields[k].offset, sizeof(bits));
          return bits;
        });
  }
}

void
readCompressed(std::string_view bytes, const PcdHeader& header, const FieldRoles& roles,
               const std::string& name, const ReadLimits& limits, Geometry& geometry)
{
  const std::size_t available = bytes.size() - header.data_offset;
  if (available < 8)
    fail(name, "truncated: binary_compressed PCD data needs an 8-byte size header, found " +
                   std::to_string(available) + " bytes");
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + header.data_offset;
  std::uint32_t compressed = 0, uncompressed = 0;
  std::memcpy(&compressed, data, 4);
  std::memcpy(&uncompressed, data + 4, 4);
  if (compressed > available - 8)
    fail(name, "truncated: " + std::to_string(compressed) +
                   " bytes of compressed PCD data declared, " + std::to_string(available - 8) +
                   " present");
  std::uint64_t expected = 0;
  if (!detail::multiplyChecked(header.points, header.record_bytes, expected) ||
      expected != uncompressed)
    fail(name, "inconsistent PCD file: " + std::to_string(header.points) + " points of " +
                   std::to_string(header.record_bytes) + " bytes, but " +
                   std::to_string(uncompressed) + " uncompressed bytes declared");
  if (expected > limits.max_file_bytes)
    fail(name,
         "PCD data decompresses to " + std::to_string(expected) +
             " bytes, over ReadLimits::max_file_bytes = " + std::to_string(limits.max_file_bytes));
  if (expected > static_cast<std::uint64_t>(compressed) * detail::kMaxLzfExpansion)
    failDeclared(name, header.points, available);
  detail::checkElementLimit(header.points, limits, name, "points");
  // The decompressed data holds each field for all points in turn.
  const std::size_t n = static_cast<std::size_t>(header.points);
  if (expected <= kMaxBufferedBytes) {
    // Not value-initialised: the decompressor writes every byte or the file is rejected.
    const std::size_t raw_size = static_cast<std::size_t>(expected);
    std::unique_ptr<unsigned char[]> raw(new unsigned char[raw_size > 0 ? raw_size : 1]);
    if (expected > 0 &&
        detail::lzfDecompress(data + 8, compressed, raw.get(), raw_size) != raw_size)
      fail(name, "corrupt binary_compressed PCD data (LZF decompression failed)");
    auto address = [&](int k, std::size_t i) {
      const PcdField& f = header.fields[k];
      return raw.get() + n * f.offset + i * f.size * f.count;
    };
    if (isPlainXyz(header, roles)) {
      geometry.points.resize(n);
      Eigen::Vector3f* out = geometry.points.data();
      for (std::size_t i = 0; i < n; ++i) {
        float xyz[3];
        for (int k = 0; k < 3; ++k)
          std::memcpy(&xyz[k], address(roles.xyz[k], i), sizeof(float));
        out[i] = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]);
      }
      return;
    }
    reservePoints(geometry, roles, n);
    for (std::size_t i = 0; i < n; ++i)
      appendPoint(
          geometry, roles, [&](int k) { return loadValue(address(k, i), header.fields[k]); },
          [&](int k) {
            std::uint32_t bits;
            std::memcpy(&bits, address(k, i), sizeof(bits));
            return bits;
          });
    return;
  }

  // Larger data is streamed (a small window instead of a buffer of the whole data, fresh memory
  // at every load) into the geometry, sized once: n is backed by the compressed bytes (checked
  // above).
  const bool plain = isPlainXyz(header, roles);
  if (plain)
    detail::reserveLarge(geometry.points, n);
  else
    reservePoints(geometry, roles, n);
  geometry.points.resize(n);
  if (!plain && roles.normal[0] >= 0)
    geometry.normals.resize(n);
  if (!plain && roles.rgb >= 0)
    geometry.colors.resize(n);
  if (!plain && roles.label >= 0)
    geometry.labels.resize(n);

  // Where each field's first value goes (one field feeds at most one role).
  enum class Target
  {
    none,
    point,
    normal,
    color,
    label
  };
  struct FieldTarget
  {
    Target target = Target::none;
    int component = 0;
    std::size_t begin = 0, end = 0;  // the field's bytes in the decompressed data
  };
  std::vector<FieldTarget> targets(header.fields.size());
  for (std::size_t k = 0; k < header.fields.size(); ++k) {
    const PcdField& f = header.fields[k];
    targets[k].begin = n * f.offset;
    targets[k].end = targets[k].begin + n * f.size * f.count;
  }
  for (int c = 0; c < 3; ++c) {
    targets[roles.xyz[c]].target = Target::point;
    targets[roles.xyz[c]].component = c;
    if (!plain && roles.normal[0] >= 0) {
      targets[roles.normal[c]].target = Target::normal;
      targets[roles.normal[c]].component = c;
    }
  }
  if (!plain && roles.rgb >= 0)
    targets[roles.rgb].target = Target::color;
  if (!plain && roles.label >= 0)
    targets[roles.label].target = Target::label;

  Eigen::Vector3f* points = geometry.points.data();
  Eigen::Vector3f* normals = geometry.normals.data();
  Eigen::Matrix<std::uint8_t, 3, 1>* colors = geometry.colors.data();
  std::uint32_t* labels = geometry.labels.data();
  // As the buffered reader did: a plain float copy for plain x y z, else the general conversion.
  auto store = [&](const FieldTarget& t, const PcdField& f, std::size_t i, const unsigned char* p) {
    switch (t.target) {
    case Target::point:
      if (plain)
        std::memcpy(&points[i][t.component], p, sizeof(float));
      else
        points[i][t.component] = toFloat(loadValue(p, f));
      break;
    case Target::normal:
      normals[i][t.component] = toFloat(loadValue(p, f));
      break;
    case Target::color: {
      std::uint32_t bits;
      std::memcpy(&bits, p, sizeof(bits));
      colors[i] = unpackColor(bits);
      break;
    }
    case Target::label:
      labels[i] = labelValue(loadValue(p, f));
      break;
    case Target::none:
      break;
    }
  };
  std::size_t field = 0;
  auto consume = [&](const unsigned char* data, std::size_t size, std::size_t offset) {
    std::size_t pos = offset;
    const std::size_t end = offset + size;
    while (pos < end) {
      while (pos >= targets[field].end)
        ++field;
      const FieldTarget& t = targets[field];
      const PcdField& f = header.fields[field];
      const std::size_t stop = std::min(end, t.end);
      if (t.target == Target::none) {
        pos = stop;
        continue;
      }
      const std::size_t element = f.size * f.count;
      std::size_t i = (pos - t.begin) / element;
      std::size_t within = pos - t.begin - i * element;  // 0: at a value; else inside its tail
      while (pos < stop) {
        if (within == 0) {
          if (f.size > stop - pos)
            return pos - offset;  // the value continues in the next piece
          store(t, f, i, data + (pos - offset));
          within = f.size;
          pos += f.size;
        }
        const std::size_t skip = std::min(element - within, stop - pos);
        pos += skip;
        within += skip;
        if (within == element) {
          within = 0;
          ++i;
        }
      }
    }
    return pos - offset;
  };
  if (!detail::lzfDecompressStreaming(data + 8, compressed, static_cast<std::size_t>(expected),
                                      consume))
    fail(name, "corrupt binary_compressed PCD data (LZF decompression failed)");
}
}  // namespace

namespace
{
Geometry
readPcdData(std::string_view bytes, const std::string& name, const ReadLimits& limits,
            bool organized)
{
  const PcdHeader header = parseHeader(bytes, name);
  const FieldRoles roles = findRoles(header, name, organized);
  if (header.points == 0)
    fail(name, "no geometry (the PCD file holds 0 points)");
  Geometry geometry;
  switch (header.encoding) {
  case PcdEncoding::ascii:
    readAscii(bytes, header, roles, name, limits, geometry);
    break;
  case PcdEncoding::binary:
    readBinary(bytes, header, roles, name, limits, geometry);
    break;
  case PcdEncoding::binary_compressed:
    readCompressed(bytes, header, roles, name, limits, geometry);
    break;
  }
  if (organized) {
    // Every point where the file has it: the layout is the image's.
    geometry.width = static_cast<std::uint32_t>(header.width);
    geometry.height = static_cast<std::uint32_t>(header.height);
    for (const auto& p : geometry.points)
      geometry.dropped_non_finite += p.allFinite() ? 0 : 1;
  }
  else
    detail::finalizeGeometry(geometry, name);
  geometry.format = FileFormat::pcd;
  geometry.viewpoint = header.viewpoint;
  return geometry;
}
}  // namespace

Geometry
readPcd(std::string_view bytes, const std::string& name, const ReadLimits& limits)
{
  return readPcdData(bytes, name, limits, false);
}

Geometry
readOrganizedPcd(std::string_view bytes, const std::string& name, const ReadLimits& limits)
{
  return readPcdData(bytes, name, limits, true);
}

}  // namespace io
}  // namespace pcl_grasp
