#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/axis_ratio_estimation.h>
#include <pcl_grasp/features/cylinder_handle_estimation.h>
#include <pcl_grasp/features/hough_handle_estimation.h>
#include <pcl_grasp/features/projected_circle_fit.h>
#include <pcl_grasp/features/projected_rectangle_fit.h>
#include <pcl_grasp/features/shape_signature.h>
#include <pcl_grasp/features/shape_signature_estimation.h>
#include <pcl_grasp/features/taper_estimation.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/common/transforms.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "cloud_fixtures.h"
#include "test_support.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Estimation = pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ>;
using Signature = std::array<float, 14>;

namespace
{
using pcl_grasp_test::halfDensity;
using pcl_grasp_test::sample;

Cloud::Ptr
aligned(const Cloud::ConstPtr& cloud)
{
  pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
  align.setParameters({Eigen::Vector3f::UnitZ(), true});
  align.setInputCloud(cloud);
  auto output = std::make_shared<Cloud>();
  align.filter(*output);
  return output;
}

Cloud::Ptr
alignedObject(const std::string& kind, std::size_t num_points = 3000)
{
  return aligned(sample(pcl_grasp::synthetic::makeObject(kind), num_points));
}

Signature
signatureOf(const Cloud::ConstPtr& cloud, const Estimation::Parameters& parameters = {},
            const pcl::IndicesPtr& indices = nullptr)
{
  Estimation estimation;
  estimation.setParameters(parameters);
  estimation.setInputCloud(cloud);
  if (indices)
    estimation.setIndices(indices);
  pcl::PointCloud<pcl_grasp::ShapeSignature14> output;
  estimation.compute(output);
  EXPECT_EQ(output.size(), 1u);
  Signature values;
  std::copy(output[0].histogram, output[0].histogram + 14, values.begin());
  return values;
}

/** The values of one feature class run alone on the cloud. */
template <typename Feature, int N>
std::vector<float>
aloneValues(const Cloud::ConstPtr& cloud, const typename Feature::Parameters& parameters)
{
  Feature feature;
  feature.setParameters(parameters);
  feature.setInputCloud(cloud);
  pcl::PointCloud<pcl::Histogram<N>> output;
  feature.compute(output);
  return std::vector<float>(output[0].histogram, output[0].histogram + N);
}

/** The reference: each feature run alone, its values concatenated in the signature's order. */
Signature
referenceSignature(const Cloud::ConstPtr& cloud, const Estimation::Parameters& p)
{
  std::vector<float> all;
  const auto append = [&all](const std::vector<float>& values) {
    all.insert(all.end(), values.begin(), values.end());
  };
  append(aloneValues<pcl_grasp::AxisRatioEstimation<pcl::PointXYZ>, 3>(cloud, p.axis_ratio));
  append(aloneValues<pcl_grasp::TaperEstimation<pcl::PointXYZ>, 6>(cloud, p.taper));
  append(aloneValues<pcl_grasp::ProjectedCircleFit<pcl::PointXYZ>, 2>(cloud, p.circle));
  append(aloneValues<pcl_grasp::ProjectedRectangleFit<pcl::PointXYZ>, 2>(cloud, p.rectangle));
  if (p.handle == Estimation::HandleMethod::hough)
    append(aloneValues<pcl_grasp::HoughHandleEstimation<pcl::PointXYZ>, 1>(cloud, p.hough_handle));
  else
    append(aloneValues<pcl_grasp::CylinderHandleEstimation<pcl::PointXYZ>, 1>(cloud,
                                                                             p.cylinder_handle));
  EXPECT_EQ(all.size(), 14u);
  Signature values{};
  std::copy(all.begin(), all.end(), values.begin());
  return values;
}

Estimation::Parameters
houghParameters()
{
  Estimation::Parameters parameters;
  parameters.handle = Estimation::HandleMethod::hough;
  return parameters;
}

/** Largest |a[i] - b[i]| per entry, accumulated into max_deviation. */
void
accumulateDeviation(const Signature& a, const Signature& b, Signature& max_deviation)
{
  for (int i = 0; i < 14; ++i)
    max_deviation[i] = std::max(max_deviation[i], std::abs(a[i] - b[i]));
}

void
printDeviation(const std::string& what, const Signature& max_deviation)
{
  std::printf("max deviation, %s:", what.c_str());
  for (int i = 0; i < 14; ++i)
    std::printf(" %s=%.1e", pcl_grasp::shapeSignatureEntryNames()[i], max_deviation[i]);
  std::printf("\n");
}

void
expectWithin(const Signature& max_deviation, const Signature& tolerance, const std::string& what)
{
  for (int i = 0; i < 14; ++i)
    EXPECT_LE(max_deviation[i], tolerance[i])
        << what << ": entry " << i << " " << pcl_grasp::shapeSignatureEntryNames()[i];
}

const std::vector<std::string> kInvarianceKinds = {"mug", "bottle", "bowl"};

/** Tolerance per entry for the point order: float rounding of sums taken in another order. */
constexpr Signature kOrderTolerance = {1e-4f, 1e-4f, 1e-4f, 1e-4f, 1e-4f, 1e-4f, 1e-4f,
                                       1e-4f, 1e-4f, 1e-4f, 1e-4f, 1e-4f, 1e-4f, 1e-4f};
/** Tolerance per entry for x1000 scale and for yaw with UprightAlignment (normalize_yaw) in
 * front: every threshold is relative and the alignment turns each yawed copy back onto the same
 * frame, so only float rounding remains (measured below 1e-6), but that rounding may move a point
 * across a slice boundary, which moves a taper by about 1 / (2 x 250 points in a slice) = 0.002. */
constexpr Signature kRoundingTolerance = {5e-3f, 5e-3f, 5e-3f, 5e-3f, 5e-3f, 5e-3f, 5e-3f,
                                          5e-3f, 5e-3f, 5e-3f, 5e-3f, 5e-3f, 5e-3f, 5e-3f};
/** Tolerance per entry at half the density: the blocks' own documented bound, 0.05, for the
 * slice counts (tapers, end fractions) and the end fits, whose outlines the voxel grid thins
 * unevenly; 0.02 for the axis ratios and the handle (robust extents and a ratio of point counts
 * over the whole object). Measured maxima are in docs/features.md (the shape signature, "Invariances"). */
constexpr Signature kHalfDensityTolerance = {0.02f, 0.02f, 0.02f, 0.05f, 0.05f, 0.05f, 0.05f,
                                             0.05f, 0.05f, 0.05f, 0.05f, 0.05f, 0.05f, 0.02f};
void
expectInputError(const std::function<void()>& call)
{
  try {
    call();
    ADD_FAILURE() << "no InputError";
  } catch (const pcl_grasp::InputError& e) {
    EXPECT_FALSE(std::string(e.what()).empty());
  }
}
}  // namespace

TEST(ShapeSignature14, EntryNamesAreUniqueSnakeCaseAndInTheDocumentedOrder)
{
  const auto& names = pcl_grasp::shapeSignatureEntryNames();
  EXPECT_EQ(pcl_grasp::ShapeSignature14::descriptorSize(), 14);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), 14u);
  for (const char* name : names) {
    const std::string s(name);
    EXPECT_FALSE(s.empty());
    EXPECT_TRUE(std::all_of(s.begin(), s.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    })) << s;
  }
  EXPECT_STREQ(names[0], "axis_ratio_minor_major");
  EXPECT_STREQ(names[3], "taper_x");
  EXPECT_STREQ(names[8], "end_fraction_z");
  EXPECT_STREQ(names[9], "circle_fit_lower");
  EXPECT_STREQ(names[12], "rectangle_fit_upper");
  EXPECT_STREQ(names[13], "handle");
}

TEST(ShapeSignature14, SurvivesAPcdRoundTrip)
{
  pcl::PointCloud<pcl_grasp::ShapeSignature14> cloud;
  cloud.resize(2);
  for (int p = 0; p < 2; ++p)
    for (int i = 0; i < 14; ++i)
      cloud[p].histogram[i] = 0.1f * static_cast<float>(p) + 1.f / static_cast<float>(i + 3);
  pcl_grasp_test::TempDir dir;
  const std::string path = dir.file("signature.pcd");
  ASSERT_EQ(pcl::io::savePCDFile(path, cloud, true), 0);
  pcl::PointCloud<pcl_grasp::ShapeSignature14> loaded;
  ASSERT_EQ(pcl::io::loadPCDFile(path, loaded), 0);
  ASSERT_EQ(loaded.size(), 2u);
  for (int p = 0; p < 2; ++p)
    for (int i = 0; i < 14; ++i)
      EXPECT_EQ(loaded[p].histogram[i], cloud[p].histogram[i]) << p << " " << i;
  EXPECT_NE(pcl_grasp_test::readFile(path).find("shape_signature"), std::string::npos);
}

TEST(ShapeSignatureEstimation, EntriesEqualTheFeaturesRunAlone)
{
  for (const std::string kind : {"mug", "bottle", "bowl", "box"}) {
    const auto cloud = alignedObject(kind);
    for (const auto& parameters : {Estimation::Parameters{}, houghParameters()}) {
      const Signature expected = referenceSignature(cloud, parameters);
      const Signature actual = signatureOf(cloud, parameters);
      for (int i = 0; i < 14; ++i)
        EXPECT_EQ(actual[i], expected[i]) << kind << " entry " << i;
    }
  }
}

TEST(ShapeSignatureEstimation, ComputeGivesOnePointWithTheInputHeaderAsPclFeatureDoes)
{
  const auto cloud = std::make_shared<Cloud>(*alignedObject("mug"));
  cloud->header.frame_id = "camera";
  cloud->header.stamp = 42;
  Estimation estimation;
  estimation.setInputCloud(cloud);
  pcl::PointCloud<pcl_grasp::ShapeSignature14> ours, through_base;
  ours.resize(5);  // a previous result of another size
  estimation.compute(ours);
  // Through the base class: pcl::Feature::compute first sizes the output to one point per index.
  static_cast<pcl::Feature<pcl::PointXYZ, pcl_grasp::ShapeSignature14>&>(estimation).compute(
      through_base);
  for (const auto* output : {&ours, &through_base}) {
    ASSERT_EQ(output->size(), 1u);
    EXPECT_EQ(output->width, 1u);
    EXPECT_EQ(output->height, 1u);
    EXPECT_EQ(output->header.frame_id, "camera");
    EXPECT_EQ(output->header.stamp, 42u);
  }
  for (int i = 0; i < 14; ++i)
    EXPECT_EQ(ours[0].histogram[i], through_base[0].histogram[i]) << "entry " << i;
}

TEST(ShapeSignatureEstimation, EveryEntryIsFiniteAndInTheUnitIntervalOnEveryGeneratedObject)
{
  for (const auto& kind : pcl_grasp::synthetic::objectKinds()) {
    const auto cloud = alignedObject(kind);
    for (const auto& parameters : {Estimation::Parameters{}, houghParameters()}) {
      const Signature values = signatureOf(cloud, parameters);
      for (int i = 0; i < 14; ++i) {
        EXPECT_TRUE(std::isfinite(values[i])) << kind << " entry " << i;
        EXPECT_GE(values[i], 0.f) << kind << " entry " << i;
        EXPECT_LE(values[i], 1.f) << kind << " entry " << i;
      }
    }
  }
}

TEST(ShapeSignatureEstimation, HoughHandleChangesOnlyTheLastEntry)
{
  for (const std::string kind : {"mug", "glass"}) {
    const auto cloud = alignedObject(kind);
    Estimation estimation;
    estimation.setParameters(houghParameters());
    estimation.setInputCloud(cloud);
    pcl::PointCloud<pcl_grasp::ShapeSignature14> hough;
    estimation.compute(hough);
    const Signature cylinder = signatureOf(cloud);
    for (int i = 0; i < 13; ++i)
      EXPECT_EQ(hough[0].histogram[i], cylinder[i]) << kind << " entry " << i;
    const auto alone = aloneValues<pcl_grasp::HoughHandleEstimation<pcl::PointXYZ>, 1>(cloud, {});
    EXPECT_EQ(hough[0].histogram[13], alone[0]) << kind;
    // The Hough block's side results are those of its own run.
    pcl_grasp::HoughHandleEstimation<pcl::PointXYZ> reference;
    reference.setInputCloud(cloud);
    pcl::PointCloud<pcl::Histogram<1>> unused;
    reference.compute(unused);
    EXPECT_EQ(estimation.getHoughHandle().getHandleIndices(), reference.getHandleIndices());
  }
  // The generated mug's handle is seen by both methods.
  const auto mug = alignedObject("mug");
  EXPECT_GT(signatureOf(mug)[13], 0.5f);
  EXPECT_GT(signatureOf(mug, houghParameters())[13], 0.5f);
}

TEST(ShapeSignatureEstimation, ExposesTheCylinderHandleSideResults)
{
  const auto mug = alignedObject("mug");
  Estimation estimation;
  estimation.setInputCloud(mug);
  pcl::PointCloud<pcl_grasp::ShapeSignature14> output;
  estimation.compute(output);
  pcl_grasp::CylinderHandleEstimation<pcl::PointXYZ> reference;
  reference.setInputCloud(mug);
  pcl::PointCloud<pcl::Histogram<1>> unused;
  reference.compute(unused);
  EXPECT_FALSE(estimation.getCylinderHandle().getHandleIndices().empty());
  EXPECT_EQ(estimation.getCylinderHandle().getHandleIndices(), reference.getHandleIndices());
  EXPECT_EQ(estimation.getCylinderHandle().getRadius(), reference.getRadius());
  EXPECT_EQ(estimation.getCylinderHandle().getSymmetryAngle(), reference.getSymmetryAngle());
}

TEST(ShapeSignatureEstimation, SameSignatureAtAThousandTimesTheScale)
{
  Signature max_deviation{};
  for (const auto& kind : kInvarianceKinds) {
    const auto cloud = alignedObject(kind, 5000);
    Cloud scaled;
    pcl::transformPointCloud(*cloud, scaled, Eigen::Affine3f(Eigen::Scaling(1000.f)));
    accumulateDeviation(signatureOf(cloud), signatureOf(std::make_shared<Cloud>(scaled)),
                        max_deviation);
  }
  printDeviation("x1000 scale", max_deviation);
  expectWithin(max_deviation, kRoundingTolerance, "x1000 scale");
}

TEST(ShapeSignatureEstimation, SameSignatureForAnyPointOrder)
{
  Signature max_deviation{};
  std::mt19937 random(7);
  for (const auto& kind : kInvarianceKinds) {
    const auto cloud = alignedObject(kind, 5000);
    auto shuffled = std::make_shared<Cloud>(*cloud);
    std::shuffle(shuffled->points.begin(), shuffled->points.end(), random);
    accumulateDeviation(signatureOf(cloud), signatureOf(shuffled), max_deviation);
  }
  printDeviation("shuffled order", max_deviation);
  expectWithin(max_deviation, kOrderTolerance, "shuffled order");
}

TEST(ShapeSignatureEstimation, NearlySameSignatureAtHalfTheDensity)
{
  Signature max_deviation{}, max_deviation_hough{};
  for (const auto& kind : kInvarianceKinds) {
    const auto cloud = alignedObject(kind, 5000);
    const auto half = halfDensity(cloud);
    accumulateDeviation(signatureOf(cloud), signatureOf(half), max_deviation);
    accumulateDeviation(signatureOf(cloud, houghParameters()), signatureOf(half, houghParameters()),
                        max_deviation_hough);
  }
  printDeviation("half density", max_deviation);
  printDeviation("half density, hough handle", max_deviation_hough);
  expectWithin(max_deviation, kHalfDensityTolerance, "half density");
  expectWithin(max_deviation_hough, kHalfDensityTolerance, "half density, hough handle");
}

TEST(ShapeSignatureEstimation, NearlySameSignatureUnderAnyYawWithUprightAlignment)
{
  Signature max_deviation{};
  for (const auto& kind : kInvarianceKinds) {
    const auto raw = sample(pcl_grasp::synthetic::makeObject(kind), 5000);
    const Signature reference = signatureOf(aligned(raw));
    for (const double yaw : {0.4, 1.3, 2.2, 3.1, 4.0, 5.5}) {
      Cloud turned;
      pcl::transformPointCloud(
          *raw, turned,
          Eigen::Affine3f(Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitZ())));
      accumulateDeviation(reference, signatureOf(aligned(std::make_shared<Cloud>(turned))),
                          max_deviation);
    }
  }
  printDeviation("yaw", max_deviation);
  expectWithin(max_deviation, kRoundingTolerance, "yaw");
}

TEST(ShapeSignatureEstimation, RespectsSetIndices)
{
  const auto mug = alignedObject("mug");
  // The mug's points at odd positions, junk (a far-away line of points) at even ones.
  auto mixed = std::make_shared<Cloud>();
  auto indices = std::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < mug->size(); ++i) {
    mixed->push_back(pcl::PointXYZ(5.f + 0.01f * static_cast<float>(i), -3.f, 2.f));
    indices->push_back(static_cast<int>(mixed->size()));
    mixed->push_back((*mug)[i]);
  }
  for (const auto& parameters : {Estimation::Parameters{}, houghParameters()}) {
    const Signature expected = signatureOf(mug, parameters);
    const Signature actual = signatureOf(mixed, parameters, indices);
    for (int i = 0; i < 14; ++i)
      EXPECT_EQ(actual[i], expected[i]) << "entry " << i;
  }
}

TEST(ShapeSignatureEstimation, IgnoresNanPoints)
{
  const auto mug = alignedObject("mug");
  auto with_nan = std::make_shared<Cloud>();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < mug->size(); ++i) {
    if (i % 7 == 0)
      with_nan->push_back(pcl::PointXYZ(nan, 0.f, nan));
    with_nan->push_back((*mug)[i]);
  }
  with_nan->is_dense = false;
  const Signature expected = signatureOf(mug);
  const Signature actual = signatureOf(with_nan);
  for (int i = 0; i < 14; ++i)
    EXPECT_EQ(actual[i], expected[i]) << "entry " << i;
}

TEST(ShapeSignatureEstimation, BadInputIsAnInputError)
{
  expectInputError([] {
    Estimation estimation;
    pcl::PointCloud<pcl_grasp::ShapeSignature14> output;
    estimation.compute(output);
  });
  expectInputError([] { signatureOf(std::make_shared<Cloud>()); });
  expectInputError([] {
    auto five = std::make_shared<Cloud>();
    for (int i = 0; i < 5; ++i)
      five->push_back(pcl::PointXYZ(0.01f * i, 0.02f * (i % 2), 0.03f * (i % 3)));
    signatureOf(five);
  });
  expectInputError([] {
    auto same = std::make_shared<Cloud>();
    for (int i = 0; i < 500; ++i)
      same->push_back(pcl::PointXYZ(0.1f, 0.2f, 0.3f));
    signatureOf(same);
  });
  expectInputError([] {
    auto all_nan = std::make_shared<Cloud>();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int i = 0; i < 500; ++i)
      all_nan->push_back(pcl::PointXYZ(nan, nan, nan));
    all_nan->is_dense = false;
    signatureOf(all_nan);
  });
}

TEST(ShapeSignatureEstimation, InvalidBlockParameterIsAParameterErrorAndChangesNothing)
{
  Estimation estimation;
  Estimation::Parameters bad;
  bad.axis_ratio.extent_trim_fraction = 0.02;
  bad.taper.initial_slice_fraction = 0.0;
  try {
    estimation.setParameters(bad);
    ADD_FAILURE() << "no ParameterError";
  } catch (const pcl_grasp::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("TaperEstimation"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("initial_slice_fraction"), std::string::npos) << e.what();
  }
  EXPECT_EQ(estimation.getParameters().axis_ratio.extent_trim_fraction, 0.01);
  EXPECT_EQ(estimation.getAxisRatio().getParameters().extent_trim_fraction, 0.01);

  Estimation::Parameters bad_handle;
  bad_handle.handle = static_cast<Estimation::HandleMethod>(7);
  EXPECT_THROW(estimation.setParameters(bad_handle), pcl_grasp::ParameterError);
  Estimation::Parameters bad_hough;
  bad_hough.hough_handle.raster_resolution = 2;
  EXPECT_THROW(estimation.setParameters(bad_hough), pcl_grasp::ParameterError);
}

TEST(ShapeSignatureEstimation, CoplanarOrCollinearPointsGiveAnInputErrorOrFiniteValues)
{
  auto square = std::make_shared<Cloud>();  // a flat 40 x 40 grid on z = 0
  auto line = std::make_shared<Cloud>();    // 400 points along X
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      square->push_back(pcl::PointXYZ(0.001f * i, 0.0015f * j, 0.f));
  for (int i = 0; i < 400; ++i)
    line->push_back(pcl::PointXYZ(0.001f * i, 0.f, 0.f));
  int accepted = 0;
  for (const auto& cloud : {square, line}) {
    for (const auto& parameters : {Estimation::Parameters{}, houghParameters()}) {
      try {
        const Signature values = signatureOf(cloud, parameters);
        ++accepted;
        for (int i = 0; i < 14; ++i) {
          EXPECT_TRUE(std::isfinite(values[i])) << "entry " << i;
          EXPECT_GE(values[i], 0.f) << "entry " << i;
          EXPECT_LE(values[i], 1.f) << "entry " << i;
        }
      } catch (const pcl_grasp::InputError& e) {
        EXPECT_FALSE(std::string(e.what()).empty());
      }
    }
  }
  // Collinear points have no axis ratios (AxisRatioEstimation: InputError).
  expectInputError([&line] { signatureOf(line); });
  std::printf("degenerate inputs accepted: %d of 4\n", accepted);
}
