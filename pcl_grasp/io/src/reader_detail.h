#pragma once

// Shared by the format readers; not installed. Everything here works on a byte buffer already in
// memory and never trusts a count that the buffer's size cannot back.

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/geometry.h>
#include <pcl_grasp/io/impl/large_buffers.hpp>

#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace pcl_grasp
{
namespace io
{
namespace detail
{
/** Longest text line (or token) accepted by the text readers. */
constexpr std::size_t kMaxLineBytes = 1u << 20;
/** Most corners a single polygon (or entries a single PLY list) may have. */
constexpr std::uint64_t kMaxPolygonCorners = 1u << 16;

[[noreturn]] void fail(const std::string& name, const std::string& problem);

/** a * b, or false on overflow. */
bool multiplyChecked(std::uint64_t a, std::uint64_t b, std::uint64_t& product);

/** Full-token number parsers: no leading or trailing junk; a leading '+' is accepted; nan, inf
 * and the MSVC spellings (1.#INF, -1.#IND, 1.#QNAN) parse as non-finite floats. */
bool parseFloat(std::string_view token, float& value);
bool parseDouble(std::string_view token, double& value);
bool parseInt64(std::string_view token, std::int64_t& value);
bool parseUint64(std::string_view token, std::uint64_t& value);

/** The token quoted and cut to a readable length, for messages. */
std::string quote(std::string_view token);

bool equalsIgnoreCase(std::string_view a, std::string_view b);

/** Splits at blanks (space, tab, \r, \f, \v) into out (cleared first). */
void splitTokens(std::string_view line, std::vector<std::string_view>& out);

/** Reads a text buffer line by line (\n, \r\n or a lone \r end a line) and counts lines. Throws,
 * naming the line, on a NUL or other control byte (binary data in a text file) and on a line over
 * kMaxLineBytes. */
class LineReader
{
public:
  LineReader(std::string_view text, const std::string& name, std::size_t first_line = 1);
  /** Next line without its terminator; false at the end. */
  bool next(std::string_view& line);
  /** Number of the line last returned (1-based). */
  std::size_t lineNumber() const { return line_number_; }
  std::size_t offset() const { return pos_; }

private:
  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t line_number_;
};

/** Reads whitespace-separated tokens across lines, with the same checks as LineReader. */
class TokenReader
{
public:
  TokenReader(std::string_view text, const std::string& name, std::size_t first_line = 1);
  /** Next token; false at the end. */
  bool next(std::string_view& token);
  /** Skips the rest of the current line (after the last token returned). */
  void skipLine();
  /** Line of the last token returned (1-based). */
  std::size_t lineNumber() const { return token_line_; }

private:
  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t token_line_ = 1;
};

/** "line N: " for messages. */
std::string atLine(std::size_t line);

/** Throws "<name>: <what> count N is over ReadLimits::max_elements = M" when count is too big. */
void checkElementLimit(std::uint64_t count, const ReadLimits& limits, const std::string& name,
                       const char* what);

/** Throws "<name>: face F references vertex V, but the file has N vertices" unless index < n. */
void checkFaceIndex(std::int64_t index, std::size_t n_vertices, std::size_t face,
                    const std::string& name);

/** Fan-triangulates a polygon of already checked corners into geometry.triangles; a polygon
 * with fewer than 3 corners is counted in dropped_faces. */
void addPolygon(const std::vector<int>& corners, Geometry& geometry);

/** Removes points with a non-finite coordinate (with their normals, colours and the faces using
 * them) and counts them; drops normals/colours that are not one per point. Throws
 * "<name>: no geometry" for a file without points and "<name>: no finite points" when none is
 * left. */
void finalizeGeometry(Geometry& geometry, const std::string& name);

/** A file value as a float; values beyond float's range become infinities (dropped later as
 * non-finite) instead of undefined behaviour. Inline: it runs once per coordinate. */
inline float
toFloat(double value)
{
  if (value > std::numeric_limits<float>::max())
    return std::numeric_limits<float>::infinity();
  if (value < std::numeric_limits<float>::lowest())
    return -std::numeric_limits<float>::infinity();
  return static_cast<float>(value);
}

/** The most vertices (or triangles) a reader may collect: the limit, and no more than 32-bit
 * indices can address. */
inline std::uint64_t
maxCollected(const ReadLimits& limits)
{
  return std::min<std::uint64_t>(limits.max_elements,
                                 static_cast<std::uint64_t>(std::numeric_limits<int>::max()));
}

/** 8-bit colour channel from a file value: integers as they are, floats in [0, 1] scaled by 255;
 * clamped. */
std::uint8_t colorChannel(double value, bool is_float);

/** Zero-filled scratch memory: a large table that is accessed at random (the STL welder's), or a
 * large file's bytes.
 *
 * From 2 MiB up it is mapped directly and advised onto transparent huge pages: at millions of
 * entries each lookup otherwise misses the TLB too, which on a virtual machine costs more than the
 * cache miss, and filling it faults once per 2 MiB instead of once per 4 KiB. Smaller blocks
 * come from calloc. Throws std::bad_alloc when out of memory. */
class ZeroedMemory
{
public:
  ZeroedMemory() = default;
  explicit ZeroedMemory(std::size_t bytes);
  ~ZeroedMemory();
  ZeroedMemory(const ZeroedMemory&) = delete;
  ZeroedMemory& operator=(const ZeroedMemory&) = delete;
  void swap(ZeroedMemory& other) noexcept;
  void* data() const { return data_; }

private:
  void* data_ = nullptr;
  void* mapping_ = nullptr;  // the whole mapping (data_ is aligned inside it), or null: calloc
  std::size_t mapped_bytes_ = 0;
};

}  // namespace detail
}  // namespace io
}  // namespace pcl_grasp

namespace pcl_grasp
{
namespace io
{
namespace detail
{
/** detectFileFormat on a file's first bytes (head, possibly empty when not readable). */
FileFormat detectFormat(const std::string& path, std::string_view head);

/** Reads up to n bytes of fd into data, retrying interrupted and short reads; returns how many it
 * read (fewer only at the end of the file). Throws "<name>: cannot read: <reason>". */
std::size_t readFully(int fd, char* data, std::size_t n, const std::string& name);

}  // namespace detail
}  // namespace io
}  // namespace pcl_grasp
