#include "text_format.h"

#include <pcl_grasp/core/errors.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <locale>
#include <sstream>
#include <system_error>

namespace pcl_grasp
{
namespace detail
{
std::string
formatDouble(double value)
{
  if (std::isnan(value))
    return "nan";
  if (std::isinf(value))
    return value > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(std::numeric_limits<double>::max_digits10);
  out << value;
  return out.str();
}

bool
parseDouble(const std::string& token, double& value)
{
  if (token.empty())
    return false;
  const char* first = token.data();
  const char* last = first + token.size();
  // from_chars rejects a leading '+', which printf-style writers (and people) may emit.
  if (*first == '+')
    ++first;
  const auto result = std::from_chars(first, last, value);
  return result.ec == std::errc() && result.ptr == last;
}

bool
parseLongLong(const std::string& token, long long& value)
{
  if (token.empty())
    return false;
  const char* first = token.data();
  const char* last = first + token.size();
  if (*first == '+')
    ++first;
  const auto result = std::from_chars(first, last, value);
  return result.ec == std::errc() && result.ptr == last;
}

bool
parseInt(const std::string& token, int& value)
{
  long long wide = 0;
  if (!parseLongLong(token, wide) || wide < std::numeric_limits<int>::min() ||
      wide > std::numeric_limits<int>::max())
    return false;
  value = static_cast<int>(wide);
  return true;
}

std::vector<std::string>
splitWhitespace(const std::string& line)
{
  std::vector<std::string> tokens;
  std::string current;
  for (const char c : line) {
    if (c == ' ' || c == '\t' || c == '\r') {
      if (!current.empty())
        tokens.push_back(std::move(current));
      current.clear();
    }
    else
      current.push_back(c);
  }
  if (!current.empty())
    tokens.push_back(std::move(current));
  return tokens;
}

std::vector<std::string>
splitLines(const std::string& text)
{
  std::vector<std::string> lines;
  std::string::size_type start = 0;
  while (start < text.size()) {
    const auto end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

std::string
readModelFile(const std::string& path, const std::string& what, std::size_t max_bytes)
{
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw ModelError(what + " " + path + ": missing (not a regular file)");
  const auto size = std::filesystem::file_size(path, error);
  if (error)
    throw ModelError(what + " " + path + ": cannot read its size: " + error.message());
  if (size > max_bytes)
    throw ModelError(what + " " + path + ": " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(max_bytes) + " allowed");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ModelError(what + " " + path + ": cannot be opened");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad())
    throw ModelError(what + " " + path + ": read error");
  if (text.size() > max_bytes)
    throw ModelError(what + " " + path + ": larger than the " + std::to_string(max_bytes) +
                     " bytes allowed");
  if (text.find('\0') != std::string::npos)
    throw ModelError(what + " " + path + ": holds a NUL byte (not a text file)");
  return text;
}

void
writeModelFile(const std::string& path, const std::string& what, const std::string& text)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw ModelError(what + " " + path + ": cannot be opened for writing");
  out << text;
  out.flush();
  if (!out)
    throw ModelError(what + " " + path + ": write error");
}

}  // namespace detail
}  // namespace pcl_grasp
