#include <pcl_grasp/io/off_reader.h>

#include "reader_detail.h"

namespace pcl_grasp
{
namespace io
{
namespace
{
using detail::fail;

/** Lines of an OFF file without comments and blank lines, split into tokens. */
class OffLines
{
public:
  OffLines(std::string_view bytes, const std::string& name) : lines_(bytes, name) {}

  bool next(std::vector<std::string_view>& tokens)
  {
    std::string_view line;
    while (lines_.next(line)) {
      detail::splitTokens(line.substr(0, line.find('#')), tokens);
      if (!tokens.empty())
        return true;
    }
    return false;
  }
  std::size_t lineNumber() const { return lines_.lineNumber(); }
  std::size_t offset() const { return lines_.offset(); }

private:
  detail::LineReader lines_;
};

struct OffKeyword
{
  bool texture = false, color = false, normal = false, four = false, n_dim = false;
};

bool
parseOffKeyword(std::string_view token, OffKeyword& keyword)
{
  auto take = [&token](std::string_view prefix) {
    if (token.substr(0, prefix.size()) != prefix)
      return false;
    token.remove_prefix(prefix.size());
    return true;
  };
  keyword.texture = take("ST");
  keyword.color = take("C");
  keyword.normal = take("N");
  keyword.four = take("4");
  keyword.n_dim = take("n");
  return token == "OFF";
}
}  // namespace

Geometry
readOff(std::string_view bytes, const std::string& name, const ReadLimits& limits)
{
  OffLines lines(bytes, name);
  std::vector<std::string_view> tokens;
  if (!lines.next(tokens))
    fail(name, "no geometry (no OFF header)");
  OffKeyword keyword;
  if (!parseOffKeyword(tokens[0], keyword))
    fail(name, "not an OFF file (the header " + detail::quote(tokens[0]) + " is not OFF)");
  if (keyword.four || keyword.n_dim)
    fail(name, "4D and nD OFF files are not supported");
  if (tokens.size() > 1 && tokens[1] == "BINARY")
    fail(name, "binary OFF files are not supported");

  // The counts follow the keyword on the same line or on the next one.
  std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
  if (counts.empty()) {
    if (!lines.next(tokens))
      fail(name, "truncated: no vertex and face counts after the OFF header");
    counts = tokens;
  }
  std::uint64_t n_vertices = 0, n_faces = 0;
  if (counts.size() < 2 || !detail::parseUint64(counts[0], n_vertices) ||
      !detail::parseUint64(counts[1], n_faces))
    fail(name, detail::atLine(lines.lineNumber()) +
                   "expected the counts 'vertices faces [edges]' after the OFF header");

  // Each vertex line takes at least 6 bytes ("0 0 0\n"), each face line 2.
  const std::uint64_t remaining = bytes.size() - std::min(lines.offset(), bytes.size());
  std::uint64_t vertex_bytes = 0, face_bytes = 0;
  if (!detail::multiplyChecked(n_vertices, 6, vertex_bytes) ||
      !detail::multiplyChecked(n_faces, 2, face_bytes) || vertex_bytes + face_bytes > remaining + 1)
    fail(name, "OFF header declares " + std::to_string(n_vertices) + " vertices and " +
                   std::to_string(n_faces) + " faces but the file holds only " +
                   std::to_string(remaining) + " bytes of data");
  detail::checkElementLimit(n_vertices, limits, name, "vertices");
  detail::checkElementLimit(n_faces, limits, name, "faces");

  Geometry geometry;
  // Both counts are backed by the bytes that follow (checked above).
  detail::reserveLarge(geometry.points, static_cast<std::size_t>(n_vertices));
  if (keyword.normal)
    detail::reserveLarge(geometry.normals, static_cast<std::size_t>(n_vertices));
  detail::reserveLarge(geometry.triangles, static_cast<std::size_t>(n_faces));
  const std::size_t needed = 3 + (keyword.normal ? 3 : 0);
  for (std::uint64_t i = 0; i < n_vertices; ++i) {
    if (!lines.next(tokens))
      fail(name, "truncated: expected " + std::to_string(n_vertices) + " vertices, found " +
                     std::to_string(i));
    auto where = [&lines] { return detail::atLine(lines.lineNumber()); };  // for messages only
    if (tokens.size() < needed)
      fail(name, where() + "vertex " + std::to_string(i) + " has " + std::to_string(tokens.size()) +
                     " numbers, expected at least " + std::to_string(needed));
    float v[6] = {};
    for (std::size_t k = 0; k < needed; ++k)
      if (!detail::parseFloat(tokens[k], v[k]))
        fail(name,
             where() + "vertex " + std::to_string(i) + ": bad number " + detail::quote(tokens[k]));
    geometry.points.emplace_back(v[0], v[1], v[2]);
    if (keyword.normal)
      geometry.normals.emplace_back(v[3], v[4], v[5]);
    if (keyword.color && tokens.size() >= needed + 3) {
      // Geomview writes float channels in [0, 1]; many tools write integers in [0, 255].
      Eigen::Matrix<std::uint8_t, 3, 1> rgb;
      for (int c = 0; c < 3; ++c) {
        const std::string_view token = tokens[needed + c];
        std::int64_t integer = 0;
        double value = 0.0;
        if (detail::parseInt64(token, integer))
          rgb[c] = detail::colorChannel(static_cast<double>(integer), false);
        else if (detail::parseDouble(token, value))
          rgb[c] = detail::colorChannel(value, true);
        else
          fail(name,
               where() + "vertex " + std::to_string(i) + ": bad colour " + detail::quote(token));
      }
      geometry.colors.push_back(rgb);
    }
  }

  std::vector<int> corners;
  for (std::uint64_t f = 0; f < n_faces; ++f) {
    if (!lines.next(tokens))
      fail(name,
           "truncated: expected " + std::to_string(n_faces) + " faces, found " + std::to_string(f));
    auto where = [&lines] { return detail::atLine(lines.lineNumber()); };  // for messages only
    std::int64_t n = 0;
    if (!detail::parseInt64(tokens[0], n) || n < 0 ||
        static_cast<std::uint64_t>(n) > detail::kMaxPolygonCorners)
      fail(name, where() + "face " + std::to_string(f) + ": bad corner count " +
                     detail::quote(tokens[0]));
    if (tokens.size() < static_cast<std::size_t>(n) + 1)
      fail(name, where() + "face " + std::to_string(f) + " lists " + std::to_string(n) +
                     " corners but has only " + std::to_string(tokens.size() - 1));
    corners.clear();
    for (std::int64_t k = 0; k < n; ++k) {
      std::int64_t index = 0;
      if (!detail::parseInt64(tokens[1 + k], index))
        fail(name,
             where() + "face " + std::to_string(f) + ": bad index " + detail::quote(tokens[1 + k]));
      detail::checkFaceIndex(index, geometry.points.size(), static_cast<std::size_t>(f), name);
      corners.push_back(static_cast<int>(index));
    }
    detail::addPolygon(corners, geometry);
    if (geometry.triangles.size() > detail::maxCollected(limits))
      detail::checkElementLimit(geometry.triangles.size(), limits, name, "triangles");
  }
  detail::finalizeGeometry(geometry, name);
  geometry.format = FileFormat::off;
  return geometry;
}

}  // namespace io
}  // namespace pcl_grasp
