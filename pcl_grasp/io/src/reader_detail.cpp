#include "reader_detail.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <utility>

#include <sys/mman.h>
#include <unistd.h>

namespace pcl_grasp
{
namespace io
{
namespace detail
{
namespace
{
bool
isBlank(unsigned char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == 0x1a;
}

// A control byte that does not occur in text (0x1a is the DOS end-of-file mark, seen at the end of
// old text files).
bool
isBinaryByte(unsigned char c)
{
  return (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v' && c != 0x1a) ||
         c == 0x7f;
}

std::string_view
stripPlus(std::string_view token)
{
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  return token;
}

// MSVC's printf spellings of non-finite values, written by some old exporters.
bool
parseMsvcNonFinite(std::string_view token, float& value)
{
  const auto hash = token.find('#');
  if (hash == std::string_view::npos)
    return false;
  const std::string_view tail = token.substr(hash);
  const bool negative = !token.empty() && token[0] == '-';
  if (tail.rfind("#INF", 0) == 0)
    value =
        negative ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
  else if (tail.rfind("#IND", 0) == 0 || tail.rfind("#QNAN", 0) == 0 || tail.rfind("#SNAN", 0) == 0)
    value = std::numeric_limits<float>::quiet_NaN();
  else
    return false;
  return true;
}
}  // namespace

void
fail(const std::string& name, const std::string& problem)
{
  throw InputError(name + ": " + problem);
}

bool
multiplyChecked(std::uint64_t a, std::uint64_t b, std::uint64_t& product)
{
  return !__builtin_mul_overflow(a, b, &product);
}

bool
parseFloat(std::string_view token, float& value)
{
  token = stripPlus(token);
  if (token.empty())
    return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  if (result.ec == std::errc() && result.ptr == end)
    return true;
  if (result.ec == std::errc::result_out_of_range && result.ptr == end) {
    // Beyond float's range: overflow becomes infinity (dropped later as non-finite), underflow 0.
    const bool negative = token[0] == '-';
    double wide = 0.0;
    bool overflow = false;
    if (std::from_chars(token.data(), end, wide).ec == std::errc()) {
      overflow = std::fabs(wide) > 1.0;
    }
    else {
      const auto e = token.find_first_of("eE");
      if (e != std::string_view::npos)
        overflow = !(e + 1 < token.size() && token[e + 1] == '-');
      else
        overflow = token.find_first_of("123456789") < token.find('.');
    }
    const float magnitude = overflow ? std::numeric_limits<float>::infinity() : 0.f;
    value = negative ? -magnitude : magnitude;
    return true;
  }
  return parseMsvcNonFinite(token, value);
}

bool
parseDouble(std::string_view token, double& value)
{
  token = stripPlus(token);
  if (token.empty())
    return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  if (result.ec == std::errc() && result.ptr == end)
    return true;
  float narrow = 0.f;
  if (parseFloat(token, narrow)) {
    value = narrow;
    return true;
  }
  return false;
}

bool
parseInt64(std::string_view token, std::int64_t& value)
{
  token = stripPlus(token);
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return !token.empty() && result.ec == std::errc() && result.ptr == end;
}

bool
parseUint64(std::string_view token, std::uint64_t& value)
{
  token = stripPlus(token);
  if (token.empty() || token[0] == '-')
    return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

std::string
quote(std::string_view token)
{
  constexpr std::size_t max_shown = 40;
  std::string shown;
  for (const char c : token.substr(0, max_shown)) {
    const auto u = static_cast<unsigned char>(c);
    shown += (u < 0x20 || u == 0x7f) ? '?' : c;
  }
  if (token.size() > max_shown)
    shown += "...";
  return "'" + shown + "'";
}

bool
equalsIgnoreCase(std::string_view a, std::string_view b)
{
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto ca = static_cast<unsigned char>(a[i]), cb = static_cast<unsigned char>(b[i]);
    if (std::tolower(ca) != std::tolower(cb))
      return false;
  }
  return true;
}

void
splitTokens(std::string_view line, std::vector<std::string_view>& out)
{
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(static_cast<unsigned char>(line[i])))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && !isBlank(static_cast<unsigned char>(line[i])))
      ++i;
    if (i > start)
      out.push_back(line.substr(start, i - start));
  }
}

std::string
atLine(std::size_t line)
{
  return "line " + std::to_string(line) + ": ";
}

LineReader::LineReader(std::string_view text, const std::string& name, std::size_t first_line)
: text_(text), name_(name), line_number_(first_line - 1)
{}

bool
LineReader::next(std::string_view& line)
{
  if (pos_ >= text_.size())
    return false;
  ++line_number_;
  const std::size_t start = pos_;
  std::size_t i = pos_;
  while (i < text_.size() && text_[i] != '\n' && text_[i] != '\r') {
    if (isBinaryByte(static_cast<unsigned char>(text_[i])))
      fail(name_, atLine(line_number_) + "binary data (byte " +
                      std::to_string(static_cast<unsigned char>(text_[i])) + ") in a text file");
    ++i;
    if (i - start > kMaxLineBytes)
      fail(name_,
           atLine(line_number_) + "line longer than " + std::to_string(kMaxLineBytes) + " bytes");
  }
  line = text_.substr(start, i - start);
  if (i < text_.size() && text_[i] == '\r')
    ++i;
  if (i < text_.size() && text_[i] == '\n' && (i == start + line.size() || text_[i - 1] == '\r'))
    ++i;
  pos_ = i;
  return true;
}

TokenReader::TokenReader(std::string_view text, const std::string& name, std::size_t first_line)
: text_(text), name_(name), line_(first_line), token_line_(first_line)
{}

bool
TokenReader::next(std::string_view& token)
{
  while (pos_ < text_.size()) {
    const auto c = static_cast<unsigned char>(text_[pos_]);
    if (c == '\n')
      ++line_;
    else if (!isBlank(c))
      break;
    ++pos_;
  }
  if (pos_ >= text_.size())
    return false;
  const std::size_t start = pos_;
  while (pos_ < text_.size()) {
    const auto c = static_cast<unsigned char>(text_[pos_]);
    if (c == '\n' || isBlank(c))
      break;
    if (isBinaryByte(c))
      fail(name_, atLine(line_) + "binary data (byte " + std::to_string(c) + ") in a text file");
    ++pos_;
    if (pos_ - start > kMaxLineBytes)
      fail(name_, atLine(line_) + "token longer than " + std::to_string(kMaxLineBytes) + " bytes");
  }
  token = text_.substr(start, pos_ - start);
  token_line_ = line_;
  return true;
}

void
TokenReader::skipLine()
{
  while (pos_ < text_.size() && text_[pos_] != '\n')
    ++pos_;
}

void
checkElementLimit(std::uint64_t count, const ReadLimits& limits, const std::string& name,
                  const char* what)
{
  if (count > limits.max_elements)
    fail(name, std::to_string(count) + " " + what +
                   " is over ReadLimits::max_elements = " + std::to_string(limits.max_elements));
  if (count > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
    fail(name, std::to_string(count) + " " + what + " is too many for 32-bit indices");
}

void
checkFaceIndex(std::int64_t index, std::size_t n_vertices, std::size_t face,
               const std::string& name)
{
  if (index < 0 || static_cast<std::uint64_t>(index) >= n_vertices)
    fail(name, "face " + std::to_string(face) + " references vertex " + std::to_string(index) +
                   ", but the file has " + std::to_string(n_vertices) + " vertices");
}

void
addPolygon(const std::vector<int>& corners, Geometry& geometry)
{
  if (corners.size() < 3) {
    ++geometry.dropped_faces;
    return;
  }
  for (std::size_t k = 2; k < corners.size(); ++k)
    geometry.triangles.emplace_back(corners[0], corners[k - 1], corners[k]);
}

void
finalizeGeometry(Geometry& geometry, const std::string& name)
{
  const std::size_t n = geometry.points.size();
  if (n == 0)
    fail(name, "no geometry (the file holds no points)");
  if (geometry.normals.size() != n)
    geometry.normals.clear();
  if (geometry.colors.size() != n)
    geometry.colors.clear();

  // The common case, every point finite, needs no index map (a large allocation per file).
  std::size_t first_bad = 0;
  while (first_bad < n && geometry.points[first_bad].allFinite())
    ++first_bad;
  if (first_bad == n)
    return;
  std::vector<int> new_index(n, -1);
  int kept = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (geometry.points[i].allFinite())
      new_index[i] = kept++;
  geometry.dropped_non_finite += n - static_cast<std::size_t>(kept);
  if (kept == 0)
    fail(name,
         "no finite points (all " + std::to_string(n) + " have a NaN or infinite coordinate)");

  for (std::size_t i = 0; i < n; ++i) {
    const int j = new_index[i];
    if (j < 0)
      continue;
    geometry.points[j] = geometry.points[i];
    if (!geometry.normals.empty())
      geometry.normals[j] = geometry.normals[i];
    if (!geometry.colors.empty())
      geometry.colors[j] = geometry.colors[i];
  }
  geometry.points.resize(kept);
  if (!geometry.normals.empty())
    geometry.normals.resize(kept);
  if (!geometry.colors.empty())
    geometry.colors.resize(kept);

  std::size_t out = 0;
  for (std::size_t t = 0; t < geometry.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = geometry.triangles[t];
    const Eigen::Vector3i mapped(new_index[tri[0]], new_index[tri[1]], new_index[tri[2]]);
    if (mapped.minCoeff() < 0) {
      ++geometry.dropped_faces;
      continue;
    }
    geometry.triangles[out++] = mapped;
  }
  geometry.triangles.resize(out);
}

std::uint8_t
colorChannel(double value, bool is_float)
{
  if (!std::isfinite(value))
    return 0;
  if (is_float)
    value *= 255.0;
  return static_cast<std::uint8_t>(std::clamp(std::round(value), 0.0, 255.0));
}

void
adviseHugePages(const void* data, std::size_t bytes)
{
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kHugePage = 2u << 20;
  const auto first = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (first + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = (first + bytes) & ~(kHugePage - 1);
  if (end > begin)
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

ZeroedMemory::ZeroedMemory(std::size_t bytes)
{
  constexpr std::size_t kHugePage = 2u << 20;
  if (bytes < kHugePage) {
    data_ = std::calloc(bytes > 0 ? bytes : 1, 1);
    if (!data_)
      throw std::bad_alloc();
    return;
  }
  // Rounded up to whole huge pages and aligned to one, which transparent huge pages need.
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  mapped_bytes_ = rounded + kHugePage;
  mapping_ = ::mmap(nullptr, mapped_bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                    -1, 0);
  if (mapping_ == MAP_FAILED) {
    mapping_ = nullptr;
    throw std::bad_alloc();
  }
  const auto address = reinterpret_cast<std::uintptr_t>(mapping_);
  data_ = reinterpret_cast<void*>((address + kHugePage - 1) / kHugePage * kHugePage);
#ifdef MADV_HUGEPAGE
  ::madvise(data_, rounded, MADV_HUGEPAGE);  // a hint: without it the memory is just slower
#endif
}

ZeroedMemory::~ZeroedMemory()
{
  if (mapping_)
    ::munmap(mapping_, mapped_bytes_);
  else
    std::free(data_);
}

void
ZeroedMemory::swap(ZeroedMemory& other) noexcept
{
  std::swap(data_, other.data_);
  std::swap(mapping_, other.mapping_);
  std::swap(mapped_bytes_, other.mapped_bytes_);
}

std::size_t
readFully(int fd, char* data, std::size_t n, const std::string& name)
{
  std::size_t got = 0;
  while (got < n) {
    const ssize_t read = ::read(fd, data + got, n - got);
    if (read < 0 && errno == EINTR)
      continue;
    if (read < 0)
      fail(name, std::string("cannot read: ") + std::strerror(errno));
    if (read == 0)
      break;
    got += static_cast<std::size_t>(read);
  }
  return got;
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_grasp
