#include <pcl_grasp/io/obj_reader.h>

#include "reader_detail.h"

namespace pcl_grasp
{
namespace io
{
using detail::fail;

Geometry
readObj(std::string_view bytes, const std::string& name, const ReadLimits& limits)
{
  Geometry geometry;
  detail::LineReader lines(bytes, name);
  std::vector<std::string_view> tokens;
  std::vector<int> corners;
  std::string joined;
  bool every_vertex_has_color = true;
  std::size_t face_number = 0;
  std::string_view line;
  while (lines.next(line)) {
    if (!line.empty() && line.back() == '\\') {
      // A trailing backslash continues the statement on the next line.
      joined.assign(line.substr(0, line.size() - 1));
      std::string_view more;
      while (!joined.empty() && lines.next(more)) {
        const bool continues = !more.empty() && more.back() == '\\';
        joined += ' ';
        joined.append(more.substr(0, more.size() - (continues ? 1 : 0)));
        if (joined.size() > detail::kMaxLineBytes)
          fail(name, detail::atLine(lines.lineNumber()) + "continued line longer than " +
                         std::to_string(detail::kMaxLineBytes) + " bytes");
        if (!continues)
          break;
      }
      line = joined;
    }
    line = line.substr(0, line.find('#'));
    detail::splitTokens(line, tokens);
    if (tokens.empty())
      continue;
    // Built only for a message: formatting it for every line cost more than parsing the line.
    auto where = [&lines] { return detail::atLine(lines.lineNumber()); };

    if (tokens[0] == "v") {
      Eigen::Vector3f p;
      if (tokens.size() < 4)
        fail(name, where() + "vertex with fewer than 3 coordinates");
      for (int k = 0; k < 3; ++k)
        if (!detail::parseFloat(tokens[1 + k], p[k]))
          fail(name, where() + "bad vertex coordinate " + detail::quote(tokens[1 + k]));
      if (geometry.points.size() >= detail::maxCollected(limits))
        detail::checkElementLimit(geometry.points.size() + 1, limits, name, "vertices");
      geometry.points.push_back(p);
      // "v x y z r g b" (colours in [0, 1]) as written by MeshLab and others.
      if (every_vertex_has_color && tokens.size() == 7) {
        Eigen::Matrix<std::uint8_t, 3, 1> rgb;
        for (int k = 0; k < 3; ++k) {
          double value = 0.0;
          if (!detail::parseDouble(tokens[4 + k], value))
            fail(name, where() + "bad vertex colour " + detail::quote(tokens[4 + k]));
          rgb[k] = detail::colorChannel(value, true);
        }
        geometry.colors.push_back(rgb);
      }
      else {
        every_vertex_has_color = false;
      }
    }
    else if (tokens[0] == "f") {
      corners.clear();
      const std::size_t n_defined = geometry.points.size();
      for (std::size_t k = 1; k < tokens.size(); ++k) {
        const std::string_view index_text = tokens[k].substr(0, tokens[k].find('/'));
        std::int64_t index = 0;
        if (!detail::parseInt64(index_text, index))
          fail(name, where() + "face " + std::to_string(face_number) + ": bad corner " +
                         detail::quote(tokens[k]));
        if (index == 0)
          fail(name, where() + "face " + std::to_string(face_number) +
                         " uses vertex index 0 (OBJ indices start at 1)");
        // Negative indices count back from the last vertex defined so far.
        const std::int64_t resolved =
            index > 0 ? index - 1 : static_cast<std::int64_t>(n_defined) + index;
        if (resolved < 0 || static_cast<std::uint64_t>(resolved) >= n_defined)
          fail(name, where() + "face " + std::to_string(face_number) + " references vertex " +
                         std::to_string(index) + ", but only " + std::to_string(n_defined) +
                         " vertices are defined before it");
        if (corners.size() >= detail::kMaxPolygonCorners)
          fail(name, where() + "face " + std::to_string(face_number) + " has more than " +
                         std::to_string(detail::kMaxPolygonCorners) + " corners");
        corners.push_back(static_cast<int>(resolved));
      }
      detail::addPolygon(corners, geometry);
      if (geometry.triangles.size() > detail::maxCollected(limits))
        detail::checkElementLimit(geometry.triangles.size(), limits, name, "triangles");
      ++face_number;
    }
    // Everything else (vt, vn, g, o, s, usemtl, mtllib, l, p, curves, ...) carries no geometry
    // that the loader uses.
  }
  if (!every_vertex_has_color)
    geometry.colors.clear();
  detail::finalizeGeometry(geometry, name);
  geometry.format = FileFormat::obj;
  return geometry;
}

}  // namespace io
}  // namespace pcl_grasp
