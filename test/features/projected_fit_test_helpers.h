#pragma once

// Shared by test_projected_circle_fit.cpp and test_projected_rectangle_fit.cpp: generated
// inputs, and the invariance and bad-input tests both features must pass (typed, instantiated
// once per feature).

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/projected_circle_fit.h>
#include <pcl_grasp/features/projected_rectangle_fit.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/common/transforms.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "cloud_fixtures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Circles = pcl_grasp::ProjectedCircleFit<pcl::PointXYZ>;
using Rectangles = pcl_grasp::ProjectedRectangleFit<pcl::PointXYZ>;

namespace projected_fit_test
{
using pcl_grasp_test::halfDensity;
using pcl_grasp_test::sample;

inline constexpr double kPi = 3.14159265358979323846;

template <typename Feature>
std::array<float, 2>
values(const Cloud::ConstPtr& cloud, Feature& feature)
{
  feature.setInputCloud(cloud);
  pcl::PointCloud<pcl::Histogram<2>> output;
  feature.compute(output);
  EXPECT_EQ(output.size(), 1u);
  return {output[0].histogram[0], output[0].histogram[1]};
}

template <typename Feature>
std::array<float, 2>
values(const Cloud::ConstPtr& cloud)
{
  Feature feature;
  return values(cloud, feature);
}

template <typename Feature>
void
expectSameValues(const Cloud::ConstPtr& a, const Cloud::ConstPtr& b, float tolerance)
{
  const auto va = values<Feature>(a);
  const auto vb = values<Feature>(b);
  EXPECT_NEAR(va[0], vb[0], tolerance);
  EXPECT_NEAR(va[1], vb[1], tolerance);
}

inline Cloud::Ptr
transformed(const Cloud& cloud, const Eigen::Affine3f& transform)
{
  auto result = std::make_shared<Cloud>();
  pcl::transformPointCloud(cloud, *result, transform);
  return result;
}


/** Points on a line y = 0.5 x in XY (a vertical sheet seen from above), z spread over [0, 0.1]. */
inline Cloud::Ptr
collinearCloud()
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 200; ++i) {
    const float x = -0.05f + 0.1f * static_cast<float>(i % 20) / 19.f;
    cloud->push_back(pcl::PointXYZ(x, 0.5f * x, 0.1f * static_cast<float>(i / 20) / 9.f));
  }
  return cloud;
}

inline pcl_grasp::TriangleMesh
testCylinder()
{
  return pcl_grasp::synthetic::makeCylinder(0.04f, 0.12f, 128);
}

inline pcl_grasp::TriangleMesh
squareBox()
{
  return pcl_grasp::synthetic::makeBox(0.08f, 0.08f, 0.12f);
}
}  // namespace projected_fit_test

using namespace projected_fit_test;  // test-only header: the typed tests below use the helpers

// --- invariances ------------------------------------------------------------------

template <typename Feature>
class ProjectedFitInvariance : public ::testing::Test
{};
TYPED_TEST_SUITE_P(ProjectedFitInvariance);

TYPED_TEST_P(ProjectedFitInvariance, YawDoesNotChangeValues)
{
  for (const char* kind : {"mug", "box"}) {
    const auto cloud = sample(pcl_grasp::synthetic::makeObject(kind));
    const auto yawed =
      transformed(*cloud, Eigen::Affine3f(Eigen::AngleAxisf(1.1f, Eigen::Vector3f::UnitZ())));
    SCOPED_TRACE(kind);
    expectSameValues<TypeParam>(cloud, yawed, 1e-3f);
  }
}

TYPED_TEST_P(ProjectedFitInvariance, MillimetresGiveTheSameValuesAsMetres)
{
  const auto cloud = sample(pcl_grasp::synthetic::makeObject("mug"));
  expectSameValues<TypeParam>(cloud, transformed(*cloud, Eigen::Affine3f(Eigen::Scaling(1000.f))),
                              1e-4f);
}

TYPED_TEST_P(ProjectedFitInvariance, PointOrderDoesNotMatter)
{
  const auto cloud = sample(pcl_grasp::synthetic::makeObject("mug"));
  auto shuffled = std::make_shared<Cloud>(*cloud);
  std::mt19937 engine(9);
  std::shuffle(shuffled->begin(), shuffled->end(), engine);
  expectSameValues<TypeParam>(cloud, shuffled, 1e-5f);
}

TYPED_TEST_P(ProjectedFitInvariance, HalfDensityGivesNearlyTheSameValues)
{
  for (const char* kind : {"mug", "box", "cylinder", "bowl"}) {
    const auto cloud = sample(pcl_grasp::synthetic::makeObject(kind));
    const auto half = halfDensity(cloud);
    SCOPED_TRACE(kind);
    ASSERT_LT(half->size(), 0.6 * cloud->size());
    expectSameValues<TypeParam>(cloud, half, 0.05f);
  }
}

TYPED_TEST_P(ProjectedFitInvariance, NanPointsAreIgnored)
{
  const auto cloud = sample(testCylinder(), 2000);
  auto with_nan = std::make_shared<Cloud>(*cloud);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 50; ++i)
    with_nan->insert(with_nan->begin() + 37 * i, pcl::PointXYZ(nan, 0.f, nan));
  with_nan->is_dense = false;
  expectSameValues<TypeParam>(cloud, with_nan, 0.f);
}

TYPED_TEST_P(ProjectedFitInvariance, IndicesSelectThePointsUsed)
{
  // A box and a cylinder side by side: the indices of the cylinder give the cylinder's values.
  const auto cylinder = sample(testCylinder(), 2000);
  auto both = transformed(*sample(squareBox(), 2000),
                          Eigen::Affine3f(Eigen::Translation3f(0.5f, 0.f, 0.f)));
  auto indices = std::make_shared<pcl::Indices>();
  for (const auto& p : *cylinder) {
    indices->push_back(static_cast<int>(both->size()));
    both->push_back(p);
  }
  TypeParam feature;
  feature.setIndices(indices);
  const auto selected = values(both, feature);
  const auto alone = values<TypeParam>(cylinder);
  EXPECT_EQ(selected[0], alone[0]);
  EXPECT_EQ(selected[1], alone[1]);
}

// --- bad input --------------------------------------------------------------------

TYPED_TEST_P(ProjectedFitInvariance, FewerThanTenPointsInAnEndIsAnInputError)
{
  // 30 points at the bottom, 9 at the top: the top slice would have to reach below the middle.
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 30; ++i)
    cloud->push_back(pcl::PointXYZ(std::cos(0.2f * i), std::sin(0.2f * i), 0.f));
  for (int i = 0; i < 9; ++i)
    cloud->push_back(pcl::PointXYZ(std::cos(0.7f * i), std::sin(0.7f * i), 1.f));
  EXPECT_THROW(values<TypeParam>(cloud), pcl_grasp::InputError);
}

TYPED_TEST_P(ProjectedFitInvariance, TooFewPointsIsAnInputError)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 9; ++i)
    cloud->push_back(pcl::PointXYZ(std::cos(0.7f * i), std::sin(0.7f * i), 0.1f * i));
  EXPECT_THROW(values<TypeParam>(cloud), pcl_grasp::InputError);
}

TYPED_TEST_P(ProjectedFitInvariance, IdenticalPointsAreAnInputError)
{
  auto cloud = std::make_shared<Cloud>();
  cloud->resize(100, pcl::PointXYZ(0.1f, 0.2f, 0.3f));
  EXPECT_THROW(values<TypeParam>(cloud), pcl_grasp::InputError);
}

TYPED_TEST_P(ProjectedFitInvariance, VerticalLineIsAnInputError)
{
  // Every end projects onto one XY point: no cross-section.
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 100; ++i)
    cloud->push_back(pcl::PointXYZ(0.1f, 0.2f, 0.01f * i));
  EXPECT_THROW(values<TypeParam>(cloud), pcl_grasp::InputError);
}

TYPED_TEST_P(ProjectedFitInvariance, MissingInputIsAnInputError)
{
  TypeParam feature;
  pcl::PointCloud<pcl::Histogram<2>> output;
  EXPECT_THROW(feature.compute(output), pcl_grasp::InputError);
}

TYPED_TEST_P(ProjectedFitInvariance, BadParametersAreParameterErrors)
{
  TypeParam feature;
  typename TypeParam::Parameters p;
  p.c = 0.0;
  EXPECT_THROW(feature.setParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.ends.slice_fraction = 0.6;
  EXPECT_THROW(feature.setParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.ends.min_slice_points = 4;
  EXPECT_THROW(feature.setParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.ends.outline_sectors = 7;
  EXPECT_THROW(feature.setParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.ends.outline_tolerance = -0.1;
  EXPECT_THROW(feature.setParameters(p), pcl_grasp::ParameterError);
  p = {};
  p.ends.max_slice_fraction = 1.5;
  EXPECT_THROW(feature.setParameters(p), pcl_grasp::ParameterError);
  EXPECT_NO_THROW(feature.setParameters({}));
}

TYPED_TEST_P(ProjectedFitInvariance, ValuesOfHouseholdObjectsAreInUnitRange)
{
  for (const auto& kind : pcl_grasp::synthetic::objectKinds()) {
    const auto v = values<TypeParam>(sample(pcl_grasp::synthetic::makeObject(kind), 2000));
    for (const float x : v) {
      EXPECT_GE(x, 0.f) << kind;
      EXPECT_LE(x, 1.f) << kind;
    }
  }
}

REGISTER_TYPED_TEST_SUITE_P(ProjectedFitInvariance,
                            YawDoesNotChangeValues,
                            MillimetresGiveTheSameValuesAsMetres,
                            PointOrderDoesNotMatter,
                            HalfDensityGivesNearlyTheSameValues,
                            NanPointsAreIgnored,
                            IndicesSelectThePointsUsed,
                            FewerThanTenPointsInAnEndIsAnInputError,
                            TooFewPointsIsAnInputError,
                            IdenticalPointsAreAnInputError,
                            VerticalLineIsAnInputError,
                            MissingInputIsAnInputError,
                            BadParametersAreParameterErrors,
                            ValuesOfHouseholdObjectsAreInUnitRange);
