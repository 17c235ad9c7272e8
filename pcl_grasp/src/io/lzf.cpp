#include "lzf.h"

#include <cstring>

namespace pcl_grasp
{
namespace io
{
namespace detail
{
// The format of Marc Lehmann's liblzf (as used by PCL): a control byte below 32 starts a run of
// ctrl + 1 literal bytes; otherwise its top 3 bits (7 = extended by the next byte) give the length
// - 2 of a back reference whose distance - 1 is the low 5 bits and the next byte.
std::size_t
lzfDecompress(const unsigned char* in, std::size_t in_size, unsigned char* out,
              std::size_t out_size)
{
  std::size_t ip = 0, op = 0;
  while (ip < in_size) {
    const unsigned int ctrl = in[ip++];
    if (ctrl < 32) {
      const std::size_t length = ctrl + 1;
      if (length > in_size - ip || length > out_size - op)
        return 0;
      std::memcpy(out + op, in + ip, length);
      ip += length;
      op += length;
      continue;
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
    // Byte by byte: the source may overlap what is being written (a run).
    for (std::size_t k = 0; k < length; ++k, ++op)
      out[op] = out[op - distance];
  }
  return op;
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_grasp
