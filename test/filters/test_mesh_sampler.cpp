#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/mesh_sampler.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using pcl_grasp::MeshSampler;
using pcl_grasp::TriangleMesh;

namespace
{
/** Six disjoint right triangles in different planes, legs 1, 2, 4, 8, 16, 32 times 0.01 m: their
 * areas differ by factors of 4, from 5e-5 to 0.0512 m^2. */
TriangleMesh
trianglesOfVeryDifferentAreas()
{
  TriangleMesh mesh;
  const Eigen::Matrix3f frames[3] = {
      Eigen::Matrix3f::Identity(),
      Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()).toRotationMatrix(),
      Eigen::AngleAxisf(2.1f, Eigen::Vector3f(-1, 0, 1).normalized()).toRotationMatrix()};
  for (int i = 0; i < 6; ++i) {
    const float leg = 0.01f * static_cast<float>(1 << i);
    const Eigen::Matrix3f& frame = frames[i % 3];
    const Eigen::Vector3f origin(0.1f * i, -0.05f * i, 0.02f * i);
    const int base = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(origin);
    mesh.vertices.push_back(origin + frame * Eigen::Vector3f(leg, 0, 0));
    mesh.vertices.push_back(origin + frame * Eigen::Vector3f(0, leg, 0));
    mesh.triangles.emplace_back(base, base + 1, base + 2);
  }
  return mesh;
}

template <typename PointT>
pcl::PointCloud<PointT>
sample(const TriangleMesh& mesh, std::size_t num_points, std::uint32_t seed,
       std::vector<std::size_t>* triangle_indices = nullptr)
{
  MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<const TriangleMesh>(mesh));
  sampler.setParameters({num_points, seed});
  pcl::PointCloud<PointT> cloud;
  sampler.sample(cloud);
  if (triangle_indices)
    *triangle_indices = sampler.getTriangleIndices();
  return cloud;
}
}  // namespace

TEST(MeshSampler, CountsPerTriangleAreProportionalToArea)
{
  const TriangleMesh mesh = trianglesOfVeryDifferentAreas();
  const std::size_t n = 200000;
  std::vector<std::size_t> triangle_of_point;
  const auto cloud = sample<pcl::PointXYZ>(mesh, n, 12345, &triangle_of_point);
  ASSERT_EQ(cloud.size(), n);
  ASSERT_EQ(triangle_of_point.size(), n);

  std::vector<double> counts(mesh.size(), 0.0);
  for (const auto t : triangle_of_point)
    counts[t] += 1.0;
  const double total_area = mesh.surfaceArea();
  double chi_square = 0.0;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const double expected = n * mesh.triangleArea(i) / total_area;
    ASSERT_GT(expected, 50.0);  // the chi-square approximation needs well-filled cells
    chi_square += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  // 99.9 % quantile of chi-square with 6 - 1 = 5 degrees of freedom (standard tables): 20.515.
  EXPECT_LT(chi_square, 20.515);
}

TEST(MeshSampler, EveryPointLiesInsideItsTriangle)
{
  const TriangleMesh mesh = trianglesOfVeryDifferentAreas();
  std::vector<std::size_t> triangle_of_point;
  const auto cloud = sample<pcl::PointXYZ>(mesh, 5000, 7, &triangle_of_point);
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    const auto& t = mesh.triangles[triangle_of_point[k]];
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d e1 = mesh.vertices[t[1]].cast<double>() - a;
    const Eigen::Vector3d e2 = mesh.vertices[t[2]].cast<double>() - a;
    const Eigen::Vector3d p = cloud[k].getVector3fMap().cast<double>() - a;
    const Eigen::Vector3d normal = e1.cross(e2).normalized();
    EXPECT_NEAR(p.dot(normal), 0.0, 1e-6) << "point " << k << " off its triangle's plane";
    // Barycentric coordinates from the 2 x 2 normal equations.
    const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2);
    const double p1 = p.dot(e1), p2 = p.dot(e2);
    const double det = d11 * d22 - d12 * d12;
    const double v = (d22 * p1 - d12 * p2) / det, w = (d11 * p2 - d12 * p1) / det;
    const double tolerance = 1e-5;
    EXPECT_GE(v, -tolerance) << "point " << k;
    EXPECT_GE(w, -tolerance) << "point " << k;
    EXPECT_LE(v + w, 1.0 + tolerance) << "point " << k;
  }
}

TEST(MeshSampler, SameSeedSameCloudOtherSeedOtherCloud)
{
  const TriangleMesh mesh = trianglesOfVeryDifferentAreas();
  const auto first = sample<pcl::PointXYZ>(mesh, 1000, 3);
  const auto again = sample<pcl::PointXYZ>(mesh, 1000, 3);
  const auto other = sample<pcl::PointXYZ>(mesh, 1000, 4);
  ASSERT_EQ(first.size(), again.size());
  ASSERT_EQ(first.size(), other.size());
  std::size_t differing = 0;
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].getVector3fMap(), again[k].getVector3fMap()) << "point " << k;
    differing += first[k].getVector3fMap() != other[k].getVector3fMap();
  }
  EXPECT_GT(differing, 990u);
}

TEST(MeshSampler, PointTypesShareTheSampleOfASeed)
{
  const TriangleMesh mesh = trianglesOfVeryDifferentAreas();
  const auto xyz = sample<pcl::PointXYZ>(mesh, 200, 11);
  const auto rgb = sample<pcl::PointXYZRGB>(mesh, 200, 11);
  ASSERT_EQ(rgb.size(), xyz.size());
  for (std::size_t k = 0; k < xyz.size(); ++k)
    EXPECT_EQ(rgb[k].getVector3fMap(), xyz[k].getVector3fMap());
  EXPECT_EQ(xyz.width, 200u);
  EXPECT_EQ(xyz.height, 1u);
}

TEST(MeshSampler, NormalsAreTheTriangleNormals)
{
  const TriangleMesh mesh = trianglesOfVeryDifferentAreas();
  std::vector<std::size_t> triangle_of_point;
  const auto cloud = sample<pcl::PointNormal>(mesh, 2000, 5, &triangle_of_point);
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    const Eigen::Vector3f expected = mesh.triangleNormal(triangle_of_point[k]);
    EXPECT_TRUE(cloud[k].getNormalVector3fMap().isApprox(expected, 1e-6f))
        << "point " << k << ": " << cloud[k].getNormalVector3fMap().transpose() << " vs "
        << expected.transpose();
  }
}

TEST(MeshSampler, MissingOrEmptyMeshIsAnInputError)
{
  MeshSampler sampler;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  EXPECT_THROW(sampler.sample(cloud), pcl_grasp::InputError);
  sampler.setInputMesh(std::make_shared<const TriangleMesh>());
  EXPECT_THROW(sampler.sample(cloud), pcl_grasp::InputError);
}

TEST(MeshSampler, ZeroAreaMeshIsAnInputError)
{
  TriangleMesh degenerate;
  degenerate.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  degenerate.triangles = {{0, 1, 2}, {0, 0, 1}};
  MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<const TriangleMesh>(degenerate));
  pcl::PointCloud<pcl::PointXYZ> cloud;
  EXPECT_THROW(sampler.sample(cloud), pcl_grasp::InputError);
}

TEST(MeshSampler, ZeroPointsIsAParameterError)
{
  MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<const TriangleMesh>(trianglesOfVeryDifferentAreas()));
  sampler.setParameters({0, 1});
  pcl::PointCloud<pcl::PointXYZ> cloud;
  EXPECT_THROW(sampler.sample(cloud), pcl_grasp::ParameterError);
}

TEST(MeshSampler, CountAboveTheLimitIsAParameterErrorNotAnAllocation)
{
  MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<const TriangleMesh>(trianglesOfVeryDifferentAreas()));
  sampler.setParameters({MeshSampler::kMaxPoints + 1, 1});
  pcl::PointCloud<pcl::PointXYZ> cloud;
  try {
    sampler.sample(cloud);
    FAIL() << "no ParameterError";
  }
  catch (const pcl_grasp::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("num_points"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(cloud.empty());
}
