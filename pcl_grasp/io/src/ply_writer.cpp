#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/ply_writer.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>

namespace pcl_grasp
{
namespace io
{
namespace
{
bool
hostIsLittleEndian()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

template <typename T>
void
writeBinary(std::ofstream& out, T value, bool swap)
{
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (swap)
    std::reverse(bytes, bytes + sizeof(T));
  out.write(reinterpret_cast<const char*>(bytes), sizeof(T));
}
}  // namespace

void
writePlyMesh(const std::string& path, const TriangleMesh& mesh, PlyEncoding encoding)
{
  std::ofstream out(path, std::ios::binary);
  if (!out)
    throw InputError(path + ": cannot open for writing");
  const char* format = encoding == PlyEncoding::ascii                  ? "ascii"
                       : encoding == PlyEncoding::binary_little_endian ? "binary_little_endian"
                                                                       : "binary_big_endian";
  out << "ply\nformat " << format << " 1.0\ncomment written by pcl_grasp\n"
      << "element vertex " << mesh.vertices.size() << "\nproperty float x\nproperty float y\n"
      << "property float z\nelement face " << mesh.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  if (encoding == PlyEncoding::ascii) {
    out << std::setprecision(std::numeric_limits<float>::max_digits10);
    for (const auto& v : mesh.vertices)
      out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const auto& t : mesh.triangles)
      out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  else {
    const bool swap = hostIsLittleEndian() != (encoding == PlyEncoding::binary_little_endian);
    for (const auto& v : mesh.vertices)
      for (int k = 0; k < 3; ++k)
        writeBinary<float>(out, v[k], swap);
    for (const auto& t : mesh.triangles) {
      writeBinary<std::uint8_t>(out, 3, false);
      for (int k = 0; k < 3; ++k)
        writeBinary<std::int32_t>(out, t[k], swap);
    }
  }
  if (!out)
    throw InputError(path + ": write failed");
}

}  // namespace io
}  // namespace pcl_grasp
