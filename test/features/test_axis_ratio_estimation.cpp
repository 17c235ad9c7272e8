#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/axis_ratio_estimation.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "cloud_fixtures.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Ratios = pcl::PointCloud<pcl::Histogram<3>>;
using Estimation = pcl_grasp::AxisRatioEstimation<pcl::PointXYZ>;

namespace
{
using pcl_grasp_test::halfDensity;
using pcl_grasp_test::sample;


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
ratiosOf(const Cloud::ConstPtr& cloud, const Estimation::Parameters& parameters = {})
{
  Estimation estimation;
  estimation.setParameters(parameters);
  estimation.setInputCloud(cloud);
  Ratios output;
  estimation.compute(output);
  EXPECT_EQ(output.size(), 1u);
  return {output[0].histogram[0], output[0].histogram[1], output[0].histogram[2]};
}

void
expectInputError(const std::function<void()>& call, const std::string& fragment)
{
  try {
    call();
    ADD_FAILURE() << "no InputError";
  } catch (const pcl_grasp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("AxisRatioEstimation"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(AxisRatioEstimation, TallCylinderHasSmallMinorAndMiddleRatiosAndARoundSection)
{
  const auto r = ratiosOf(sample(pcl_grasp::synthetic::makeCylinder(0.03f, 0.3f)));
  // Diameter 0.06 over height 0.3; the 1% trim costs a round section well under 0.1%.
  EXPECT_NEAR(r[0], 0.2, 0.004);
  EXPECT_NEAR(r[1], 0.2, 0.004);
  EXPECT_GT(r[2], 0.98);
}

TEST(AxisRatioEstimation, SphereIsNearOneOnEveryRatio)
{
  const auto r = ratiosOf(sample(pcl_grasp::synthetic::makeSphere(0.05f)));
  for (const float value : r)
    EXPECT_GT(value, 0.97);
}

TEST(AxisRatioEstimation, BoxGivesItsSideRatiosAndLengthsAlongItsAxes)
{
  Estimation estimation;
  estimation.setInputCloud(sample(pcl_grasp::synthetic::makeBox(0.1f, 0.2f, 0.4f)));
  Ratios output;
  estimation.compute(output);
  EXPECT_NEAR(output[0].histogram[0], 0.25, 0.02 * 0.25);
  EXPECT_NEAR(output[0].histogram[1], 0.5, 0.02 * 0.5);
  EXPECT_NEAR(output[0].histogram[2], 0.5, 0.02 * 0.5);
  const Eigen::Vector3d& lengths = estimation.getAxisLengths();
  EXPECT_NEAR(lengths[0], 0.4, 0.02 * 0.4);
  EXPECT_NEAR(lengths[1], 0.2, 0.02 * 0.2);
  EXPECT_NEAR(lengths[2], 0.1, 0.02 * 0.1);
  const Eigen::Matrix3d& axes = estimation.getAxes();
  EXPECT_GT(std::abs(axes(2, 0)), 0.999);  // major along Z
  EXPECT_GT(std::abs(axes(1, 1)), 0.999);  // middle along Y
  EXPECT_GT(std::abs(axes(0, 2)), 0.999);  // minor along X
  EXPECT_NEAR(axes.determinant(), 1.0, 1e-9);
  EXPECT_NEAR(estimation.getCentroid().z(), 0.2, 0.005);
}

TEST(AxisRatioEstimation, PrincipalAxesFollowARotatedBoxButAxisAlignedExtentsDoNot)
{
  const auto box = sample(pcl_grasp::synthetic::makeBox(0.1f, 0.2f, 0.4f));
  auto rotated = std::make_shared<Cloud>();
  const Eigen::Affine3f rotation(
      Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1.f, 2.f, 3.f).normalized()));
  for (const auto& p : *box) {
    const Eigen::Vector3f q = rotation * p.getVector3fMap();
    rotated->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  const auto pca = ratiosOf(rotated);
  EXPECT_NEAR(pca[0], 0.25, 0.005);
  EXPECT_NEAR(pca[1], 0.5, 0.01);
  Estimation::Parameters aligned_only;
  aligned_only.use_principal_axes = false;
  // Along X, Y, Z of the original frame the box gives its true sides exactly...
  const auto upright = ratiosOf(box, aligned_only);
  EXPECT_NEAR(upright[0], 0.25, 0.005);
  EXPECT_NEAR(upright[1], 0.5, 0.01);
  // ...but a rotated box's axis-aligned extents are those of its bounding box, far rounder.
  const auto tilted = ratiosOf(rotated, aligned_only);
  EXPECT_GT(tilted[0], 0.4);
}

TEST(AxisRatioEstimation, TrimmingIgnoresAFewStrayPoints)
{
  auto cloud = sample(pcl_grasp::synthetic::makeBox(0.1f, 0.2f, 0.4f));
  const auto clean = ratiosOf(cloud);
  for (int i = 0; i < 10; ++i)  // 0.2% of the points, a metre away along X
    cloud->push_back(pcl::PointXYZ(1.f + 0.01f * i, 0.f, 0.2f));
  const auto noisy = ratiosOf(cloud);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(noisy[i], clean[i], 0.01);
  Estimation::Parameters untrimmed;
  untrimmed.extent_trim_fraction = 0.0;
  EXPECT_LT(ratiosOf(cloud, untrimmed)[1], 0.4);  // the strays make the major axis 1.1 m long
}

TEST(AxisRatioEstimation, ScaleByAThousandChangesNothing)
{
  const auto metres = alignedObject("mug");
  auto millimetres = std::make_shared<Cloud>(*metres);
  for (auto& p : *millimetres)
    p.getVector3fMap() *= 1000.f;
  const auto a = ratiosOf(metres), b = ratiosOf(millimetres);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(a[i], b[i], 1e-4);
}

TEST(AxisRatioEstimation, PointOrderChangesNothing)
{
  const auto cloud = alignedObject("bottle");
  auto shuffled = std::make_shared<Cloud>(*cloud);
  std::mt19937 engine(3);
  std::shuffle(shuffled->begin(), shuffled->end(), engine);
  const auto a = ratiosOf(cloud), b = ratiosOf(shuffled);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(a[i], b[i], 1e-5);
}

TEST(AxisRatioEstimation, HalfDensityChangesLittle)
{
  for (const std::string kind : {"mug", "bowl", "box"}) {
    const auto cloud = alignedObject(kind);
    const auto a = ratiosOf(cloud), b = ratiosOf(halfDensity(cloud));
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(a[i], b[i], 0.05) << kind << " ratio " << i;
  }
}

TEST(AxisRatioEstimation, EveryHouseholdObjectGivesValuesInTheUnitInterval)
{
  for (const std::string& kind : pcl_grasp::synthetic::objectKinds()) {
    const auto r = ratiosOf(alignedObject(kind));
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(r[i], 0.f) << kind;
      EXPECT_LE(r[i], 1.f) << kind;
    }
    EXPECT_LE(r[0], r[1]) << kind;  // minor/major <= middle/major
  }
}

TEST(AxisRatioEstimation, CoplanarPointsGiveZeroMinorRatios)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 10; ++j)  // a 0.2 by 0.1 grid on a tilted plane
      cloud->push_back(pcl::PointXYZ(0.01f * i, 0.01f * j, 0.3f * 0.01f * i + 0.5f));
  const auto r = ratiosOf(cloud);
  EXPECT_EQ(r[0], 0.f);
  EXPECT_EQ(r[2], 0.f);
  // Sides 0.1 and 0.2 * sqrt(1 + 0.3^2), trimmed alike (the grid is uniform).
  EXPECT_NEAR(r[1], 0.1 / (0.2 * std::sqrt(1.09)), 0.01);
}

TEST(AxisRatioEstimation, CollinearPointsAreAnInputError)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 100; ++i)
    cloud->push_back(pcl::PointXYZ(0.001f * i + 0.3f, 0.002f * i - 0.1f, 0.003f * i));
  expectInputError([&] { ratiosOf(cloud); }, "all points on a line");
}

TEST(AxisRatioEstimation, IdenticalPointsAreAnInputError)
{
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 50; ++i)
    cloud->push_back(pcl::PointXYZ(0.1f, 0.2f, 0.3f));
  expectInputError([&] { ratiosOf(cloud); }, "all points identical");
}

TEST(AxisRatioEstimation, TooFewPointsAndNoInputAreInputErrors)
{
  auto cloud = std::make_shared<Cloud>();
  cloud->push_back(pcl::PointXYZ(0.f, 0.f, 0.f));
  cloud->push_back(pcl::PointXYZ(1.f, 0.f, 0.f));
  cloud->push_back(pcl::PointXYZ(NAN, 1.f, 0.f));
  expectInputError([&] { ratiosOf(cloud); }, "at least 3 finite points");
  Estimation estimation;
  Ratios output;
  expectInputError([&] { estimation.compute(output); }, "no input cloud");
}

TEST(AxisRatioEstimation, NanPointsAreIgnored)
{
  const auto cloud = sample(pcl_grasp::synthetic::makeBox(0.1f, 0.2f, 0.4f), 2000);
  auto with_nan = std::make_shared<Cloud>(*cloud);
  for (int i = 0; i < 100; ++i)
    with_nan->insert(with_nan->begin() + 17 * i, pcl::PointXYZ(NAN, 0.f, INFINITY));
  with_nan->is_dense = false;
  const auto a = ratiosOf(cloud), b = ratiosOf(with_nan);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(a[i], b[i], 1e-6);
}

TEST(AxisRatioEstimation, IndicesSelectThePointsUsed)
{
  const auto box = sample(pcl_grasp::synthetic::makeBox(0.1f, 0.2f, 0.4f), 3000);
  auto both = std::make_shared<Cloud>(*box);
  *both += *sample(pcl_grasp::synthetic::makeSphere(0.5f), 3000);
  auto indices = std::make_shared<pcl::Indices>();
  for (int i = 0; i < static_cast<int>(box->size()); ++i)
    indices->push_back(i);
  Estimation estimation;
  estimation.setInputCloud(both);
  estimation.setIndices(indices);
  Ratios output;
  estimation.compute(output);
  const auto alone = ratiosOf(box);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(output[0].histogram[i], alone[i], 1e-6);
}

TEST(AxisRatioEstimation, BadParametersAreParameterErrorsNamingTheField)
{
  Estimation estimation;
  for (const double trim : {-0.01, 0.25, 0.5, static_cast<double>(NAN)}) {
    Estimation::Parameters parameters;
    parameters.extent_trim_fraction = trim;
    try {
      estimation.setParameters(parameters);
      ADD_FAILURE() << "no ParameterError for " << trim;
    } catch (const pcl_grasp::ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find("extent_trim_fraction"), std::string::npos);
    }
  }
}
