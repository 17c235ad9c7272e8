#pragma once

#include <pcl_grasp/core/triangle_mesh.h>
#include <pcl_grasp/io/load_options.h>

#include <string>

namespace pcl_grasp
{
namespace io
{
/** Loads a file with faces (PLY, OBJ, STL, OFF) as a triangle mesh in metres, rotated by
 * options.rotation and scaled by options.scale_to_m. Throws InputError "<path>: ..." if the file
 * cannot be read or has no faces, ParameterError for invalid options. */
TriangleMesh loadMesh(const std::string& path, const LoadOptions& options = {});

/** The mesh part of a geometry (vertices and triangles, as they are). */
TriangleMesh toTriangleMesh(const Geometry& geometry);

}  // namespace io
}  // namespace pcl_grasp
