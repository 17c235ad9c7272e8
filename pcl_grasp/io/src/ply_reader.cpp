#include <pcl_grasp/io/ply_reader.h>
#include <pcl_grasp/io/ply_writer.h>

#include "reader_detail.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace pcl_grasp
{
namespace io
{
namespace
{
using detail::fail;
using detail::toFloat;

constexpr std::size_t kMaxHeaderBytes = 1u << 20;
constexpr std::size_t kMaxElements = 1024;
constexpr std::size_t kMaxPropertiesPerElement = 1024;

enum class PlyType
{
  int8,
  uint8,
  int16,
  uint16,
  int32,
  uint32,
  float32,
  float64
};

bool
parsePlyType(std::string_view name, PlyType& type)
{
  static const std::pair<std::string_view, PlyType> table[] = {
      {"char", PlyType::int8},      {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},    {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16},  {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},    {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32},  {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  for (const auto& [key, value] : table)
    if (name == key) {
      type = value;
      return true;
    }
  return false;
}

std::size_t
typeSize(PlyType type)
{
  switch (type) {
  case PlyType::int8:
  case PlyType::uint8:
    return 1;
  case PlyType::int16:
  case PlyType::uint16:
    return 2;
  case PlyType::int32:
  case PlyType::uint32:
  case PlyType::float32:
    return 4;
  case PlyType::float64:
    return 8;
  }
  return 1;
}

bool
isFloatType(PlyType type)
{
  return type == PlyType::float32 || type == PlyType::float64;
}

struct PlyProperty
{
  std::string name;
  bool is_list = false;
  PlyType type = PlyType::float32;      // of the value, or of the list entries
  PlyType count_type = PlyType::uint8;  // of a list's length
};

struct PlyElement
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

// What each vertex property feeds: a coordinate, a normal or colour channel, or nothing.
enum class VertexRole
{
  none,
  x,
  y,
  z,
  nx,
  ny,
  nz,
  red,
  green,
  blue
};

VertexRole
vertexRole(const std::string& name)
{
  static const std::pair<std::string_view, VertexRole> table[] = {
      {"x", VertexRole::x},
      {"y", VertexRole::y},
      {"z", VertexRole::z},
      {"nx", VertexRole::nx},
      {"ny", VertexRole::ny},
      {"nz", VertexRole::nz},
      {"normal_x", VertexRole::nx},
      {"normal_y", VertexRole::ny},
      {"normal_z", VertexRole::nz},
      {"red", VertexRole::red},
      {"green", VertexRole::green},
      {"blue", VertexRole::blue},
      {"r", VertexRole::red},
      {"g", VertexRole::green},
      {"b", VertexRole::blue},
      {"diffuse_red", VertexRole::red},
      {"diffuse_green", VertexRole::green},
      {"diffuse_blue", VertexRole::blue}};
  for (const auto& [key, value] : table)
    if (name == key)
      return value;
  return VertexRole::none;
}

std::string
elementNoun(const PlyElement& element)
{
  if (element.name == "vertex")
    return "vertices";
  if (element.name == "face")
    return "faces";
  return "'" + element.name + "' elements";
}

struct PlyHeader
{
  PlyEncoding encoding = PlyEncoding::ascii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;
  std::size_t data_line = 1;  // line number where ascii data starts
};

PlyHeader
parseHeader(std::string_view bytes, const std::string& name)
{
  PlyHeader header;
  std::size_t pos = 0, line_number = 0;
  bool have_format = false;
  std::vector<std::string_view> tokens;
  for (;;) {
    if (pos >= bytes.size())
      fail(name, "truncated PLY header (no end_header line)");
    if (pos > kMaxHeaderBytes)
      fail(name, "PLY header longer than " + std::to_string(kMaxHeaderBytes) +
                     " bytes (no end_header line)");
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos)
      end = bytes.size();
    std::string_view line(bytes.data() + pos, end - pos);
    pos = std::min(end + 1, bytes.size());
    ++line_number;
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    const std::string where = "PLY header line " + std::to_string(line_number) + ": ";
    if (line_number == 1) {
      while (!line.empty() && (line.back() == ' ' || line.back() == '\t'))
        line.remove_suffix(1);
      if (line != "ply")
        fail(name, "not a PLY file (the first line is not 'ply')");
      continue;
    }
    for (const char c : line)
      if (static_cast<unsigned char>(c) < 0x20 && c != '\t')
        fail(name, where + "binary data in the header");
    detail::splitTokens(line, tokens);
    if (tokens.empty())
      continue;
    const std::string_view keyword = tokens[0];
    if (keyword == "comment" || keyword == "obj_info")
      continue;
    if (keyword == "end_header") {
      if (!have_format)
        fail(name, where + "end_header before a format line");
      header.data_offset = pos;
      header.data_line = line_number + 1;
      return header;
    }
    if (keyword == "format") {
      if (tokens.size() < 2)
        fail(name, where + "format line without an encoding");
      if (tokens[1] == "ascii")
        header.encoding = PlyEncoding::ascii;
      else if (tokens[1] == "binary_little_endian")
        header.encoding = PlyEncoding::binary_little_endian;
      else if (tokens[1] == "binary_big_endian")
        header.encoding = PlyEncoding::binary_big_endian;
      else
        fail(name, where + "unknown encoding " + detail::quote(tokens[1]));
      have_format = true;
    }
    else if (keyword == "element") {
      std::uint64_t count = 0;
      if (tokens.size() != 3 || !detail::parseUint64(tokens[2], count))
        fail(name, where + "expected 'element <name> <count>'");
      if (header.elements.size() >= kMaxElements)
        fail(name, where + "more than " + std::to_string(kMaxElements) + " elements");
      for (const auto& e : header.elements)
        if (e.name == tokens[1])
          fail(name, where + "element " + detail::quote(tokens[1]) + " declared twice");
      header.elements.push_back({std::string(tokens[1]), count, {}});
    }
    else if (keyword == "property") {
      if (header.elements.empty())
        fail(name, where + "property before any element");
      PlyElement& element = header.elements.back();
      if (element.properties.size() >= kMaxPropertiesPerElement)
        fail(name, where + "more than " + std::to_string(kMaxPropertiesPerElement) +
                       " properties in element '" + element.name + "'");
      PlyProperty property;
      if (tokens.size() == 5 && tokens[1] == "list") {
        property.is_list = true;
        if (!parsePlyType(tokens[2], property.count_type) || isFloatType(property.count_type))
          fail(name, where + "bad list count type " + detail::quote(tokens[2]));
        if (!parsePlyType(tokens[3], property.type))
          fail(name, where + "unknown property type " + detail::quote(tokens[3]));
        property.name = std::string(tokens[4]);
      }
      else if (tokens.size() == 3) {
        if (!parsePlyType(tokens[1], property.type))
          fail(name, where + "unknown property type " + detail::quote(tokens[1]));
        property.name = std::string(tokens[2]);
      }
      else {
        fail(name, where + "expected 'property <type> <name>' or "
                           "'property list <count type> <type> <name>'");
      }
      element.properties.push_back(std::move(property));
    }
    else {
      fail(name, where + "unknown keyword " + detail::quote(keyword));
    }
  }
}

/** Reads element data, either binary or ascii, one value at a time with bounds checks. */
class PlyDataReader
{
public:
  PlyDataReader(std::string_view bytes, const PlyHeader& header, const std::string& name)
  : bytes_(bytes), name_(name), pos_(header.data_offset),
    ascii_(header.encoding == PlyEncoding::ascii),
    tokens_(std::string_view(bytes).substr(std::min(header.data_offset, bytes.size())), name,
            header.data_line)
  {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    swap_ = (first == 1) != (header.encoding == PlyEncoding::binary_little_endian);
  }

  std::size_t remainingBytes() const { return pos_ < bytes_.size() ? bytes_.size() - pos_ : 0; }
  bool ascii() const { return ascii_; }

  /** Reads one value; false at the end of the data. Throws on a malformed ascii number. */
  bool read(PlyType type, double& value)
  {
    if (ascii_) {
      std::string_view token;
      if (!tokens_.next(token))
        return false;
      if (!detail::parseDouble(token, value))
        fail(name_, detail::atLine(tokens_.lineNumber()) + "bad number " + detail::quote(token));
      return true;
    }
    const std::size_t size = typeSize(type);
    if (remainingBytes() < size)
      return false;
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, size);
    pos_ += size;
    if (swap_)
      std::reverse(b, b + size);
    switch (type) {
    case PlyType::int8:
      value = static_cast<std::int8_t>(b[0]);
      break;
    case PlyType::uint8:
      value = b[0];
      break;
    case PlyType::int16:
      value = load<std::int16_t>(b);
      break;
    case PlyType::uint16:
      value = load<std::uint16_t>(b);
      break;
    case PlyType::int32:
      value = load<std::int32_t>(b);
      break;
    case PlyType::uint32:
      value = load<std::uint32_t>(b);
      break;
    case PlyType::float32:
      value = load<float>(b);
      break;
    case PlyType::float64:
      value = load<double>(b);
      break;
    }
    return true;
  }

  /** Reads a list length or index: an integer; false at the end of the data. */
  bool readInteger(PlyType type, std::int64_t& value)
  {
    if (ascii_) {
      std::string_view token;
      if (!tokens_.next(token))
        return false;
      if (!detail::parseInt64(token, value))
        fail(name_, detail::atLine(tokens_.lineNumber()) + "expected an integer, found " +
                        detail::quote(token));
      return true;
    }
    double wide = 0.0;
    if (!read(type, wide))
      return false;
    if (!(wide >= -9.0e18 && wide <= 9.0e18))
      fail(name_, "list entry " + std::to_string(wide) + " is not an integer");
    value = static_cast<std::int64_t>(wide);
    return true;
  }

  /** Skips count values of a type (binary: by bytes after a bounds check); false if truncated. */
  bool skip(PlyType type, std::uint64_t count)
  {
    if (ascii_) {
      double ignored = 0.0;
      for (std::uint64_t k = 0; k < count; ++k)
        if (!read(type, ignored))
          return false;
      return true;
    }
    std::uint64_t bytes = 0;
    if (!detail::multiplyChecked(count, typeSize(type), bytes) || bytes > remainingBytes())
      return false;
    pos_ += static_cast<std::size_t>(bytes);
    return true;
  }

private:
  template <typename T>
  static T load(const unsigned char* b)
  {
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }

  std::string_view bytes_;
  const std::string& name_;
  std::size_t pos_;
  bool ascii_;
  bool swap_ = false;
  detail::TokenReader tokens_;
};

// Rejects a count that the remaining bytes cannot hold, before anything is read or allocated.
void
checkCountAgainstBytes(const PlyElement& element, const PlyDataReader& data,
                       const std::string& name)
{
  std::uint64_t min_record = 0;  // bytes (binary) or tokens (ascii) per record at least
  for (const auto& p : element.properties)
    min_record += data.ascii() ? 1 : typeSize(p.is_list ? p.count_type : p.type);
  // An ascii token takes at least 2 bytes with its separator (the last one may lack it).
  const std::uint64_t per_unit = data.ascii() ? 2 : 1;
  std::uint64_t needed = 0;
  const bool overflow = !detail::multiplyChecked(element.count, min_record * per_unit, needed);
  const std::uint64_t available = data.remainingBytes() + (data.ascii() ? 1 : 0);
  if (overflow || needed > available)
    fail(name, "PLY header declares " + std::to_string(element.count) + " " + elementNoun(element) +
                   " but the file holds only " + std::to_string(data.remainingBytes()) +
                   " bytes of data");
}

[[noreturn]] void
failTruncated(const std::string& name, const PlyElement& element, std::uint64_t found)
{
  fail(name, "truncated: expected " + std::to_string(element.count) + " " + elementNoun(element) +
                 ", found " + std::to_string(found));
}
}  // namespace

Geometry
readPly(std::string_view bytes, const std::string& name, const ReadLimits& limits)
{
  const PlyHeader header = parseHeader(bytes, name);
  PlyDataReader data(bytes, header, name);

  const PlyElement* vertex_element = nullptr;
  for (const auto& e : header.elements)
    if (e.name == "vertex")
      vertex_element = &e;
  if (!vertex_element)
    fail(name, "no geometry (the PLY header declares no 'vertex' element)");
  std::vector<VertexRole> roles;
  bool has[10] = {};
  for (const auto& p : vertex_element->properties) {
    VertexRole role = p.is_list ? VertexRole::none : vertexRole(p.name);
    if (role != VertexRole::none && has[static_cast<int>(role)])
      role = VertexRole::none;  // a repeated name: the first one counts
    has[static_cast<int>(role)] = true;
    roles.push_back(role);
  }
  if (!has[int(VertexRole::x)] || !has[int(VertexRole::y)] || !has[int(VertexRole::z)])
    fail(name, "the PLY vertex element has no x, y and z properties");
  const bool has_normals =
      has[int(VertexRole::nx)] && has[int(VertexRole::ny)] && has[int(VertexRole::nz)];
  const bool has_colors =
      has[int(VertexRole::red)] && has[int(VertexRole::green)] && has[int(VertexRole::blue)];
  bool color_is_float[3] = {false, false, false};
  for (std::size_t k = 0; k < roles.size(); ++k)
    for (int c = 0; c < 3; ++c)
      if (static_cast<int>(roles[k]) == int(VertexRole::red) + c)
        color_is_float[c] = isFloatType(vertex_element->properties[k].type);
  const std::size_t n_vertices = static_cast<std::size_t>(
      std::min<std::uint64_t>(vertex_element->count, std::numeric_limits<std::size_t>::max()));

  Geometry geometry;
  std::vector<int> corners;
  for (const auto& element : header.elements) {
    if (element.count == 0 || element.properties.empty())
      continue;
    checkCountAgainstBytes(element, data, name);
    const bool is_vertex = &element == vertex_element;
    const bool is_face = element.name == "face";
    if (is_vertex) {
      detail::checkElementLimit(element.count, limits, name, "vertices");
      detail::reserveLarge(geometry.points, element.count);
      if (has_normals)
        detail::reserveLarge(geometry.normals, element.count);
      if (has_colors)
        detail::reserveLarge(geometry.colors, element.count);
    }
    if (is_face) {
      detail::checkElementLimit(element.count, limits, name, "faces");
      // At least one triangle per face, as a rule.
      detail::reserveLarge(geometry.triangles, element.count);
    }

    // Per property, not per record: whether it may be the face's index list (name compares).
    std::vector<char> index_list_name(element.properties.size(), 0);
    for (std::size_t k = 0; k < element.properties.size(); ++k) {
      const std::string& property_name = element.properties[k].name;
      index_list_name[k] = property_name == "vertex_indices" || property_name == "vertex_index";
    }
    for (std::uint64_t i = 0; i < element.count; ++i) {
      double values[10] = {};
      bool index_list_seen = false;
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const PlyProperty& p = element.properties[k];
        if (!p.is_list) {
          double value = 0.0;
          if (!data.read(p.type, value))
            failTruncated(name, element, i);
          if (is_vertex)
            values[static_cast<int>(roles[k])] = value;
          continue;
        }
        std::int64_t length = 0;
        if (!data.readInteger(p.count_type, length))
          failTruncated(name, element, i);
        if (length < 0 || static_cast<std::uint64_t>(length) > detail::kMaxPolygonCorners)
          fail(name, "PLY " + element.name + " " + std::to_string(i) + " has a list '" + p.name +
                         "' of " + std::to_string(length) + " entries");
        const bool is_index_list = is_face && !index_list_seen && index_list_name[k];
        if (!is_index_list) {
          if (!data.skip(p.type, static_cast<std::uint64_t>(length)))
            failTruncated(name, element, i);
          continue;
        }
        index_list_seen = true;
        corners.clear();
        for (std::int64_t c = 0; c < length; ++c) {
          std::int64_t index = 0;
          if (!data.readInteger(p.type, index))
            failTruncated(name, element, i);
          detail::checkFaceIndex(index, n_vertices, static_cast<std::size_t>(i), name);
          corners.push_back(static_cast<int>(index));
        }
        detail::addPolygon(corners, geometry);
        if (geometry.triangles.size() > detail::maxCollected(limits))
          detail::checkElementLimit(geometry.triangles.size(), limits, name, "triangles");
      }
      if (is_vertex) {
        geometry.points.emplace_back(toFloat(values[int(VertexRole::x)]),
                                     toFloat(values[int(VertexRole::y)]),
                                     toFloat(values[int(VertexRole::z)]));
        if (has_normals)
          geometry.normals.emplace_back(toFloat(values[int(VertexRole::nx)]),
                                        toFloat(values[int(VertexRole::ny)]),
                                        toFloat(values[int(VertexRole::nz)]));
        if (has_colors) {
          Eigen::Matrix<std::uint8_t, 3, 1> rgb;
          for (int c = 0; c < 3; ++c)
            rgb[c] = detail::colorChannel(values[int(VertexRole::red) + c], color_is_float[c]);
          geometry.colors.push_back(rgb);
        }
      }
    }
  }
  detail::finalizeGeometry(geometry, name);
  geometry.format = FileFormat::ply;
  return geometry;
}

}  // namespace io
}  // namespace pcl_grasp
