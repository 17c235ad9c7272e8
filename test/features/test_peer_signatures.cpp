#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/esf_signature_estimator.h>
#include <pcl_grasp/features/vfh_signature_estimator.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <vector>

using pcl_grasp::EsfSignatureEstimator;
using pcl_grasp::InputError;
using pcl_grasp::ParameterError;
using pcl_grasp::VfhSignatureEstimator;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

namespace
{
Cloud
sample(const pcl_grasp::TriangleMesh& mesh, std::size_t points, std::uint32_t seed = 1)
{
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<pcl_grasp::TriangleMesh>(mesh));
  sampler.setParameters({points, seed});
  Cloud cloud;
  sampler.sample(cloud);
  return cloud;
}

/** A 0.1 m wide, 0.2 m tall closed cylinder standing on z = 0. */
Cloud
cylinder(std::size_t points = 2000)
{
  return sample(pcl_grasp::synthetic::makeCylinder(0.05f, 0.2f), points);
}

Cloud
scaled(const Cloud& cloud, float factor)
{
  Cloud out = cloud;
  for (auto& p : out)
    p.getVector3fMap() *= factor;
  return out;
}

Cloud
identicalPoints(std::size_t n)
{
  Cloud cloud;
  for (std::size_t i = 0; i < n; ++i)
    cloud.push_back({0.1f, 0.2f, 0.3f});
  return cloud;
}

Cloud
collinearPoints(std::size_t n)
{
  Cloud cloud;
  for (std::size_t i = 0; i < n; ++i)
    cloud.push_back({0.01f * i, 0.02f * i, 0.f});
  return cloud;
}

void
appendNaNs(Cloud& cloud, std::size_t n)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i)
    cloud.push_back({nan, i % 2 ? 0.f : nan, 0.f});
  cloud.is_dense = false;
}

double
sum(const std::vector<float>& v, std::size_t begin, std::size_t end)
{
  return std::accumulate(v.begin() + begin, v.begin() + end, 0.0);
}
}  // namespace

// ---- ESF ---------------------------------------------------------------------------------------

TEST(EsfSignatureEstimator, NamesItsSixHundredFortyEntries)
{
  EsfSignatureEstimator esf;
  EXPECT_EQ(esf.name(), "esf");
  const auto names = esf.entryNames();
  ASSERT_EQ(names.size(), 640u);
  EXPECT_EQ(esf.size(), 640u);
  EXPECT_EQ(names.front(), "esf_000");
  EXPECT_EQ(names[57], "esf_057");
  EXPECT_EQ(names.back(), "esf_639");
}

TEST(EsfSignatureEstimator, GivesFiniteNonNegativeValuesSummingToOne)
{
  EsfSignatureEstimator esf;
  const auto values = esf.compute(cylinder());
  ASSERT_EQ(values.size(), 640u);
  for (const float v : values) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, 0.f);
  }
  // PCL normalises the weighted histograms by their total.
  EXPECT_NEAR(sum(values, 0, 640), 1.0, 1e-4);
}

TEST(EsfSignatureEstimator, DropsNonFinitePoints)
{
  Cloud cloud = cylinder(500);
  appendNaNs(cloud, 200);
  EsfSignatureEstimator esf;
  const auto values = esf.compute(cloud);
  ASSERT_EQ(values.size(), 640u);
  for (const float v : values)
    EXPECT_TRUE(std::isfinite(v));
  EXPECT_NEAR(sum(values, 0, 640), 1.0, 1e-4);
}

TEST(EsfSignatureEstimator, EmptyCloudIsAnInputError)
{
  EsfSignatureEstimator esf;
  EXPECT_THROW(esf.compute(Cloud()), InputError);
}

TEST(EsfSignatureEstimator, FewerFinitePointsThanTheMinimumIsAnInputError)
{
  EsfSignatureEstimator esf;
  Cloud cloud = cylinder(9);
  EXPECT_THROW(esf.compute(cloud), InputError);
  appendNaNs(cloud, 100);  // NaN points do not count
  EXPECT_THROW(esf.compute(cloud), InputError);
}

TEST(EsfSignatureEstimator, IdenticalPointsAreAnInputErrorNotAHang)
{
  EsfSignatureEstimator esf;
  try {
    esf.compute(identicalPoints(100));
    FAIL() << "no error";
  }
  catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("identical"), std::string::npos) << e.what();
  }
}

TEST(EsfSignatureEstimator, CollinearPointsAreAnInputErrorNotAHang)
{
  EsfSignatureEstimator esf;
  EXPECT_THROW(esf.compute(collinearPoints(100)), InputError);
}

TEST(EsfSignatureEstimator, NearlyAllPointsCoincidingIsAnInputError)
{
  // Three distinct points among 1000: a random triple is almost never a triangle, and PCL would
  // redraw about 4e7 times per accepted triple.
  Cloud cloud = identicalPoints(997);
  cloud.push_back({1.f, 0.f, 0.f});
  cloud.push_back({0.f, 1.f, 0.f});
  cloud.push_back({0.f, 0.f, 1.f});
  EsfSignatureEstimator esf;
  EXPECT_THROW(esf.compute(cloud), InputError);
}

TEST(EsfSignatureEstimator, ConfigurationNamesEveryParameter)
{
  pcl_grasp::EsfSignatureParameters parameters;
  parameters.min_points = 25;
  parameters.min_valid_triple_fraction = 0.125;
  const std::string configuration = EsfSignatureEstimator(parameters).configuration();
  EXPECT_EQ(configuration.rfind("esf", 0), 0u) << configuration;
  EXPECT_NE(configuration.find("min_points 25"), std::string::npos) << configuration;
  EXPECT_NE(configuration.find("min_valid_triple_fraction 0.125"), std::string::npos)
      << configuration;
  EXPECT_NE(configuration, EsfSignatureEstimator().configuration());
}

TEST(EsfSignatureEstimator, OutOfRangeParametersAreParameterErrors)
{
  pcl_grasp::EsfSignatureParameters parameters;
  parameters.min_points = 2;
  EXPECT_THROW(EsfSignatureEstimator{parameters}, ParameterError);
  parameters = {};
  parameters.min_valid_triple_fraction = 0.0;
  EXPECT_THROW(EsfSignatureEstimator{parameters}, ParameterError);
  parameters.min_valid_triple_fraction = 1.5;
  EXPECT_THROW(EsfSignatureEstimator{parameters}, ParameterError);
}

// ---- VFH ---------------------------------------------------------------------------------------

TEST(VfhSignatureEstimator, NamesItsThreeHundredEightEntries)
{
  VfhSignatureEstimator vfh;
  EXPECT_EQ(vfh.name(), "vfh");
  const auto names = vfh.entryNames();
  ASSERT_EQ(names.size(), 308u);
  EXPECT_EQ(names.front(), "vfh_000");
  EXPECT_EQ(names.back(), "vfh_307");
}

TEST(VfhSignatureEstimator, GivesFiniteValuesWithNormalizedBins)
{
  VfhSignatureEstimator vfh;
  const Cloud cloud = cylinder();
  const auto values = vfh.compute(cloud);
  ASSERT_EQ(values.size(), 308u);
  for (const float v : values) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, 0.f);
  }
  EXPECT_EQ(vfh.getDroppedPointCount(), 0u);
  // f1, f2, f3: 100 / (n - 1) per pair used, at most one pair per point.
  const double most = 100.0 * cloud.size() / (cloud.size() - 1);
  for (std::size_t f = 0; f < 3; ++f) {
    EXPECT_GT(sum(values, 45 * f, 45 * (f + 1)), 0.0) << "f" << f + 1;
    EXPECT_LE(sum(values, 45 * f, 45 * (f + 1)), most * (1 + 1e-5)) << "f" << f + 1;
  }
  EXPECT_EQ(sum(values, 135, 180), 0.0);  // the size component is off
  EXPECT_NEAR(sum(values, 180, 308), 100.0, 1e-3);  // viewpoint: 100 / n per point
}

TEST(VfhSignatureEstimator, ScaledByAThousandGivesTheSameHistogram)
{
  VfhSignatureEstimator vfh;
  const Cloud cloud = cylinder();
  const auto metres = vfh.compute(cloud);
  const auto millimetres = vfh.compute(scaled(cloud, 1000.f));
  ASSERT_EQ(millimetres.size(), metres.size());
  // One point moving one bin changes two bins by 100 / n = 0.05.
  for (std::size_t i = 0; i < metres.size(); ++i)
    EXPECT_NEAR(millimetres[i], metres[i], 0.11) << "bin " << i;
}

TEST(VfhSignatureEstimator, NaNPointsAreIgnored)
{
  VfhSignatureEstimator vfh;
  const Cloud clean = cylinder();
  Cloud with_nans = clean;
  appendNaNs(with_nans, 100);
  EXPECT_EQ(vfh.compute(with_nans), vfh.compute(clean));
}

TEST(VfhSignatureEstimator, IsolatedPointIsDroppedForItsUndefinedNormal)
{
  VfhSignatureEstimator vfh;
  Cloud cloud = cylinder();
  // The cylinder's centre: 0.05 m from the wall, beyond the 0.1 * 0.245 m normal radius.
  cloud.push_back({0.f, 0.f, 0.1f});
  const auto values = vfh.compute(cloud);
  EXPECT_EQ(vfh.getDroppedPointCount(), 1u);
  for (const float v : values)
    EXPECT_TRUE(std::isfinite(v));
  EXPECT_NEAR(sum(values, 180, 308), 100.0, 1e-3);
}

TEST(VfhSignatureEstimator, SensorOriginIsTheViewpoint)
{
  const Cloud cloud = cylinder();
  Cloud seen = cloud;
  seen.sensor_origin_ = Eigen::Vector4f(-0.5f, 0.f, 0.f, 0.f);  // the -X side, not the default
  pcl_grasp::VfhSignatureParameters ignore_origin;
  ignore_origin.use_sensor_origin = false;
  VfhSignatureEstimator vfh, without_origin(ignore_origin);
  const auto from_default = vfh.compute(cloud);
  EXPECT_NE(vfh.compute(seen), from_default);
  EXPECT_EQ(without_origin.compute(seen), from_default);
}

TEST(VfhSignatureEstimator, DefaultViewpointFollowsTheObject)
{
  // Moved and scaled, the default viewpoint moves and scales with the object.
  const Cloud cloud = cylinder();
  Cloud moved = scaled(cloud, 3.f);
  for (auto& p : moved)
    p.getVector3fMap() += Eigen::Vector3f(1.f, -2.f, 0.5f);
  VfhSignatureEstimator vfh;
  const auto original = vfh.compute(cloud), transformed = vfh.compute(moved);
  for (std::size_t i = 0; i < original.size(); ++i)
    EXPECT_NEAR(transformed[i], original[i], 0.11) << "bin " << i;
}

TEST(VfhSignatureEstimator, BadInputIsAnInputError)
{
  VfhSignatureEstimator vfh;
  EXPECT_THROW(vfh.compute(Cloud()), InputError);
  EXPECT_THROW(vfh.compute(cylinder(9)), InputError);
  EXPECT_THROW(vfh.compute(identicalPoints(100)), InputError);
  EXPECT_THROW(vfh.compute(collinearPoints(100)), InputError);  // no normal is defined
  Cloud nans;
  appendNaNs(nans, 100);
  EXPECT_THROW(vfh.compute(nans), InputError);
}

TEST(VfhSignatureEstimator, ConfigurationNamesEveryParameter)
{
  pcl_grasp::VfhSignatureParameters parameters;
  parameters.normal_radius_fraction = 0.25;
  parameters.use_sensor_origin = false;
  parameters.default_view_direction = Eigen::Vector3f(1.f, 2.f, 3.f);
  parameters.default_view_distance = 1.5;
  parameters.min_points = 42;
  const std::string configuration = VfhSignatureEstimator(parameters).configuration();
  EXPECT_EQ(configuration.rfind("vfh", 0), 0u) << configuration;
  for (const char* part : {"normal_radius_fraction 0.25", "use_sensor_origin false",
                           "default_view_direction 1,2,3", "default_view_distance 1.5",
                           "min_points 42"})
    EXPECT_NE(configuration.find(part), std::string::npos) << part << " in " << configuration;
}

TEST(VfhSignatureEstimator, OutOfRangeParametersAreParameterErrors)
{
  pcl_grasp::VfhSignatureParameters parameters;
  parameters.normal_radius_fraction = 0.0;
  EXPECT_THROW(VfhSignatureEstimator{parameters}, ParameterError);
  parameters = {};
  parameters.default_view_direction.x() = std::numeric_limits<float>::infinity();
  EXPECT_THROW(VfhSignatureEstimator{parameters}, ParameterError);
  parameters.default_view_direction = Eigen::Vector3f::Zero();
  EXPECT_THROW(VfhSignatureEstimator{parameters}, ParameterError);
  parameters = {};
  parameters.default_view_distance = 0.0;
  EXPECT_THROW(VfhSignatureEstimator{parameters}, ParameterError);
  parameters = {};
  parameters.min_points = 1;
  EXPECT_THROW(VfhSignatureEstimator{parameters}, ParameterError);
}
