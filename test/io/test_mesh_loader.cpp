#include "io_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/io/mesh_loader.h>
#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <gtest/gtest.h>

using namespace pcl_grasp;
using namespace pcl_grasp_test;

TEST(MeshLoader, AppliesUnitScaleAndUpAxis)
{
  TempDir dir;
  // A 40 x 60 x 100 mm box standing on +Y in a millimetre file: file (x, y, z) = (x, z, -y) of
  // the upright box.
  const TriangleMesh upright = synthetic::makeBox(0.04f, 0.06f, 0.10f);
  TriangleMesh file = upright;
  for (auto& v : file.vertices)
    v = Eigen::Vector3f(v.x(), v.z(), -v.y()) * 1000.f;
  const std::string path = dir.file("box_mm_yup.ply");
  io::writePlyMesh(path, file);

  io::LoadOptions options;
  options.scale_to_m = io::parseUnitScale("mm");
  options.rotation = io::upAxisRotation("+Y");
  const TriangleMesh mesh = io::loadMesh(path, options);
  ASSERT_EQ(mesh.vertices.size(), upright.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    EXPECT_TRUE(mesh.vertices[i].isApprox(upright.vertices[i], 1e-6f)) << i;
  EXPECT_EQ(mesh.triangles, upright.triangles);
  EXPECT_NEAR(mesh.surfaceArea(), upright.surfaceArea(), 1e-9);
}

TEST(MeshLoader, RejectsAPointFile)
{
  TempDir dir;
  const std::string path = dir.file("points.obj");
  writeFile(path, "v 0 0 0\nv 1 0 0\n");
  EXPECT_INPUT_ERROR(io::loadMesh(path), path, "no faces (a point set of 2 points)");
}

TEST(MeshLoader, RejectsInvalidOptionsBeforeReading)
{
  io::LoadOptions options;
  options.scale_to_m = -1.0;
  EXPECT_PARAMETER_ERROR(io::loadMesh("/no/such/file.ply", options), "LoadOptions::scale_to_m");
}
