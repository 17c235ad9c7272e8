#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/file_format.h>

#include "reader_detail.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace pcl_grasp
{
namespace io
{
namespace
{
constexpr std::size_t kSniffBytes = 512;

// Geomview's header keyword: [ST][C][N][4][n]OFF.
bool
isOffKeyword(std::string_view token)
{
  for (const std::string_view prefix : {"ST", "C", "N", "4", "n"})
    if (token.substr(0, prefix.size()) == prefix)
      token.remove_prefix(prefix.size());
  return token == "OFF";
}

bool
extensionFormat(std::string ext, FileFormat& format)
{
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".pcd")
    format = FileFormat::pcd;
  else if (ext == ".ply")
    format = FileFormat::ply;
  else if (ext == ".obj")
    format = FileFormat::obj;
  else if (ext == ".stl")
    format = FileFormat::stl;
  else if (ext == ".off")
    format = FileFormat::off;
  else
    return false;
  return true;
}
}  // namespace

const char*
formatName(FileFormat format)
{
  switch (format) {
  case FileFormat::pcd:
    return "PCD";
  case FileFormat::ply:
    return "PLY";
  case FileFormat::obj:
    return "OBJ";
  case FileFormat::stl:
    return "STL";
  case FileFormat::off:
    return "OFF";
  }
  return "unknown";
}

bool
sniffFileFormat(const std::string& head_bytes, FileFormat& format)
{
  const std::string_view head(head_bytes.data(), std::min(head_bytes.size(), kSniffBytes));
  if (head.substr(0, 4) == "ply\n" || head.substr(0, 5) == "ply\r\n") {
    format = FileFormat::ply;
    return true;
  }
  // First token that is not in a '#' comment.
  std::size_t i = 0;
  while (i < head.size()) {
    const auto c = static_cast<unsigned char>(head[i]);
    if (c == '#') {
      while (i < head.size() && head[i] != '\n')
        ++i;
    }
    else if (std::isspace(c)) {
      ++i;
    }
    else {
      break;
    }
  }
  std::size_t end = i;
  while (end < head.size() && !std::isspace(static_cast<unsigned char>(head[end])) &&
         head[end] != '#')
    ++end;
  const std::string_view token = head.substr(i, end - i);
  if (token == "VERSION" || token == "FIELDS") {
    format = FileFormat::pcd;
    return true;
  }
  if (isOffKeyword(token)) {
    format = FileFormat::off;
    return true;
  }
  if (i == 0 && detail::equalsIgnoreCase(token, "solid") &&
      head.find("facet") != std::string_view::npos) {
    format = FileFormat::stl;
    return true;
  }
  return false;
}

FileFormat
detail::detectFormat(const std::string& path, std::string_view head)
{
  FileFormat by_extension = FileFormat::ply, by_content = FileFormat::ply;
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool sniffed = sniffFileFormat(std::string(head.substr(0, kSniffBytes)), by_content);
  if (extensionFormat(ext, by_extension)) {
    // Only a magic line of another format contradicts the extension; a missing magic line of the
    // extension's own format is reported by its reader with the details.
    if (sniffed && by_content != by_extension)
      fail(path, "the extension says " + std::string(formatName(by_extension)) +
                     " but the content is " + formatName(by_content));
    return by_extension;
  }
  if (sniffed)
    return by_content;
  fail(path, ext.empty() ? std::string("unknown format (no extension)")
                         : "unknown format (extension " + quote(ext) + ")");
}

FileFormat
detectFileFormat(const std::string& path)
{
  std::string head;
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    head.resize(kSniffBytes);
    in.read(&head[0], static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  }
  return detail::detectFormat(path, head);
}

}  // namespace io
}  // namespace pcl_grasp
