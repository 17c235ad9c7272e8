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

#include <fcntl.h>
#include <unistd.h>

namespace pcl_grasp
{
namespace io
{
namespace
{
// Files up to this size are read into the calling thread's retained buffer; larger ones into fresh
// memory on huge pages, released after parsing. (Mapping large files instead was no faster here,
// and a mapped file truncated by another process mid-parse kills the reader with SIGBUS.)
constexpr std::size_t kMaxRetainedBytes = 16u << 20;

/** Checks that path names a non-empty regular file within limits; returns its size. */
std::uintmax_t
checkedFileSize(const std::string& path, const ReadLimits& limits)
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
  return size;
}

/** Reads the whole file, of size bytes as checkedFileSize found, into bytes (resized to the file
 * size; its capacity is reused). */
void
readFileInto(const std::string& path, std::uintmax_t size, std::string& bytes)
{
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

/** A file descriptor, closed on scope exit. */
class FileDescriptor
{
public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor()
  {
    if (fd_ >= 0)
      ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

private:
  int fd_;
};

/** Reads size bytes of fd into fresh memory advised onto huge pages: a page fault per 2 MiB
 * instead of one per 4 KiB. Fails naming path when the file holds fewer bytes than that. */
class LargeFileBytes
{
public:
  LargeFileBytes(int fd, std::size_t size, const std::string& path) : memory_(size), size_(size)
  {
    const std::size_t got = detail::readFully(fd, static_cast<char*>(memory_.data()), size, path);
    if (got != size)
      detail::fail(path, "read " + std::to_string(got) + " of " + std::to_string(size) + " bytes");
  }
  std::string_view bytes() const { return {static_cast<const char*>(memory_.data()), size_}; }

private:
  detail::ZeroedMemory memory_;
  std::size_t size_;
};
}  // namespace

std::string
readFileBytes(const std::string& path, const ReadLimits& limits)
{
  std::string bytes;
  readFileInto(path, checkedFileSize(path, limits), bytes);
  return bytes;
}

Geometry
readGeometryFromBuffer(std::string_view bytes, FileFormat format, const std::string& name,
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
  const std::uintmax_t size = checkedFileSize(path, limits);
  if (size > kMaxRetainedBytes) {
    const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (fd.get() < 0)
      detail::fail(path, std::string("cannot open: ") + std::strerror(errno));
    const LargeFileBytes file(fd.get(), static_cast<std::size_t>(size), path);
    const FileFormat format = detail::detectFormat(path, file.bytes());
    return readGeometryFromBuffer(file.bytes(), format, path, limits);
  }
  ScratchBuffer scratch;
  std::string& bytes = scratch.bytes();
  readFileInto(path, size, bytes);
  const FileFormat format = detail::detectFormat(path, bytes);
  return readGeometryFromBuffer(bytes, format, path, limits);
}

}  // namespace io
}  // namespace pcl_grasp
