#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/hidden_point_removal_scanner.h>
#include <pcl_grasp/filters/virtual_scanner.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using pcl_grasp::HiddenPointRemovalScanner;
using pcl_grasp::TriangleMesh;

namespace
{
/** A sphere centred at the origin (makeSphere stands it on z = 0). */
TriangleMesh::ConstPtr
sphere(float radius)
{
  TriangleMesh mesh = pcl_grasp::synthetic::makeSphere(radius, 96, 48);
  mesh.transform(Eigen::Affine3f(Eigen::Translation3f(0.f, 0.f, -radius)));
  return std::make_shared<const TriangleMesh>(mesh);
}

HiddenPointRemovalScanner::Parameters
viewFrom(const Eigen::Vector3f& eye, bool noise)
{
  HiddenPointRemovalScanner::Parameters p;
  p.eye = eye;
  p.target = Eigen::Vector3f::Zero();
  p.up = Eigen::Vector3f::UnitZ();
  p.add_noise = noise;
  p.sample_points = 8000;
  return p;
}

pcl::PointCloud<pcl::PointXYZ>
scan(const TriangleMesh::ConstPtr& mesh, const HiddenPointRemovalScanner::Parameters& p)
{
  HiddenPointRemovalScanner scanner;
  scanner.setInputMesh(mesh);
  scanner.setParameters(p);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  scanner.scan(cloud);
  return cloud;
}
}  // namespace

TEST(HiddenPointRemovalScanner, NoiselessViewIsTheFacingCapInTheWorldFrame)
{
  const float r = 0.1f;
  const Eigen::Vector3f eye(0.f, -1.f, 0.f);
  const auto cloud = scan(sphere(r), viewFrom(eye, false));
  ASSERT_GT(cloud.size(), 2000u);
  EXPECT_LT(cloud.size(), 4000u);  // less than half of the sphere
  // Facing the camera means y < -r^2 / d; HPR may keep grazing points up to about one sample
  // spacing beyond the silhouette (HiddenPointRemoval's tests), 4 mm on average here.
  const float spacing = std::sqrt(4.f * static_cast<float>(M_PI) * r * r / 8000.f);
  for (const auto& point : cloud) {
    const Eigen::Vector3f p = point.getVector3fMap();
    EXPECT_NEAR(p.norm(), r, 1e-3f);  // the 96 x 48 mesh lies within 0.6 mm of the sphere
    EXPECT_LT(p.y(), -r * r / 1.f + 1.5f * spacing);
  }
  EXPECT_EQ(cloud.sensor_origin_.head<3>(), eye);
  const Eigen::Vector3f forward = cloud.sensor_orientation_ * Eigen::Vector3f::UnitZ();
  EXPECT_NEAR(forward.y(), 1.f, 1e-6f);
  const Eigen::Vector3f down = cloud.sensor_orientation_ * Eigen::Vector3f::UnitY();
  EXPECT_NEAR(down.z(), -1.f, 1e-6f);
  EXPECT_TRUE(cloud.is_dense);
  EXPECT_EQ(cloud.height, 1u);
}

TEST(HiddenPointRemovalScanner, AxialNoiseMovesEachPointAlongItsRay)
{
  // Noise comes after the sample and HPR: with one seed the noisy view is the noiseless one,
  // point for point, moved along the camera rays with the Kinect sigma at each depth.
  const Eigen::Vector3f eye(0.f, -1.f, 0.f);
  auto p = viewFrom(eye, false);
  p.seed = 5;
  const auto clean = scan(sphere(0.1f), p);
  p.add_noise = true;
  const auto noisy = scan(sphere(0.1f), p);
  ASSERT_EQ(clean.size(), noisy.size());
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < clean.size(); ++i) {
    const Eigen::Vector3d a = (clean[i].getVector3fMap() - eye).cast<double>();
    const Eigen::Vector3d b = (noisy[i].getVector3fMap() - eye).cast<double>();
    EXPECT_NEAR(a.normalized().dot(b.normalized()), 1.0, 1e-9);
    // Depth is world y + 1 for this camera.
    const double z = a.y();
    const double sigma = pcl_grasp::VirtualScanner::noiseSigma(static_cast<float>(z));
    sum_sq += std::pow((b.y() - z) / sigma, 2);
  }
  EXPECT_NEAR(std::sqrt(sum_sq / clean.size()), 1.0, 0.05);
}

TEST(HiddenPointRemovalScanner, SameSeedSameViewOtherSeedOtherView)
{
  auto p = viewFrom(Eigen::Vector3f(0.3f, -0.8f, 0.4f), true);
  p.seed = 11;
  const auto a = scan(sphere(0.1f), p), b = scan(sphere(0.1f), p);
  p.seed = 12;
  const auto c = scan(sphere(0.1f), p);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i].getVector3fMap(), b[i].getVector3fMap());
  EXPECT_FALSE(a.size() == c.size() && a[0].getVector3fMap() == c[0].getVector3fMap());
}

TEST(HiddenPointRemovalScanner, DepthRangeDropsPoints)
{
  auto p = viewFrom(Eigen::Vector3f(0.f, -1.f, 0.f), false);
  p.max_depth_m = 0.8f;  // the sphere's front is at depth 0.9
  EXPECT_TRUE(scan(sphere(0.1f), p).empty());
}

TEST(HiddenPointRemovalScanner, RejectsBadInput)
{
  HiddenPointRemovalScanner scanner;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  EXPECT_THROW(scanner.scan(cloud), pcl_grasp::InputError);
  scanner.setInputMesh(std::make_shared<const TriangleMesh>());
  EXPECT_THROW(scanner.scan(cloud), pcl_grasp::InputError);
  scanner.setInputMesh(sphere(0.1f));
  scanner.setParameters(viewFrom(Eigen::Vector3f(0.01f, 0.f, 0.f), false));  // inside
  EXPECT_THROW(scanner.scan(cloud), pcl_grasp::InputError);
  auto p = viewFrom(Eigen::Vector3f::Zero(), false);  // eye == target
  scanner.setParameters(p);
  EXPECT_THROW(scanner.scan(cloud), pcl_grasp::ParameterError);
  p = viewFrom(Eigen::Vector3f(0.f, -1.f, 0.f), false);
  p.sample_points = 3;
  scanner.setParameters(p);
  EXPECT_THROW(scanner.scan(cloud), pcl_grasp::ParameterError);
  p.sample_points = 1000;
  p.radius_factor = 0.5;
  scanner.setParameters(p);
  EXPECT_THROW(scanner.scan(cloud), pcl_grasp::ParameterError);
  p.radius_factor = 100.0;
  p.noise.axial_scale = -1.f;
  scanner.setParameters(p);
  EXPECT_THROW(scanner.scan(cloud), pcl_grasp::ParameterError);
}
