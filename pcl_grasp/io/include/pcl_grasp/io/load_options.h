#pragma once

#include <pcl_grasp/io/geometry.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <string>

namespace pcl_grasp
{
namespace io
{
/** How a file is turned into an object on load. A file point maps to
 * p_out = scale_to_m * (rotation * p_file), in metres with +Z up. */
struct LoadOptions
{
  std::size_t mesh_points = 5000;  ///< points sampled from a mesh file (by area); > 0
  std::uint32_t seed = 0;          ///< seed of the mesh sampler
  double scale_to_m = 1.0;         ///< file units to metres (0.001 for mm, see parseUnitScale); > 0
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  ///< file frame to +Z-up frame; proper
  ReadLimits limits;                                       ///< bounds on the file read
};

/** What a load found; filled by loadObject when asked. */
struct LoadReport
{
  FileFormat format = FileFormat::ply;
  std::size_t vertices = 0;            ///< finite vertices (or points) in the file
  std::size_t faces = 0;               ///< triangles after fan triangulation
  std::size_t points_out = 0;          ///< points in the returned cloud
  std::size_t dropped_non_finite = 0;  ///< file points dropped for a NaN or infinite coordinate
  std::size_t dropped_faces = 0;       ///< faces dropped (fewer than 3 corners or a dropped point)
  bool was_mesh = false;               ///< true if the file had faces and was sampled
  bool has_normals = false;            ///< true if the output normals are known (not NaN)
};

/** File units to metres: "m" = 1, "mm" = 0.001, "cm" = 0.01, or a positive finite number such as
 * "0.0254". Throws ParameterError otherwise. */
double parseUnitScale(const std::string& units);

/** The proper rotation that maps the given file axis ("+X", "-X", "+Y", "-Y", "+Z", "-Z", case
 * and a missing '+' tolerated) to +Z. Its third row is that axis, as in the R column of the dataset
 * manifest (e.g. "+Y" gives rows (1,0,0), (0,0,-1), (0,1,0)). Throws ParameterError otherwise. */
Eigen::Matrix3f upAxisRotation(const std::string& up);

/** A rotation from nine comma-separated numbers "r00,r01,...,r22", row-major (the manifest's R
 * column). Throws ParameterError unless there are exactly nine finite numbers forming an
 * orthonormal matrix (within 1e-3) with determinant +1. */
Eigen::Matrix3f parseRotation(const std::string& nine);

/** "x,y,z": three comma-separated finite numbers (e.g. a camera position). Throws ParameterError
 * "<what> '<text>': ..." otherwise. */
Eigen::Vector3f parseVector3(const std::string& text, const std::string& what);

/** An up direction: an axis name as upAxisRotation takes ("+Y"), or three comma-separated numbers
 * "x,y,z" of any non-zero length, normalised (such as the up_normal_camera column of the real
 * segments' manifest: the table normal in a camera's frame). Throws ParameterError otherwise. */
Eigen::Vector3f parseUpDirection(const std::string& up);

/** Throws ParameterError naming the field if scale_to_m is not positive and finite, rotation is
 * not a proper rotation, or mesh_points is 0. */
void validateLoadOptions(const LoadOptions& options);

/** Applies p -> scale_to_m * (rotation * p) to the points and the viewpoint's origin, and rotation
 * to the normals and the viewpoint's orientation. */
void transformGeometry(Geometry& geometry, const LoadOptions& options);

}  // namespace io
}  // namespace pcl_grasp
