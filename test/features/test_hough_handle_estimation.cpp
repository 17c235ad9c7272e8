#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/hough_handle_estimation.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/common/transforms.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "cloud_fixtures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Hough = pcl_grasp::HoughHandleEstimation<pcl::PointXYZ>;

namespace
{
using pcl_grasp_test::halfDensity;
using pcl_grasp_test::sample;
constexpr double kPi = 3.14159265358979323846;


Cloud::Ptr
alignedObject(const std::string& kind)
{
  const auto cloud = sample(pcl_grasp::synthetic::makeObject(kind));
  pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
  pcl_grasp::UprightAlignment<pcl::PointXYZ>::Parameters parameters;
  parameters.normalize_yaw = true;
  align.setParameters(parameters);
  align.setInputCloud(cloud);
  auto aligned = std::make_shared<Cloud>();
  align.filter(*aligned);
  return aligned;
}

float
value(const Cloud::ConstPtr& cloud, Hough& hough)
{
  hough.setInputCloud(cloud);
  pcl::PointCloud<pcl::Histogram<1>> output;
  hough.compute(output);
  EXPECT_EQ(output.size(), 1u);
  EXPECT_TRUE(std::isfinite(output[0].histogram[0]));
  return output[0].histogram[0];
}

float
value(const Cloud::ConstPtr& cloud)
{
  Hough hough;
  return value(cloud, hough);
}

Cloud::Ptr
mugWithHandleAt(double angle_rad, std::size_t n = 5000)
{
  pcl_grasp::synthetic::MugParameters parameters;
  parameters.handle_angle_rad = static_cast<float>(angle_rad);
  return sample(pcl_grasp::synthetic::makeMug(parameters), n);
}

/** Brute-force membership of the default mug's handle (MugParameters defaults), handle direction
 * (cos, sin)(angle): outside the body's outer radius, near the handle's vertical plane. */
bool
onHandle(const pcl::PointXYZ& p, double angle_rad)
{
  const pcl_grasp::synthetic::MugParameters mug;
  const double along = p.x * std::cos(angle_rad) + p.y * std::sin(angle_rad);
  const double across = -p.x * std::sin(angle_rad) + p.y * std::cos(angle_rad);
  return std::hypot(p.x, p.y) > mug.radius + 1e-4 && along > 0.0 &&
         std::abs(across) <= mug.handle_minor_radius + 1e-4;
}

std::size_t
handlePointCount(const Cloud& cloud, double angle_rad)
{
  return static_cast<std::size_t>(std::count_if(
      cloud.begin(), cloud.end(), [&](const pcl::PointXYZ& p) { return onHandle(p, angle_rad); }));
}

Cloud::Ptr
scaled(const Cloud& cloud, float factor)
{
  auto result = std::make_shared<Cloud>();
  pcl::transformPointCloud(cloud, *result, Eigen::Affine3f(Eigen::Scaling(factor)));
  return result;
}

Cloud::Ptr
shuffled(const Cloud& cloud)
{
  auto result = std::make_shared<Cloud>(cloud);
  std::mt19937 engine(3);
  std::shuffle(result->begin(), result->end(), engine);
  return result;
}


}  // namespace

TEST(HoughHandleEstimation, MugWithHandleAlongXIsHighInTheXZProjection)
{
  const auto cloud = sample(pcl_grasp::synthetic::makeObject("mug"));
  Hough hough;
  EXPECT_GT(value(cloud, hough), 0.8f);
  EXPECT_TRUE(hough.hasHandle());
  EXPECT_TRUE(hough.getProjection(Hough::kXZ).asymmetric);
  EXPECT_FALSE(hough.getProjection(Hough::kYZ).asymmetric);
  EXPECT_EQ(hough.getProjection(Hough::kXZ).handle_side, 1);
  EXPECT_GT(hough.getApproachDirection().dot(-Eigen::Vector3d::UnitX()), 0.99);
  EXPECT_NEAR(hough.getApproachDirection().norm(), 1.0, 1e-9);
  EXPECT_GT(hough.getHandleCentroid().x(), 0.04);
}

TEST(HoughHandleEstimation, HandleIndicesLieOnTheHandle)
{
  for (const double angle : {0.0, kPi / 2}) {
    SCOPED_TRACE(angle);
    const auto cloud = mugWithHandleAt(angle);
    Hough hough;
    value(cloud, hough);
    const auto& indices = hough.getHandleIndices();
    ASSERT_FALSE(indices.empty());
    const auto on_handle = std::count_if(indices.begin(), indices.end(), [&](pcl::index_t i) {
      return onHandle((*cloud)[i], angle);
    });
    // Precision: the indices are handle points; recall: most of the handle beyond the margin.
    EXPECT_GT(static_cast<double>(on_handle) / indices.size(), 0.95);
    EXPECT_GT(static_cast<double>(on_handle) / handlePointCount(*cloud, angle), 0.7);
  }
}

TEST(HoughHandleEstimation, MugWithHandleAlongYIsSeenInTheYZProjection)
{
  const auto cloud = mugWithHandleAt(kPi / 2);
  Hough hough;
  EXPECT_GT(value(cloud, hough), 0.8f);
  EXPECT_FALSE(hough.getProjection(Hough::kXZ).asymmetric);
  EXPECT_TRUE(hough.getProjection(Hough::kYZ).asymmetric);
  EXPECT_EQ(hough.getProjection(Hough::kYZ).handle_side, 1);
  EXPECT_GT(hough.getApproachDirection().dot(-Eigen::Vector3d::UnitY()), 0.99);
  EXPECT_GT(hough.getHandleCentroid().y(), 0.04);
}

TEST(HoughHandleEstimation, DiagonalHandleCombinesBothProjections)
{
  const auto cloud = mugWithHandleAt(kPi / 4);
  Hough hough;
  EXPECT_GT(value(cloud, hough), 0.5f);
  EXPECT_TRUE(hough.getProjection(Hough::kXZ).asymmetric);
  EXPECT_TRUE(hough.getProjection(Hough::kYZ).asymmetric);
  const Eigen::Vector3d expected = -Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  EXPECT_GT(hough.getApproachDirection().dot(expected), 0.95);
  for (const auto i : hough.getHandleIndices())
    ASSERT_TRUE(onHandle((*cloud)[i], kPi / 4));
}

TEST(HoughHandleEstimation, ObjectsWithoutHandleAreLow)
{
  for (const char* kind : {"glass", "bottle", "can", "bowl", "cup", "plate"}) {
    SCOPED_TRACE(kind);
    Hough hough;
    EXPECT_LT(value(alignedObject(kind), hough), 0.1f);
    EXPECT_FALSE(hough.hasHandle());
    EXPECT_TRUE(hough.getHandleIndices().empty());
  }
}

TEST(HoughHandleEstimation, CanBoundariesAreItsSidesAboutTheCentreOfMass)
{
  const pcl_grasp::synthetic::CanParameters can;
  Hough hough;
  value(sample(pcl_grasp::synthetic::makeCan(can)), hough);
  const double pixel = can.height / (hough.getParameters().raster_resolution - 1);
  for (const int k : {Hough::kXZ, Hough::kYZ}) {
    const auto& projection = hough.getProjection(k);
    ASSERT_TRUE(projection.lines[0].found);
    ASSERT_TRUE(projection.lines[1].found);
    const double com_u = hough.getCentroid()[k];
    EXPECT_NEAR(projection.lines[1].distance, can.radius - com_u, 1.5 * pixel);
    EXPECT_NEAR(projection.lines[0].distance, can.radius + com_u, 1.5 * pixel);
    EXPECT_NEAR(projection.lines[1].angle_rad, 0.0, 0.02);
    EXPECT_NEAR(std::abs(projection.lines[0].angle_rad), kPi, 0.02);
    EXPECT_EQ(projection.outside_ratio, 0.0);
  }
}

TEST(HoughHandleEstimation, ScaleDoesNotChangeTheValue)
{
  const auto cloud = sample(pcl_grasp::synthetic::makeObject("mug"));
  Hough metres, millimetres;
  const float v = value(cloud, metres);
  EXPECT_NEAR(value(scaled(*cloud, 1000.f), millimetres), v, 1e-4f);
  EXPECT_EQ(metres.getHandleIndices(), millimetres.getHandleIndices());
  EXPECT_NEAR(millimetres.getProjection(Hough::kXZ).lines[1].distance,
              1000.0 * metres.getProjection(Hough::kXZ).lines[1].distance, 1e-2);
}

TEST(HoughHandleEstimation, PointOrderDoesNotChangeTheResult)
{
  const auto cloud = sample(pcl_grasp::synthetic::makeObject("mug"));
  const auto mixed = shuffled(*cloud);
  Hough a, b;
  EXPECT_FLOAT_EQ(value(cloud, a), value(mixed, b));
  EXPECT_EQ(a.getHandleIndices().size(), b.getHandleIndices().size());
  EXPECT_NEAR((a.getHandleCentroid() - b.getHandleCentroid()).norm(), 0.0, 1e-6);
}

TEST(HoughHandleEstimation, HalfDensityGivesNearlyTheSameValue)
{
  for (const char* kind : {"mug", "glass", "bottle", "bowl"}) {
    SCOPED_TRACE(kind);
    const auto cloud = alignedObject(kind);
    const auto half = halfDensity(cloud);
    ASSERT_LT(half->size(), 0.6 * cloud->size());
    EXPECT_NEAR(value(half), value(cloud), 0.1f);
  }
}

TEST(HoughHandleEstimation, YawDoesNotChangeTheValueAfterAlignment)
{
  const auto mug = alignedObject("mug");
  for (const double yaw : {0.7, 2.0, -2.6}) {
    SCOPED_TRACE(yaw);
    Cloud turned;
    pcl::transformPointCloud(*sample(pcl_grasp::synthetic::makeObject("mug")), turned,
                             Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(yaw),
                                                               Eigen::Vector3f::UnitZ())));
    pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
    align.setParameters({Eigen::Vector3f::UnitZ(), true});
    align.setInputCloud(std::make_shared<Cloud>(turned));
    auto aligned = std::make_shared<Cloud>();
    align.filter(*aligned);
    EXPECT_NEAR(value(aligned), value(mug), 0.05f);
  }
}

TEST(HoughHandleEstimation, TooFewPointsIsAnInputError)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 9; ++i)
    cloud->push_back(pcl::PointXYZ(0.01f * i, 0.f, 0.02f * (i % 3)));
  EXPECT_THROW(value(cloud), pcl_grasp::InputError);
}

TEST(HoughHandleEstimation, IdenticalPointsAreAnInputError)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 100; ++i)
    cloud->push_back(pcl::PointXYZ(0.1f, 0.2f, 0.3f));
  EXPECT_THROW(value(cloud), pcl_grasp::InputError);
}

TEST(HoughHandleEstimation, MissingInputIsAnInputError)
{
  Hough hough;
  pcl::PointCloud<pcl::Histogram<1>> output;
  EXPECT_THROW(hough.compute(output), pcl_grasp::InputError);
}

TEST(HoughHandleEstimation, FlatDiscHasValueZero)
{
  // A disc on z = 0: neither projection has height, so there are no boundary lines.
  auto cloud = std::make_shared<Cloud>();
  std::mt19937 engine(5);
  std::uniform_real_distribution<float> unit(-1.f, 1.f);
  while (cloud->size() < 2000) {
    const float x = unit(engine), y = unit(engine);
    if (x * x + y * y <= 1.f)
      cloud->push_back(pcl::PointXYZ(0.05f * x, 0.05f * y, 0.f));
  }
  Hough hough;
  EXPECT_EQ(value(cloud, hough), 0.f);
  EXPECT_FALSE(hough.hasHandle());
  EXPECT_FALSE(hough.getProjection(Hough::kXZ).lines[0].found);
}

TEST(HoughHandleEstimation, VerticalSegmentHasAFiniteValue)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 200; ++i)
    cloud->push_back(pcl::PointXYZ(0.f, 0.f, 0.001f * i));
  Hough hough;
  const float v = value(cloud, hough);
  EXPECT_GE(v, 0.f);
  EXPECT_LE(v, 1.f);
}

TEST(HoughHandleEstimation, NanPointsAreIgnored)
{
  const auto cloud = sample(pcl_grasp::synthetic::makeObject("mug"));
  auto with_nan = std::make_shared<Cloud>();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    if (i % 50 == 0)
      with_nan->push_back(pcl::PointXYZ(nan, 0.f, nan));
    with_nan->push_back((*cloud)[i]);
  }
  with_nan->is_dense = false;
  Hough clean, dirty;
  EXPECT_FLOAT_EQ(value(with_nan, dirty), value(cloud, clean));
  EXPECT_EQ(dirty.getHandleIndices().size(), clean.getHandleIndices().size());
  for (const auto i : dirty.getHandleIndices())
    ASSERT_TRUE(std::isfinite((*with_nan)[i].x));
}

TEST(HoughHandleEstimation, IndicesSelectThePointsUsed)
{
  // A mug and, far to its side, a glass; the mug's indices give the mug's result.
  const auto mug = sample(pcl_grasp::synthetic::makeObject("mug"), 3000);
  Cloud glass;
  pcl::transformPointCloud(*sample(pcl_grasp::synthetic::makeObject("glass"), 3000), glass,
                           Eigen::Affine3f(Eigen::Translation3f(0.5f, 0.f, 0.f)));
  auto both = std::make_shared<Cloud>(glass);
  auto indices = std::make_shared<pcl::Indices>();
  for (const auto& p : *mug) {
    indices->push_back(static_cast<pcl::index_t>(both->size()));
    both->push_back(p);
  }
  Hough alone, selected;
  const float expected = value(mug, alone);
  selected.setIndices(indices);
  EXPECT_FLOAT_EQ(value(both, selected), expected);
  ASSERT_EQ(selected.getHandleIndices().size(), alone.getHandleIndices().size());
  for (std::size_t j = 0; j < alone.getHandleIndices().size(); ++j)
    EXPECT_EQ(selected.getHandleIndices()[j],
              alone.getHandleIndices()[j] + static_cast<pcl::index_t>(glass.size()));
}

TEST(HoughHandleEstimation, BadParametersNameTheField)
{
  Hough hough;
  Hough::Parameters parameters;
  parameters.raster_resolution = 4;
  try {
    hough.setParameters(parameters);
    FAIL() << "no ParameterError";
  }
  catch (const pcl_grasp::ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("raster_resolution"), std::string::npos);
  }
  parameters = {};
  parameters.c = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(hough.setParameters(parameters), pcl_grasp::ParameterError);
  parameters = {};
  parameters.max_line_tilt_rad = 2.0;
  EXPECT_THROW(hough.setParameters(parameters), pcl_grasp::ParameterError);
}

TEST(HoughHandleEstimation, ValuesOfGeneratedObjectsAreInUnitRange)
{
  std::printf("| object | value | ratio X-Z | ratio Y-Z |\n|---|---|---|---|\n");
  for (const auto& kind : pcl_grasp::synthetic::objectKinds()) {
    Hough hough;
    const float v = value(alignedObject(kind), hough);
    EXPECT_GE(v, 0.f);
    EXPECT_LE(v, 1.f);
    std::printf("| %s | %.3f | %.4f | %.4f |\n", kind.c_str(), v,
                hough.getProjection(Hough::kXZ).outside_ratio,
                hough.getProjection(Hough::kYZ).outside_ratio);
  }
}
