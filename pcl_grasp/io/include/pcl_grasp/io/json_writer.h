#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace pcl_grasp
{
namespace io
{
/** A JSON string literal of text (quotes, backslashes and control characters escaped). */
inline std::string
jsonString(const std::string& text)
{
  std::string out = "\"";
  for (const unsigned char c : text) {
    switch (c) {
    case '"':
      out += "\\\"";
      break;
    case '\\':
      out += "\\\\";
      break;
    case '\n':
      out += "\\n";
      break;
    case '\t':
      out += "\\t";
      break;
    case '\r':
      out += "\\r";
      break;
    default:
      if (c < 0x20) {
        char buffer[8];
        std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
        out += buffer;
      }
      else
        out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

/** A JSON number with up to `digits` significant digits; null for NaN or infinity (which JSON
 * cannot hold). Independent of the process locale. */
inline std::string
jsonNumber(double value, int digits = 6)
{
  if (!std::isfinite(value))
    return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
  std::string text = buffer;
  for (auto& c : text)
    if (c == ',')
      c = '.';
  return text;
}

/** "true" or "false". */
inline std::string
jsonBool(bool value)
{
  return value ? "true" : "false";
}

/** [x,y,z], each a jsonNumber of `digits` significant digits. */
inline std::string
jsonVector(const Eigen::Vector3f& v, int digits = 6)
{
  return "[" + jsonNumber(v.x(), digits) + "," + jsonNumber(v.y(), digits) + "," +
         jsonNumber(v.z(), digits) + "]";
}

/** A JSON array of string literals. */
inline std::string
jsonStrings(const std::vector<std::string>& values)
{
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    out += (i ? "," : "") + jsonString(values[i]);
  return out + "]";
}

}  // namespace io
}  // namespace pcl_grasp
