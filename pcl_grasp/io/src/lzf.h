#pragma once

// LZF decompression for PCD binary_compressed data; not installed.

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>

namespace pcl_grasp
{
namespace io
{
namespace detail
{
/** Maximum ratio of decompressed to compressed bytes that LZF can reach (a 3-byte back
 * reference expands to at most 264 bytes). */
constexpr std::size_t kMaxLzfExpansion = 88;

// The format of Marc Lehmann's liblzf (as used by PCL): a control byte below 32 starts a run of
// ctrl + 1 literal bytes; otherwise its top 3 bits (7 = extended by the next byte) give the length
// - 2 of a back reference whose distance - 1 is the low 5 bits and the next byte.

/** Decodes the control unit at in[ip] (ip moves past it) into out, which lies op bytes into the
 * decompressed data (a back reference reads the bytes before out) of at most out_size bytes.
 * Returns the bytes written (every unit writes at least one), or 0 if the unit is corrupt or
 * does not fit. */
inline std::size_t
lzfDecodeUnit(const unsigned char* in, std::size_t in_size, std::size_t& ip, unsigned char* out,
              std::size_t op, std::size_t out_size)
{
  const unsigned int ctrl = in[ip++];
  if (ctrl < 32) {
    const std::size_t length = ctrl + 1;
    if (length > in_size - ip || length > out_size - op)
      return 0;
    std::memcpy(out, in + ip, length);
    ip += length;
    return length;
  }
  std::size_t length = ctrl >> 5;
  if (length == 7) {
    if (ip >= in_size)
      return 0;
    length += in[ip++];
  }
  if (ip >= in_size)
    return 0;
  const std::size_t distance = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
  length += 2;
  if (distance > op || length > out_size - op)
    return 0;
  if (distance >= length) {
    std::memcpy(out, out - distance, length);
  }
  else {
    // Byte by byte: the source overlaps what is being written (a run).
    const unsigned char* source = out - distance;
    for (std::size_t k = 0; k < length; ++k)
      out[k] = source[k];
  }
  return length;
}

/** Decompresses in into out, bounds-checking every read and write; returns the bytes written, or
 * 0 if the data is corrupt or does not fit into out_size. */
inline std::size_t
lzfDecompress(const unsigned char* in, std::size_t in_size, unsigned char* out,
              std::size_t out_size)
{
  std::size_t ip = 0, op = 0;
  while (ip < in_size) {
    const std::size_t written = lzfDecodeUnit(in, in_size, ip, out + op, op, out_size);
    if (written == 0)
      return 0;
    op += written;
  }
  return op;
}

/** Decompresses in, which must decompress to exactly out_size bytes, through a small sliding
 * window instead of a buffer of out_size bytes (fresh memory, slow to fault in at millions of
 * points). The output goes, in order and in pieces, to consume(data, size, offset): size bytes
 * at offset of the decompressed data. consume returns how many leading bytes it used; the rest
 * (at most 64 bytes) is offered again, extended, with the next piece, and must all be used by
 * the last call. Returns false if the data is corrupt or does not decompress to out_size bytes,
 * the same conditions under which lzfDecompress fails (consume may have seen a prefix). */
template <typename Consume>
bool
lzfDecompressStreaming(const unsigned char* in, std::size_t in_size, std::size_t out_size,
                       Consume&& consume)
{
  constexpr std::size_t kHistory = 8192;  // longest back reference distance
  constexpr std::size_t kMaxRun = 264;    // most bytes one control byte produces
  constexpr std::size_t kMaxKept = 64;    // most bytes consume may leave
  constexpr std::size_t kCapacity = 64 * 1024;
  static_assert(kHistory + kMaxKept + kMaxRun < kCapacity, "window too small");
  // Below malloc's mmap threshold: recycled from load to load rather than faulted in afresh.
  std::unique_ptr<unsigned char[]> window(new unsigned char[kCapacity]);
  std::size_t base = 0;  // offset of window[0] in the decompressed data
  std::size_t op = 0;    // bytes decompressed so far
  std::size_t done = 0;  // bytes consumed so far
  auto flush = [&] {
    done += consume(window.get() + (done - base), op - done, done);
  };
  std::size_t ip = 0;
  while (ip < in_size) {
    if (op - base + kMaxRun > kCapacity) {
      flush();
      if (op - done > kMaxKept)
        return false;  // consume broke its contract
      const std::size_t keep_from = std::min(done, op - std::min(op, kHistory));
      std::memmove(window.get(), window.get() + (keep_from - base), op - keep_from);
      base = keep_from;
    }
    const std::size_t written =
        lzfDecodeUnit(in, in_size, ip, window.get() + (op - base), op, out_size);
    if (written == 0)
      return false;
    op += written;
  }
  if (op != out_size)
    return false;
  flush();
  return done == op;
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_grasp
