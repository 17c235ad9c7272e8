#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/common/io.h>
#include <pcl/common/transforms.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using pcl_grasp::UprightAlignment;

namespace
{
/** A mug standing on z = 0 about the Z axis, handle towards +X. Every sampled point is also
 * mirrored in y, so that the XY covariance is exactly diagonal and X is exactly its major axis
 * (the handle lengthens the X extent), with the handle's tail giving a positive X skew. */
Cloud::Ptr
makeCanonicalMug()
{
  pcl_grasp::TriangleMesh mesh = pcl_grasp::synthetic::makeCylinder(0.04f, 0.10f, 64);
  pcl_grasp::TriangleMesh handle = pcl_grasp::synthetic::makeBox(0.02f, 0.012f, 0.06f);
  handle.transform(Eigen::Affine3f(Eigen::Translation3f(0.05f, 0.f, 0.02f)));
  mesh.append(handle);
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<pcl_grasp::TriangleMesh>(mesh));
  sampler.setParameters({1500, 7});
  Cloud half;
  sampler.sample(half);
  auto cloud = std::make_shared<Cloud>();
  for (const auto& p : half) {
    cloud->push_back(p);
    cloud->push_back(pcl::PointXYZ(p.x, -p.y, p.z));
  }
  return cloud;
}

Eigen::Affine3f
randomRigidTransform(std::mt19937& engine)
{
  std::normal_distribution<float> gauss;
  std::uniform_real_distribution<float> offset(-1.f, 1.f);
  Eigen::Quaternionf q(gauss(engine), gauss(engine), gauss(engine), gauss(engine));
  q.normalize();
  const float tx = offset(engine), ty = offset(engine), tz = offset(engine);
  return Eigen::Translation3f(tx, ty, tz) * q;
}

/** The mug moved so that its bounding box's XY centre is on the Z axis and its base on z = 0. */
Cloud
centredOnZAxis(const Cloud& cloud)
{
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = -lo;
  for (const auto& p : cloud) {
    lo = lo.cwiseMin(p.getVector3fMap());
    hi = hi.cwiseMax(p.getVector3fMap());
  }
  const Eigen::Vector3f shift(0.5f * (lo.x() + hi.x()), 0.5f * (lo.y() + hi.y()), lo.z());
  Cloud result = cloud;
  for (auto& p : result)
    p.getVector3fMap() -= shift;
  return result;
}

Cloud
align(const Cloud::ConstPtr& input, const UprightAlignment<pcl::PointXYZ>::Parameters& parameters,
      UprightAlignment<pcl::PointXYZ>& alignment)
{
  alignment.setParameters(parameters);
  alignment.setInputCloud(input);
  Cloud output;
  alignment.filter(output);
  return output;
}

float
maxPointDistance(const Cloud& a, const Cloud& b)
{
  float worst = 0.f;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, (a[i].getVector3fMap() - b[i].getVector3fMap()).norm());
  return worst;
}
}  // namespace

TEST(UprightAlignment, StandsATiltedObjectUprightOnTheZAxis)
{
  const Cloud::Ptr mug = makeCanonicalMug();
  std::mt19937 engine(3);
  const Eigen::Affine3f tilt = randomRigidTransform(engine);
  auto input = std::make_shared<Cloud>();
  pcl::transformPointCloud(*mug, *input, tilt);

  UprightAlignment<pcl::PointXYZ> alignment;
  const Cloud output = align(input, {tilt.linear() * Eigen::Vector3f::UnitZ()}, alignment);

  ASSERT_EQ(output.size(), mug->size());
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = -lo;
  for (const auto& p : output) {
    lo = lo.cwiseMin(p.getVector3fMap());
    hi = hi.cwiseMax(p.getVector3fMap());
  }
  EXPECT_EQ(lo.z(), 0.f);
  EXPECT_NEAR(0.5f * (lo.x() + hi.x()), 0.f, 1e-5f);
  EXPECT_NEAR(0.5f * (lo.y() + hi.y()), 0.f, 1e-5f);
  // Standing again means a pure turn about Z of the canonical mug: every height is kept.
  const Cloud expected = centredOnZAxis(*mug);
  for (std::size_t i = 0; i < output.size(); ++i)
    ASSERT_NEAR(output[i].z, expected[i].z, 1e-5f) << "point " << i;
  EXPECT_NEAR(hi.z(), 0.10f, 1e-5f);
}

TEST(UprightAlignment, YawNormalisationGivesTheSameCloudForAnyYaw)
{
  const Cloud::Ptr mug = makeCanonicalMug();
  const Cloud expected = centredOnZAxis(*mug);
  std::mt19937 engine(11);
  for (int k = 0; k < 12; ++k) {
    const Eigen::Affine3f pose =
        randomRigidTransform(engine) * Eigen::AngleAxisf(k * M_PI / 6.0 + 0.1, Eigen::Vector3f::UnitZ());
    auto input = std::make_shared<Cloud>();
    pcl::transformPointCloud(*mug, *input, pose);
    UprightAlignment<pcl::PointXYZ> alignment;
    UprightAlignment<pcl::PointXYZ>::Parameters parameters;
    parameters.up = pose.linear() * Eigen::Vector3f::UnitZ();
    parameters.normalize_yaw = true;
    const Cloud output = align(input, parameters, alignment);
    ASSERT_EQ(output.size(), expected.size());
    EXPECT_LT(maxPointDistance(output, expected), 1e-4f) << "yaw " << k;
  }
}

TEST(UprightAlignment, TransformsMapBetweenInputAndOutput)
{
  const Cloud::Ptr mug = makeCanonicalMug();
  std::mt19937 engine(5);
  const Eigen::Affine3f pose = randomRigidTransform(engine);
  auto input = std::make_shared<Cloud>();
  pcl::transformPointCloud(*mug, *input, pose);
  UprightAlignment<pcl::PointXYZ> alignment;
  UprightAlignment<pcl::PointXYZ>::Parameters parameters;
  parameters.up = pose.linear() * Eigen::Vector3f::UnitZ();
  parameters.normalize_yaw = true;
  const Cloud output = align(input, parameters, alignment);

  const Eigen::Affine3f forward = alignment.getTransform();
  const Eigen::Affine3f backward = alignment.getInverseTransform();
  EXPECT_TRUE((forward * backward).matrix().isIdentity(1e-6f));
  for (std::size_t i = 0; i < output.size(); ++i) {
    ASSERT_LT((backward * output[i].getVector3fMap() - (*input)[i].getVector3fMap()).norm(), 1e-6f);
    ASSERT_LT((forward * (*input)[i].getVector3fMap() - output[i].getVector3fMap()).norm(), 1e-6f);
  }
}

TEST(UprightAlignment, UpAlongMinusZTurnsTheObjectOverAboutX)
{
  const Cloud::Ptr mug = makeCanonicalMug();
  const Eigen::Affine3f upside_down =
      Eigen::Translation3f(0.3f, -0.2f, 0.5f) * Eigen::AngleAxisf(M_PI, Eigen::Vector3f::UnitX());
  auto input = std::make_shared<Cloud>();
  pcl::transformPointCloud(*mug, *input, upside_down);
  UprightAlignment<pcl::PointXYZ> alignment;
  const Cloud output = align(input, {-Eigen::Vector3f::UnitZ()}, alignment);
  EXPECT_LT(maxPointDistance(output, centredOnZAxis(*mug)), 1e-5f);
  EXPECT_TRUE(alignment.getTransform().linear().isApprox(
      Eigen::AngleAxisf(M_PI, Eigen::Vector3f::UnitX()).toRotationMatrix(), 1e-6f));
}

TEST(UprightAlignment, UpOfAnyLengthIsNormalised)
{
  const Cloud::Ptr mug = makeCanonicalMug();
  std::mt19937 engine(8);
  const Eigen::Affine3f pose = randomRigidTransform(engine);
  auto input = std::make_shared<Cloud>();
  pcl::transformPointCloud(*mug, *input, pose);
  const Eigen::Vector3f up = pose.linear() * Eigen::Vector3f::UnitZ();
  UprightAlignment<pcl::PointXYZ> unit, scaled;
  const Cloud from_unit = align(input, {up}, unit);
  const Cloud from_scaled = align(input, {37.5f * up}, scaled);
  EXPECT_LT(maxPointDistance(from_unit, from_scaled), 1e-6f);
}

TEST(UprightAlignment, CentroidCentrePutsTheMeanOnTheZAxis)
{
  const Cloud::Ptr mug = makeCanonicalMug();
  UprightAlignment<pcl::PointXYZ> alignment;
  UprightAlignment<pcl::PointXYZ>::Parameters parameters;
  parameters.centre = UprightAlignment<pcl::PointXYZ>::Parameters::Centre::centroid;
  const Cloud output = align(mug, parameters, alignment);
  double sum_x = 0.0, sum_y = 0.0;
  for (const auto& p : output) {
    sum_x += p.x;
    sum_y += p.y;
  }
  EXPECT_NEAR(sum_x / output.size(), 0.0, 1e-6);
  EXPECT_NEAR(sum_y / output.size(), 0.0, 1e-6);
  // The handle pulls the mean towards +X, but less far than the bounding-box centre (x = 0.01).
  const float mean_x = -alignment.getTransform().translation().x();
  EXPECT_GT(mean_x, 0.001f);
  EXPECT_LT(mean_x, 0.009f);
}

TEST(UprightAlignment, ZeroOrNonFiniteUpIsAParameterError)
{
  UprightAlignment<pcl::PointXYZ> alignment;
  for (const Eigen::Vector3f& up :
       {Eigen::Vector3f::Zero().eval(), Eigen::Vector3f(0.f, NAN, 1.f),
        Eigen::Vector3f(INFINITY, 0.f, 0.f)}) {
    try {
      alignment.setParameters({up});
      ADD_FAILURE() << "accepted up = " << up.transpose();
    }
    catch (const pcl_grasp::ParameterError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("UprightAlignment"), std::string::npos) << message;
      EXPECT_NE(message.find("up"), std::string::npos) << message;
    }
  }
  EXPECT_TRUE(alignment.getParameters().up.isApprox(Eigen::Vector3f::UnitZ()));
}

TEST(UprightAlignment, EmptyOrMissingInputIsAnInputError)
{
  UprightAlignment<pcl::PointXYZ> alignment;
  Cloud output;
  EXPECT_THROW(alignment.filter(output), pcl_grasp::InputError);
  alignment.setInputCloud(std::make_shared<Cloud>());
  EXPECT_THROW(alignment.filter(output), pcl_grasp::InputError);
}

TEST(UprightAlignment, FewerThanThreeFinitePointsIsAnInputError)
{
  auto cloud = std::make_shared<Cloud>();
  cloud->push_back(pcl::PointXYZ(0.f, 0.f, 0.f));
  cloud->push_back(pcl::PointXYZ(1.f, 0.f, 0.f));
  cloud->push_back(pcl::PointXYZ(NAN, 0.f, 0.f));
  cloud->is_dense = false;
  UprightAlignment<pcl::PointXYZ> alignment;
  alignment.setInputCloud(cloud);
  Cloud output;
  EXPECT_THROW(alignment.filter(output), pcl_grasp::InputError);
}

TEST(UprightAlignment, NonFinitePointsAreDroppedAndReportedAsRemoved)
{
  const Cloud::Ptr mug = makeCanonicalMug();
  auto with_nan = std::make_shared<Cloud>();
  for (std::size_t i = 0; i < mug->size(); ++i) {
    with_nan->push_back((*mug)[i]);
    if (i % 100 == 0)
      with_nan->push_back(pcl::PointXYZ(NAN, 0.f, INFINITY));
  }
  with_nan->is_dense = false;

  UprightAlignment<pcl::PointXYZ> clean_alignment;
  const Cloud expected = align(mug, {}, clean_alignment);
  UprightAlignment<pcl::PointXYZ> alignment(true);
  const Cloud output = align(with_nan, {}, alignment);
  ASSERT_EQ(output.size(), mug->size());
  EXPECT_TRUE(output.is_dense);
  EXPECT_EQ(output.height, 1u);
  EXPECT_EQ(maxPointDistance(output, expected), 0.f);
  EXPECT_EQ(alignment.getRemovedIndices()->size(), with_nan->size() - mug->size());
  EXPECT_EQ((*alignment.getRemovedIndices())[0], 1);
}

TEST(UprightAlignment, OnlyTheIndexedPointsAreUsedAndOutput)
{
  const Cloud::Ptr mug = makeCanonicalMug();
  std::mt19937 engine(2);
  const Eigen::Affine3f pose = randomRigidTransform(engine);
  auto input = std::make_shared<Cloud>();
  pcl::transformPointCloud(*mug, *input, pose);
  // The lower half of the body: a different bounding box and base than the whole mug.
  auto indices = std::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < mug->size(); i += 2)
    if ((*mug)[i].z < 0.05f)
      indices->push_back(static_cast<pcl::index_t>(i));
  auto subset = std::make_shared<Cloud>();
  pcl::copyPointCloud(*input, *indices, *subset);

  const UprightAlignment<pcl::PointXYZ>::Parameters parameters{
      pose.linear() * Eigen::Vector3f::UnitZ(), true};
  UprightAlignment<pcl::PointXYZ> on_subset;
  const Cloud expected = align(subset, parameters, on_subset);
  UprightAlignment<pcl::PointXYZ> alignment;
  alignment.setIndices(indices);
  const Cloud output = align(input, parameters, alignment);
  ASSERT_EQ(output.size(), indices->size());
  EXPECT_EQ(maxPointDistance(output, expected), 0.f);
}

TEST(UprightAlignment, NormalsTurnWithThePoints)
{
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(
      std::make_shared<pcl_grasp::TriangleMesh>(pcl_grasp::synthetic::makeBox(0.1f, 0.06f, 0.2f)));
  sampler.setParameters({500, 1});
  pcl::PointCloud<pcl::PointNormal> box;
  sampler.sample(box);
  std::mt19937 engine(4);
  const Eigen::Affine3f pose = randomRigidTransform(engine);
  auto input = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  pcl::transformPointCloudWithNormals(box, *input, pose);

  UprightAlignment<pcl::PointNormal> alignment;
  alignment.setParameters({pose.linear() * Eigen::Vector3f::UnitZ()});
  alignment.setInputCloud(input);
  pcl::PointCloud<pcl::PointNormal> output;
  alignment.filter(output);
  ASSERT_EQ(output.size(), box.size());
  for (std::size_t i = 0; i < box.size(); ++i)
    // Upright again: the Z component of every face normal (+-1 on the caps, 0 on the sides) is back.
    ASSERT_NEAR(output[i].normal_z, box[i].normal_z, 1e-5f) << "point " << i;
}

TEST(UprightAlignment, WorksInPlace)
{
  const Cloud::Ptr mug = makeCanonicalMug();
  std::mt19937 engine(9);
  const Eigen::Affine3f pose = randomRigidTransform(engine);
  auto cloud = std::make_shared<Cloud>();
  pcl::transformPointCloud(*mug, *cloud, pose);
  const UprightAlignment<pcl::PointXYZ>::Parameters parameters{
      pose.linear() * Eigen::Vector3f::UnitZ(), true};
  UprightAlignment<pcl::PointXYZ> separate;
  const Cloud expected = align(cloud, parameters, separate);
  UprightAlignment<pcl::PointXYZ> alignment;
  alignment.setParameters(parameters);
  alignment.setInputCloud(cloud);
  alignment.filter(*cloud);
  ASSERT_EQ(cloud->size(), expected.size());
  EXPECT_EQ(maxPointDistance(*cloud, expected), 0.f);
}
