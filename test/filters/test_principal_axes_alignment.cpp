#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/principal_axes_alignment.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/common/io.h>
#include <pcl/common/transforms.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using pcl_grasp::PrincipalAxesAlignment;

namespace
{
/** A 0.2 x 0.1 x 0.05 m box with a spout out of its +X end and a chimney on top: three distinct
 * spreads, and tails (positive third moments) along +X and +Z, so that the principal frame is
 * unique. A knob on top of the box would not do: it fills the upper of the two z modes (top and
 * bottom faces) and skews z negatively. */
Cloud::Ptr
makeSpoutedBox()
{
  pcl_grasp::TriangleMesh mesh = pcl_grasp::synthetic::makeBox(0.2f, 0.1f, 0.05f);
  pcl_grasp::TriangleMesh spout = pcl_grasp::synthetic::makeBox(0.06f, 0.03f, 0.02f);
  spout.transform(Eigen::Affine3f(Eigen::Translation3f(0.13f, 0.f, 0.015f)));
  pcl_grasp::TriangleMesh chimney = pcl_grasp::synthetic::makeBox(0.02f, 0.02f, 0.05f);
  chimney.transform(Eigen::Affine3f(Eigen::Translation3f(0.f, 0.f, 0.05f)));
  mesh.append(spout);
  mesh.append(chimney);
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<pcl_grasp::TriangleMesh>(mesh));
  sampler.setParameters({3000, 13});
  auto cloud = std::make_shared<Cloud>();
  sampler.sample(*cloud);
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

Cloud
align(const Cloud::ConstPtr& input, PrincipalAxesAlignment<pcl::PointXYZ>& alignment)
{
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

/** The canonical pose: the spouted box in its own principal frame. */
Cloud::Ptr
makeCanonicalCloud()
{
  PrincipalAxesAlignment<pcl::PointXYZ> alignment;
  return std::make_shared<Cloud>(align(makeSpoutedBox(), alignment));
}
}  // namespace

TEST(PrincipalAxesAlignment, OutputIsInThePrincipalFrameWithTheDocumentedSigns)
{
  const Cloud::Ptr canonical = makeCanonicalCloud();
  const double n = static_cast<double>(canonical->size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : *canonical)
    mean += p.getVector3fMap().cast<double>();
  mean /= n;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  Eigen::Vector3d third_moment = Eigen::Vector3d::Zero();
  for (const auto& p : *canonical) {
    const Eigen::Vector3d d = p.getVector3fMap().cast<double>() - mean;
    covariance += d * d.transpose() / n;
    third_moment += d.cwiseProduct(d).cwiseProduct(d) / n;
  }
  EXPECT_LT(mean.norm(), 1e-6);
  EXPECT_LT(std::abs(covariance(0, 1)), 1e-9);
  EXPECT_LT(std::abs(covariance(0, 2)), 1e-9);
  EXPECT_LT(std::abs(covariance(1, 2)), 1e-9);
  EXPECT_GT(covariance(0, 0), 1.5 * covariance(1, 1));
  EXPECT_GT(covariance(1, 1), 1.5 * covariance(2, 2));
  EXPECT_GT(third_moment.x(), 1e-7);
  EXPECT_GT(third_moment.z(), 1e-7);
}

TEST(PrincipalAxesAlignment, SpoutStaysOnPlusXAndChimneyOnPlusZ)
{
  // The generated box is nearly principal already (the spout and chimney tilt the axes a little),
  // with its tails on +X and +Z, where the sign convention keeps them: a near-identity rotation.
  PrincipalAxesAlignment<pcl::PointXYZ> alignment;
  align(makeSpoutedBox(), alignment);
  const Eigen::Matrix3f rotation = alignment.getTransform().linear();
  EXPECT_GT(rotation(0, 0), 0.99f);
  EXPECT_GT(rotation(1, 1), 0.99f);
  EXPECT_GT(rotation(2, 2), 0.99f);
}

TEST(PrincipalAxesAlignment, RecoversAKnownRandomRotation)
{
  const Cloud::Ptr canonical = makeCanonicalCloud();
  std::mt19937 engine(21);
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::Affine3f known = randomRigidTransform(engine);
    auto input = std::make_shared<Cloud>();
    pcl::transformPointCloud(*canonical, *input, known);
    PrincipalAxesAlignment<pcl::PointXYZ> alignment;
    const Cloud output = align(input, alignment);
    ASSERT_EQ(output.size(), canonical->size());
    EXPECT_LT(maxPointDistance(output, *canonical), 1e-4f) << "trial " << trial;
    EXPECT_TRUE((alignment.getTransform() * known).matrix().isIdentity(1e-4f)) << "trial " << trial;
  }
}

TEST(PrincipalAxesAlignment, TransformsMapBetweenInputAndOutput)
{
  const Cloud::Ptr cloud = makeSpoutedBox();
  PrincipalAxesAlignment<pcl::PointXYZ> alignment;
  const Cloud output = align(cloud, alignment);
  const Eigen::Affine3f forward = alignment.getTransform();
  const Eigen::Affine3f backward = alignment.getInverseTransform();
  EXPECT_NEAR(forward.linear().determinant(), 1.f, 1e-5f);
  for (std::size_t i = 0; i < output.size(); ++i) {
    ASSERT_LT((backward * output[i].getVector3fMap() - (*cloud)[i].getVector3fMap()).norm(), 1e-6f);
    ASSERT_LT((forward * (*cloud)[i].getVector3fMap() - output[i].getVector3fMap()).norm(), 1e-6f);
  }
}

TEST(PrincipalAxesAlignment, MirroredInputStillGetsAProperRotation)
{
  auto mirrored = makeSpoutedBox();
  for (auto& p : *mirrored)
    p.y = -p.y;
  PrincipalAxesAlignment<pcl::PointXYZ> alignment;
  align(mirrored, alignment);
  EXPECT_NEAR(alignment.getTransform().linear().determinant(), 1.f, 1e-5f);
}

TEST(PrincipalAxesAlignment, EigenvaluesAreTheOutputVariancesInDecreasingOrder)
{
  PrincipalAxesAlignment<pcl::PointXYZ> alignment;
  const Cloud output = align(makeSpoutedBox(), alignment);
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  for (const auto& p : output)
    sum_sq += p.getVector3fMap().cast<double>().cwiseAbs2();
  const Eigen::Vector3d variance = sum_sq / static_cast<double>(output.size());
  const Eigen::Vector3f eigenvalues = alignment.getEigenvalues();
  for (int axis = 0; axis < 3; ++axis)
    EXPECT_NEAR(eigenvalues[axis], variance[axis], 1e-8) << "axis " << axis;
  EXPECT_GT(eigenvalues[0], eigenvalues[1]);
  EXPECT_GT(eigenvalues[1], eigenvalues[2]);
}

TEST(PrincipalAxesAlignment, OnlyTheIndexedFinitePointsAreUsedAndOutput)
{
  const Cloud::Ptr box = makeSpoutedBox();
  auto input = std::make_shared<Cloud>(*box);
  (*input)[4].x = NAN;
  input->is_dense = false;
  auto indices = std::make_shared<pcl::Indices>();
  for (pcl::index_t i = 0; i < static_cast<pcl::index_t>(input->size()); i += 3)
    indices->push_back(i);
  indices->push_back(4);  // the NaN point, last
  auto subset = std::make_shared<Cloud>();
  pcl::Indices finite_indices(indices->begin(), indices->end() - 1);
  pcl::copyPointCloud(*input, finite_indices, *subset);

  PrincipalAxesAlignment<pcl::PointXYZ> on_subset;
  const Cloud expected = align(subset, on_subset);
  PrincipalAxesAlignment<pcl::PointXYZ> alignment(true);
  alignment.setIndices(indices);
  const Cloud output = align(input, alignment);
  ASSERT_EQ(output.size(), finite_indices.size());
  EXPECT_TRUE(output.is_dense);
  EXPECT_EQ(maxPointDistance(output, expected), 0.f);
  ASSERT_EQ(alignment.getRemovedIndices()->size(), 1u);
  EXPECT_EQ((*alignment.getRemovedIndices())[0], 4);
}

TEST(PrincipalAxesAlignment, EmptyMissingOrTooSmallInputIsAnInputError)
{
  PrincipalAxesAlignment<pcl::PointXYZ> alignment;
  Cloud output;
  EXPECT_THROW(alignment.filter(output), pcl_grasp::InputError);
  alignment.setInputCloud(std::make_shared<Cloud>());
  EXPECT_THROW(alignment.filter(output), pcl_grasp::InputError);
  auto two = std::make_shared<Cloud>();
  two->push_back(pcl::PointXYZ(0.f, 0.f, 0.f));
  two->push_back(pcl::PointXYZ(1.f, 2.f, 3.f));
  alignment.setInputCloud(two);
  try {
    alignment.filter(output);
    ADD_FAILURE() << "two points accepted";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("PrincipalAxesAlignment"), std::string::npos) << e.what();
  }
}
