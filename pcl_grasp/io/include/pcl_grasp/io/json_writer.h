#pragma once

#include <cmath>
#include <cstdio>
#include <string>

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

}  // namespace io
}  // namespace pcl_grasp
