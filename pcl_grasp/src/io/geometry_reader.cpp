#include <pcl_grasp/io/geometry_reader.h>
#include <pcl_grasp/io/obj_reader.h>
#include <pcl_grasp/io/off_reader.h>
#include <pcl_grasp/io/pcd_reader.h>
#include <pcl_grasp/io/ply_reader.h>
#include <pcl_grasp/io/stl_reader.h>

#include "reader_detail.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace pcl_grasp
{
namespace io
{
namespace
{
// Files up to this size keep their read buffer for the thread's next load. Reading into fresh
// memory costs a page fault per 4 KiB (and glibc hands large blocks back to the OS on free), which
// dominated the load time of large files; reusing the buffer makes repeated loads linear.
constexpr std::size_t kMaxRetainedBytes = 16u << 20;

/** Reads the whole file into bytes (resized to the file size; its capacity is reused). */
void
readFileInto(const std::string& path, const ReadLimits& limits, std::string& bytes)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (path.empty() || !fs::exists(status))
    detail::fail(path, "file not found");
  if (fs::is_directory(status))
    detail::fail(path, "is a directory, not a file");
  if (!fs::is_regular_file(status))
    detail::fail(path, "not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec)
    detail::fail(path, "cannot read the file size: " + ec.message());
  if (size == 0)
    detail::fail(path, "empty file");
  if (size > limits.max_file_bytes)
    detail::fail(path, "file is " + std::to_string(size) +
                           " bytes, over ReadLimits::max_file_bytes = " +
                           std::to_string(limits.max_file_bytes));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    detail::fail(path, std::string("cannot open: ") + std::strerror(errno));
  bytes.resize(static_cast<std::size_t>(size));
  in.read(&bytes[0], static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size)
    detail::fail(path,
                 "read " + std::to_string(in.gcount()) + " of " + std::to_string(size) + " bytes");
}

/** The calling thread's reusable read buffer; released on scope exit when it grew too large. */
class ScratchBuffer
{
public:
  ScratchBuffer() : bytes_(buffer()) {}
  ~ScratchBuffer()
  {
    if (bytes_.capacity() > kMaxRetainedBytes)
      std::string().swap(bytes_);
  }
  ScratchBuffer(const ScratchBuffer&) = delete;
  ScratchBuffer& operator=(const ScratchBuffer&) = delete;
  std::string& bytes() { return bytes_; }

private:
  static std::string& buffer()
  {
    thread_local std::string bytes;
    return bytes;
  }
  std::string& bytes_;
};
}  // namespace

std::string
readFileBytes(const std::string& path, const ReadLimits& limits)
{
  std::string bytes;
  readFileInto(path, limits, bytes);
  return bytes;
}

Geometry
readGeometryFromBuffer(const std::string& bytes, FileFormat format, const std::string& name,
                       const ReadLimits& limits)
{
  if (bytes.empty())
    detail::fail(name, "empty file");
  if (bytes.size() > limits.max_file_bytes)
    detail::fail(name, "file is " + std::to_string(bytes.size()) +
                           " bytes, over ReadLimits::max_file_bytes = " +
                           std::to_string(limits.max_file_bytes));
  Geometry geometry;
  switch (format) {
  case FileFormat::pcd:
    geometry = readPcd(bytes, name, limits);
    break;
  case FileFormat::ply:
    geometry = readPly(bytes, name, limits);
    break;
  case FileFormat::obj:
    geometry = readObj(bytes, name, limits);
    break;
  case FileFormat::stl:
    geometry = readStl(bytes, name, limits);
    break;
  case FileFormat::off:
    geometry = readOff(bytes, name, limits);
    break;
  }
  geometry.format = format;
  return geometry;
}

Geometry
readGeometry(const std::string& path, const ReadLimits& limits)
{
  ScratchBuffer scratch;
  std::string& bytes = scratch.bytes();
  readFileInto(path, limits, bytes);
  const FileFormat format = detail::detectFormat(path, bytes);
  return readGeometryFromBuffer(bytes, format, path, limits);
}

}  // namespace io
}  // namespace pcl_grasp
