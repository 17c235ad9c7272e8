#include <pcl_grasp/io/stl_reader.h>

#include "reader_detail.h"

#include <array>
#include <cstring>
#include <vector>

namespace pcl_grasp
{
namespace io
{
namespace
{
using detail::fail;

constexpr std::size_t kBinaryHeaderBytes = 84;
constexpr std::size_t kBinaryTriangleBytes = 50;

/** Merges bitwise-identical corners into one vertex (STL stores every corner separately).
 *
 * An open-addressing table (linear probing, at most 70 % full) whose slots hold a vertex's key
 * bits next to its index: a lookup touches one slot (16 bytes) and never the collected points,
 * which at millions of corners are far out of cache. */
class VertexWelder
{
public:
  /** expected_vertices only sizes the first table; the caller bounds it by the file's bytes. */
  VertexWelder(Geometry& geometry, const ReadLimits& limits, const std::string& name,
               std::size_t expected_vertices = 0)
  : geometry_(geometry), limits_(limits), name_(name)
  {
    std::size_t capacity = kMinCapacity;
    while (!fits(expected_vertices, capacity))
      capacity *= 2;
    allocate(capacity);
  }

  /** Where p's lookup starts reading the table, to prefetch (a hint only: the table may grow
   * before the lookup). The caller prefetches: GCC 12 dropped a __builtin_prefetch made here, in a
   * function it had found to be pure. */
  const void* slotAddress(const Eigen::Vector3f& p) const
  {
    return &slots_[hash(keyOf(p)) & mask_];
  }

  int index(const Eigen::Vector3f& p)
  {
    const Key key = keyOf(p);
    std::size_t slot = hash(key) & mask_;
    for (;;) {
      const Slot& found = slots_[slot];
      if (found.stored == 0)
        break;
      if (sameKey(found, key))
        return static_cast<int>(found.stored - 1);
      slot = (slot + 1) & mask_;
    }
    if (geometry_.points.size() >= detail::maxCollected(limits_))
      detail::checkElementLimit(geometry_.points.size() + 1, limits_, name_, "vertices");
    const int added = static_cast<int>(geometry_.points.size());
    slots_[slot] = {key, static_cast<std::uint32_t>(added) + 1};
    geometry_.points.push_back(p);
    if (!fits(geometry_.points.size() + 1, capacity_))
      grow();
    return added;
  }

private:
  using Key = std::array<std::uint32_t, 3>;
  struct Slot
  {
    Key key;
    std::uint32_t stored;  // vertex index + 1, or 0 for an empty slot (zero-filled memory)
  };
  static constexpr std::size_t kMinCapacity = 1024;

  /** True when the (occupied) slot holds the vertex with this key. */
  static bool sameKey(const Slot& slot, const Key& key)
  {
    return slot.key[0] == key[0] && slot.key[1] == key[1] && slot.key[2] == key[2];
  }

  static bool fits(std::size_t entries, std::size_t capacity)
  {
    return entries * 10 <= capacity * 7;
  }

  static Key keyOf(const Eigen::Vector3f& p)
  {
    Key key;
    for (int k = 0; k < 3; ++k) {
      const float value = p[k] + 0.f;  // -0 and +0 weld
      std::memcpy(&key[k], &value, sizeof(float));
    }
    return key;
  }

  static std::size_t hash(const Key& k)
  {
    const std::uint64_t xy = static_cast<std::uint64_t>(k[0]) | (std::uint64_t{k[1]} << 32);
    std::uint64_t h = xy * 0x9e3779b97f4a7c15ull;
    h ^= (static_cast<std::uint64_t>(k[2]) + 0x632be59bd9b4e019ull) * 0xc2b2ae3d27d4eb4full;
    h ^= h >> 29;
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 32;
    return static_cast<std::size_t>(h);
  }

  void allocate(std::size_t capacity)
  {
    detail::ZeroedMemory(capacity * sizeof(Slot)).swap(memory_);
    slots_ = static_cast<Slot*>(memory_.data());
    capacity_ = capacity;
    mask_ = capacity - 1;
  }

  void grow()
  {
    detail::ZeroedMemory old;
    old.swap(memory_);
    const Slot* old_slots = slots_;
    const std::size_t old_capacity = capacity_;
    allocate(capacity_ * 2);
    for (std::size_t i = 0; i < old_capacity; ++i) {
      const Slot& entry = old_slots[i];
      if (entry.stored == 0)
        continue;
      std::size_t slot = hash(entry.key) & mask_;
      while (slots_[slot].stored != 0)
        slot = (slot + 1) & mask_;
      slots_[slot] = entry;
    }
  }

  Geometry& geometry_;
  const ReadLimits& limits_;
  const std::string& name_;
  detail::ZeroedMemory memory_;
  Slot* slots_ = nullptr;
  std::size_t capacity_ = 0;
  std::size_t mask_ = 0;
};

bool
looksLikeText(std::string_view head)
{
  for (const char c : head) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && u != '\t' && u != '\n' && u != '\r' && u != '\f' && u != '\v') || u == 0x7f)
      return false;
  }
  return true;
}

std::uint32_t
loadLittleEndianU32(const unsigned char* b)
{
  return static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
         (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
}

float
loadLittleEndianFloat(const unsigned char* b)
{
  const std::uint32_t bits = loadLittleEndianU32(b);
  float value;
  std::memcpy(&value, &bits, sizeof(float));
  return value;
}

Geometry
readBinaryStl(std::string_view bytes, const std::string& name, const ReadLimits& limits)
{
  if (bytes.size() < kBinaryHeaderBytes)
    fail(name, "truncated: a binary STL needs an 84-byte header, the file has " +
                   std::to_string(bytes.size()) + " bytes");
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint64_t n = loadLittleEndianU32(data + 80);
  const std::uint64_t available = bytes.size() - kBinaryHeaderBytes;
  if (n * kBinaryTriangleBytes > available)
    fail(name, "STL header declares " + std::to_string(n) + " triangles but the file holds only " +
                   std::to_string(available) + " bytes of data (" +
                   std::to_string(available / kBinaryTriangleBytes) + " triangles)");
  detail::checkElementLimit(n, limits, name, "triangles");
  Geometry geometry;
  // A closed mesh has about half as many vertices as triangles; n is backed by the file's bytes.
  const std::size_t expected_vertices = static_cast<std::size_t>(n / 2 + n / 32 + 16);
  detail::reserveLarge(geometry.points, expected_vertices);
  VertexWelder welder(geometry, limits, name, expected_vertices);
  detail::reserveLarge(geometry.triangles, static_cast<std::size_t>(n));
  geometry.triangles.resize(static_cast<std::size_t>(n));
  Eigen::Vector3i* triangles = geometry.triangles.data();
  auto cornerOf = [data](std::uint64_t t, int c) -> Eigen::Vector3f {
    const unsigned char* corner =
        data + kBinaryHeaderBytes + t * kBinaryTriangleBytes + 12 * (c + 1);  // after the normal
    return {loadLittleEndianFloat(corner), loadLittleEndianFloat(corner + 4),
            loadLittleEndianFloat(corner + 8)};
  };
  // The lookups of a large mesh miss the cache; starting those of a triangle a few ahead overlaps
  // them instead of waiting for each in turn.
  constexpr std::uint64_t kPrefetchAhead = 24;
  for (std::uint64_t t = 0; t < n; ++t) {
    // The file's bytes too: the CPU's own prefetcher stops at every 4 KiB page of the mapping.
    if (t + 4 * kPrefetchAhead < n)
      __builtin_prefetch(data + kBinaryHeaderBytes +
                         (t + 4 * kPrefetchAhead) * kBinaryTriangleBytes);
    if (t + kPrefetchAhead < n)
      for (int c = 0; c < 3; ++c)
        __builtin_prefetch(welder.slotAddress(cornerOf(t + kPrefetchAhead, c)));
    Eigen::Vector3i& triangle = triangles[t];
    for (int c = 0; c < 3; ++c)
      triangle[c] = welder.index(cornerOf(t, c));
  }
  return geometry;
}

Geometry
readAsciiStl(std::string_view bytes, const std::string& name, const ReadLimits& limits)
{
  Geometry geometry;
  VertexWelder welder(geometry, limits, name);
  detail::TokenReader tokens(bytes, name);
  std::string_view token;
  auto expect = [&](std::string_view keyword, const char* context) {
    if (!tokens.next(token))
      fail(name, std::string("truncated: the file ends inside ") + context);
    if (!detail::equalsIgnoreCase(token, keyword))
      fail(name, detail::atLine(tokens.lineNumber()) + "expected '" + std::string(keyword) +
                     "' in " + context + ", found " + detail::quote(token));
  };
  auto number = [&](const char* context) {
    float value = 0.f;
    if (!tokens.next(token))
      fail(name, std::string("truncated: the file ends inside ") + context);
    if (!detail::parseFloat(token, value))
      fail(name, detail::atLine(tokens.lineNumber()) + "bad number " + detail::quote(token) +
                     " in " + context);
    return value;
  };

  std::vector<int> corners;
  bool in_solid = false;
  std::size_t facet = 0;
  while (tokens.next(token)) {
    if (!in_solid) {
      if (!detail::equalsIgnoreCase(token, "solid"))
        fail(name, detail::atLine(tokens.lineNumber()) + "expected 'solid', found " +
                       detail::quote(token));
      tokens.skipLine();  // the solid's name
      in_solid = true;
      continue;
    }
    if (detail::equalsIgnoreCase(token, "endsolid")) {
      tokens.skipLine();
      in_solid = false;
      continue;
    }
    if (!detail::equalsIgnoreCase(token, "facet"))
      fail(name, detail::atLine(tokens.lineNumber()) + "expected 'facet' or 'endsolid', found " +
                     detail::quote(token));
    const std::string context = "facet " + std::to_string(facet);
    expect("normal", context.c_str());
    for (int k = 0; k < 3; ++k)
      number(context.c_str());
    expect("outer", context.c_str());
    expect("loop", context.c_str());
    corners.clear();
    for (;;) {
      if (!tokens.next(token))
        fail(name, "truncated: the file ends inside " + context);
      if (detail::equalsIgnoreCase(token, "endloop"))
        break;
      if (!detail::equalsIgnoreCase(token, "vertex"))
        fail(name, detail::atLine(tokens.lineNumber()) + "expected 'vertex' or 'endloop' in " +
                       context + ", found " + detail::quote(token));
      Eigen::Vector3f p;
      for (int k = 0; k < 3; ++k)
        p[k] = number(context.c_str());
      if (corners.size() >= detail::kMaxPolygonCorners)
        fail(name, context + " has more than " + std::to_string(detail::kMaxPolygonCorners) +
                       " vertices");
      corners.push_back(welder.index(p));
    }
    expect("endfacet", context.c_str());
    detail::addPolygon(corners, geometry);
    if (geometry.triangles.size() > detail::maxCollected(limits))
      detail::checkElementLimit(geometry.triangles.size(), limits, name, "triangles");
    ++facet;
  }
  if (in_solid)
    fail(name, "truncated: no 'endsolid' after " + std::to_string(facet) + " facets");
  return geometry;
}
}  // namespace

Geometry
readStl(std::string_view bytes, const std::string& name, const ReadLimits& limits)
{
  // Some binary STLs start with "solid" too; their float data is never all text.
  const bool starts_solid =
      bytes.size() >= 5 && detail::equalsIgnoreCase(bytes.substr(0, 5), "solid");
  const bool ascii = starts_solid && looksLikeText(std::string_view(bytes).substr(0, 1024));
  Geometry geometry =
      ascii ? readAsciiStl(bytes, name, limits) : readBinaryStl(bytes, name, limits);
  detail::finalizeGeometry(geometry, name);
  geometry.format = FileFormat::stl;
  return geometry;
}

}  // namespace io
}  // namespace pcl_grasp
