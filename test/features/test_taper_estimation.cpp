#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/taper_estimation.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl_grasp/synthetic/lathe.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "cloud_fixtures.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Values = pcl::PointCloud<pcl::Histogram<6>>;
using Estimation = pcl_grasp::TaperEstimation<pcl::PointXYZ>;

namespace
{
using pcl_grasp_test::halfDensity;
using pcl_grasp_test::sample;


/** A cone standing on its base (radius r on z = 0), apex at height h. */
Cloud::Ptr
cone(std::size_t num_points = 5000)
{
  const float r = 0.05f, h = 0.15f;
  return sample(pcl_grasp::synthetic::makeLathe({{0.f, 0.f}, {r, 0.f}, {0.f, h}}, 96), num_points);
}

Cloud::Ptr
alignedObject(const std::string& kind)
{
  pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
  align.setParameters({Eigen::Vector3f::UnitZ(), true});
  align.setInputCloud(sample(pcl_grasp::synthetic::makeObject(kind)));
  auto aligned = std::make_shared<Cloud>();
  align.filter(*aligned);
  return aligned;
}

std::vector<float>
valuesOf(const Cloud::ConstPtr& cloud, const Estimation::Parameters& parameters = {})
{
  Estimation estimation;
  estimation.setParameters(parameters);
  estimation.setInputCloud(cloud);
  Values output;
  estimation.compute(output);
  EXPECT_EQ(output.size(), 1u);
  return std::vector<float>(output[0].histogram, output[0].histogram + 6);
}

void
expectInputError(const std::function<void()>& call, const std::string& fragment)
{
  try {
    call();
    ADD_FAILURE() << "no InputError";
  } catch (const pcl_grasp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("TaperEstimation"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}


struct SliceCounts
{
  std::size_t lower = 0, upper = 0, either = 0;
};

/** The reference: every point tested against both slices of thickness t along axis. */
SliceCounts
bruteForceCounts(const Cloud& cloud, int axis, double t)
{
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : cloud) {
    lo = std::min(lo, static_cast<double>(p.data[axis]));
    hi = std::max(hi, static_cast<double>(p.data[axis]));
  }
  SliceCounts counts;
  for (const auto& p : cloud) {
    const double c = p.data[axis];
    const bool in_lower = c >= lo && c <= lo + t;
    const bool in_upper = c >= hi - t && c <= hi;
    counts.lower += in_lower;
    counts.upper += in_upper;
    counts.either += in_lower || in_upper;
  }
  return counts;
}
}  // namespace

TEST(TaperEstimation, SliceCountsMatchABruteForceReferenceAndTheSlicesAreTheThinnestAllowed)
{
  for (const std::string kind : {"mug", "bottle", "bowl"}) {
    const auto cloud = alignedObject(kind);
    for (const auto cloud_used : {cloud, cone(400)}) {
      Estimation estimation;
      estimation.setInputCloud(cloud_used);
      Values output;
      estimation.compute(output);
      for (int axis = 0; axis < 3; ++axis) {
        const double t = estimation.getSliceThickness()[axis];
        const SliceCounts expected = bruteForceCounts(*cloud_used, axis, t);
        EXPECT_EQ(estimation.getLowerCounts()[axis], expected.lower) << kind << " axis " << axis;
        EXPECT_EQ(estimation.getUpperCounts()[axis], expected.upper) << kind << " axis " << axis;
        EXPECT_EQ(estimation.getEndCounts()[axis], expected.either) << kind << " axis " << axis;
        EXPECT_GE(expected.lower, 10u);
        EXPECT_GE(expected.upper, 10u);
        EXPECT_FLOAT_EQ(output[0].histogram[axis],
                        static_cast<float>(expected.lower) / (expected.lower + expected.upper));
        EXPECT_FLOAT_EQ(output[0].histogram[3 + axis],
                        static_cast<float>(expected.either) / cloud_used->size());
        // A whole number of steps of 5% of the extent, and one step fewer is too thin.
        const double extent = estimation.getMaximum()[axis] - estimation.getMinimum()[axis];
        const double steps = t / (0.05 * extent);
        EXPECT_NEAR(steps, std::round(steps), 1e-9);
        if (steps > 1.5) {
          const SliceCounts thinner = bruteForceCounts(*cloud_used, axis, t - 0.05 * extent);
          EXPECT_TRUE(thinner.lower < 10 || thinner.upper < 10) << kind << " axis " << axis;
        }
      }
    }
  }
}

TEST(TaperEstimation, ConeTapersAlongItsAxisOnly)
{
  Estimation estimation;
  estimation.setInputCloud(cone());
  Values output;
  estimation.compute(output);
  // Wide base at the bottom: far more points in the lower slice than around the apex.
  EXPECT_GT(output[0].histogram[2], 0.9);
  EXPECT_GT(estimation.getLowerCounts()[2], 10 * estimation.getUpperCounts()[2]);
  EXPECT_NEAR(output[0].histogram[0], 0.5, 0.05);
  EXPECT_NEAR(output[0].histogram[1], 0.5, 0.05);
}

TEST(TaperEstimation, SparseApexGrowsTheSliceUntilItHoldsTenPoints)
{
  // 1000 points: the top 5% of the height holds 0.25% of the mantle, about 2 points.
  Estimation estimation;
  estimation.setInputCloud(cone(1000));
  Values output;
  estimation.compute(output);
  EXPECT_GT(estimation.getSliceThickness()[2], 1.5 * 0.05 * 0.15);
  EXPECT_GE(estimation.getUpperCounts()[2], 10u);
}

TEST(TaperEstimation, ConeStandingOnItsApexTapersTheOtherWay)
{
  auto inverted = std::make_shared<Cloud>(*cone());
  for (auto& p : *inverted)
    p.z = 0.15f - p.z;
  EXPECT_LT(valuesOf(inverted)[2], 0.1);
}

TEST(TaperEstimation, CylinderDoesNotTaper)
{
  const auto v = valuesOf(sample(pcl_grasp::synthetic::makeCylinder(0.04f, 0.12f)));
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_NEAR(v[axis], 0.5, 0.05) << axis;
}

TEST(TaperEstimation, ScaleByAThousandChangesNothing)
{
  for (const auto& cloud : {alignedObject("mug"), cone()}) {
    auto millimetres = std::make_shared<Cloud>(*cloud);
    for (auto& p : *millimetres)
      p.getVector3fMap() *= 1000.f;
    const auto a = valuesOf(cloud), b = valuesOf(millimetres);
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(a[i], b[i], 0.01) << i;
  }
}

TEST(TaperEstimation, PointOrderChangesNothing)
{
  const auto cloud = alignedObject("mug");
  auto shuffled = std::make_shared<Cloud>(*cloud);
  std::mt19937 engine(5);
  std::shuffle(shuffled->begin(), shuffled->end(), engine);
  EXPECT_EQ(valuesOf(cloud), valuesOf(shuffled));
}

TEST(TaperEstimation, HalfDensityChangesLittle)
{
  for (const auto& cloud : {alignedObject("mug"), alignedObject("bottle"), cone()}) {
    const auto a = valuesOf(cloud), b = valuesOf(halfDensity(cloud));
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(a[i], b[i], 0.05) << i;
  }
}

TEST(TaperEstimation, EveryHouseholdObjectGivesValuesInTheUnitInterval)
{
  for (const std::string& kind : pcl_grasp::synthetic::objectKinds()) {
    const auto v = valuesOf(alignedObject(kind));
    for (int i = 0; i < 6; ++i) {
      EXPECT_GE(v[i], 0.f) << kind << " " << i;
      EXPECT_LE(v[i], 1.f) << kind << " " << i;
    }
  }
}

TEST(TaperEstimation, FlatAxisOfCoplanarPointsIsHalfAndLineAlongXIsEven)
{
  auto plane = std::make_shared<Cloud>();
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      plane->push_back(pcl::PointXYZ(0.01f * i, 0.01f * j, 0.f));
  Estimation estimation;
  estimation.setInputCloud(plane);
  Values output;
  estimation.compute(output);
  EXPECT_EQ(output[0].histogram[2], 0.5f);
  EXPECT_EQ(output[0].histogram[5], 1.f);
  EXPECT_EQ(estimation.getSliceThickness()[2], 0.0);
  EXPECT_EQ(output[0].histogram[0], 0.5f);  // 10 points on each edge line, first slice

  auto line = std::make_shared<Cloud>();
  for (int i = 0; i < 100; ++i)
    line->push_back(pcl::PointXYZ(0.001f * i, 0.f, 0.f));
  const auto v = valuesOf(line);
  EXPECT_EQ(v[0], 0.5f);
  EXPECT_EQ(v[1], 0.5f);
  EXPECT_EQ(v[2], 0.5f);
}

TEST(TaperEstimation, IdenticalPointsAreAnInputError)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 50; ++i)
    cloud->push_back(pcl::PointXYZ(0.1f, 0.2f, 0.3f));
  expectInputError([&] { valuesOf(cloud); }, "all points identical");
}

TEST(TaperEstimation, FewerThanTwiceTheSlicePointsIsAnInputError)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 19; ++i)
    cloud->push_back(pcl::PointXYZ(0.01f * i, 0.f, 0.f));
  cloud->push_back(pcl::PointXYZ(NAN, 0.f, 0.f));
  expectInputError([&] { valuesOf(cloud); }, "at least 20 finite points");
  cloud->push_back(pcl::PointXYZ(0.19f, 0.f, 0.f));
  EXPECT_EQ(valuesOf(cloud)[0], 0.5f);  // 20 points: both halves, 10 each
  Estimation estimation;
  Values output;
  expectInputError([&] { estimation.compute(output); }, "no input cloud");
}

TEST(TaperEstimation, NanPointsAreIgnored)
{
  const auto cloud = cone(2000);
  auto with_nan = std::make_shared<Cloud>(*cloud);
  for (int i = 0; i < 100; ++i)
    with_nan->insert(with_nan->begin() + 13 * i, pcl::PointXYZ(0.f, NAN, 0.f));
  with_nan->is_dense = false;
  EXPECT_EQ(valuesOf(cloud), valuesOf(with_nan));
}

TEST(TaperEstimation, IndicesSelectThePointsUsed)
{
  const auto base = cone(2000);
  auto both = std::make_shared<Cloud>(*base);
  *both += *sample(pcl_grasp::synthetic::makeSphere(0.5f), 2000);
  auto indices = std::make_shared<pcl::Indices>();
  for (int i = 0; i < static_cast<int>(base->size()); ++i)
    indices->push_back(i);
  Estimation estimation;
  estimation.setInputCloud(both);
  estimation.setIndices(indices);
  Values output;
  estimation.compute(output);
  EXPECT_EQ(std::vector<float>(output[0].histogram, output[0].histogram + 6), valuesOf(base));
}

TEST(TaperEstimation, BadParametersAreParameterErrorsNamingTheField)
{
  Estimation estimation;
  for (const double fraction : {0.0, -0.1, 0.51, static_cast<double>(NAN)}) {
    Estimation::Parameters parameters;
    parameters.initial_slice_fraction = fraction;
    try {
      estimation.setParameters(parameters);
      ADD_FAILURE() << "no ParameterError for " << fraction;
    } catch (const pcl_grasp::ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find("initial_slice_fraction"), std::string::npos);
    }
  }
  for (const std::size_t count : {std::size_t{0}, Estimation::kMaxPointsPerSlice + 1}) {
    Estimation::Parameters parameters;
    parameters.min_points_per_slice = count;
    try {
      estimation.setParameters(parameters);
      ADD_FAILURE() << "no ParameterError for " << count;
    } catch (const pcl_grasp::ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find("min_points_per_slice"), std::string::npos);
    }
  }
}
