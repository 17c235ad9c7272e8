#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/core/triangle_mesh.h>

#include <gtest/gtest.h>

using pcl_grasp::TriangleMesh;

namespace
{
TriangleMesh
unitRightTriangle()
{
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  return mesh;
}
}  // namespace

TEST(TriangleMesh, AreaAndNormalOfARightTriangle)
{
  const TriangleMesh mesh = unitRightTriangle();
  EXPECT_FLOAT_EQ(mesh.triangleArea(0), 0.5f);
  EXPECT_TRUE(mesh.triangleNormal(0).isApprox(Eigen::Vector3f::UnitZ()));
  EXPECT_DOUBLE_EQ(mesh.surfaceArea(), 0.5);
}

// Found by fuzz_stl_reader: edges of 1e-11 m gave a denormal float squared norm of the cross product, so
// the "unit" normal of a sampled point was ~1% too long.
TEST(TriangleMesh, NormalOfATinyTriangleIsAUnitVector)
{
  TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1e-11f, 0, 0}, {0, 1.1e-11f, 0}};
  mesh.triangles = {{0, 1, 2}};
  ASSERT_GT(mesh.triangleArea(0), 0.f);
  EXPECT_NEAR(mesh.triangleNormal(0).norm(), 1.f, 1e-6f);
  EXPECT_TRUE(mesh.triangleNormal(0).isApprox(Eigen::Vector3f::UnitZ()));
}

TEST(TriangleMesh, MirroringTransformKeepsNormalsOutward)
{
  TriangleMesh mesh = unitRightTriangle();
  Eigen::Affine3f mirror = Eigen::Affine3f::Identity();
  mirror.linear()(2, 2) = -1.f;  // z -> -z keeps the triangle in place; a rotation about X by pi
  mirror.linear()(1, 1) = -1.f;  // with y -> -y too this is a proper rotation: normal becomes -Z
  mesh.transform(mirror);
  EXPECT_TRUE(mesh.triangleNormal(0).isApprox(-Eigen::Vector3f::UnitZ()));

  TriangleMesh reflected = unitRightTriangle();
  Eigen::Affine3f reflect_x = Eigen::Affine3f::Identity();
  reflect_x.linear()(0, 0) = -1.f;  // a reflection: winding is flipped so the normal stays +Z
  reflected.transform(reflect_x);
  EXPECT_TRUE(reflected.triangleNormal(0).isApprox(Eigen::Vector3f::UnitZ()));
}

TEST(TriangleMesh, PolygonMeshRoundTripFanTriangulatesQuads)
{
  TriangleMesh quad;
  quad.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  pcl::PolygonMesh pm = pcl_grasp::toPolygonMesh(quad);
  pcl::Vertices v;
  v.vertices = {0, 1, 2, 3};
  pm.polygons.push_back(v);
  const TriangleMesh back = pcl_grasp::fromPolygonMesh(pm);
  ASSERT_EQ(back.vertices.size(), 4u);
  ASSERT_EQ(back.triangles.size(), 2u);
  EXPECT_DOUBLE_EQ(back.surfaceArea(), 1.0);
}

TEST(TriangleMesh, PolygonIndexPastTheVerticesIsAnError)
{
  pcl::PolygonMesh pm = pcl_grasp::toPolygonMesh(unitRightTriangle());
  pcl::Vertices v;
  v.vertices = {0, 1, 7};
  pm.polygons.push_back(v);
  EXPECT_THROW(pcl_grasp::fromPolygonMesh(pm), pcl_grasp::InputError);
}
