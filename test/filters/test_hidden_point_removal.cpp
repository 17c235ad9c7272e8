#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/hidden_point_removal.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

using pcl_grasp::HiddenPointRemoval;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

namespace
{
/** n points spread evenly over a sphere (Fibonacci lattice). */
Cloud::Ptr
fibonacciSphere(int n, float radius, const Eigen::Vector3f& centre = Eigen::Vector3f::Zero())
{
  Cloud::Ptr cloud(new Cloud);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (i + 0.5) * 2.0 / n;
    const double r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d unit(r * std::cos(golden * i), r * std::sin(golden * i), z);
    pcl::PointXYZ p;
    p.getVector3fMap() = centre + radius * unit.cast<float>();
    cloud->push_back(p);
  }
  return cloud;
}

/** A grid of k x k points on each face of the cube [-h, h]^3, inset by half a cell so that no
 * point lies on an edge; face_of[i] is 0..5 for +X, -X, +Y, -Y, +Z, -Z. */
Cloud::Ptr
cubeFaces(int k, float h, std::vector<int>& face_of)
{
  Cloud::Ptr cloud(new Cloud);
  face_of.clear();
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const float sign = face % 2 == 0 ? 1.f : -1.f;
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b) {
        const float s = -h + (a + 0.5f) * 2.f * h / k, t = -h + (b + 0.5f) * 2.f * h / k;
        Eigen::Vector3f p;
        p[axis] = sign * h;
        p[(axis + 1) % 3] = s;
        p[(axis + 2) % 3] = t;
        pcl::PointXYZ point;
        point.getVector3fMap() = p;
        cloud->push_back(point);
        face_of.push_back(face);
      }
  }
  return cloud;
}

pcl::Indices
visibleFrom(const Cloud::Ptr& cloud, const Eigen::Vector3f& viewpoint, double radius_factor = 100.0)
{
  HiddenPointRemoval<pcl::PointXYZ> hpr;
  hpr.setParameters({viewpoint, radius_factor});
  hpr.setInputCloud(cloud);
  pcl::Indices visible;
  hpr.filter(visible);
  return visible;
}

/** Whether the segment from the eye to target (stopping 1 mm short of it) crosses a triangle
 * (Moeller-Trumbore, any winding). */
bool
occluded(const pcl_grasp::TriangleMesh& mesh, const Eigen::Vector3d& eye,
         const Eigen::Vector3d& target)
{
  const Eigen::Vector3d ray = target - eye;
  const double length = ray.norm();
  const Eigen::Vector3d d = ray / length;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d e1 = mesh.vertices[t[1]].cast<double>() - a;
    const Eigen::Vector3d e2 = mesh.vertices[t[2]].cast<double>() - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-15)
      continue;
    const Eigen::Vector3d s = eye - a;
    const double u = s.dot(p) / det;
    if (u < 0.0 || u > 1.0)
      continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = d.dot(q) / det;
    if (v < 0.0 || u + v > 1.0)
      continue;
    const double hit = e2.dot(q) / det;
    if (hit > 0.0 && hit < length - 1e-3)
      return true;
  }
  return false;
}
}  // namespace

TEST(HiddenPointRemoval, SphereKeepsTheCapFacingTheCameraOnly)
{
  // From distance d the points that face a camera outside a sphere of radius r are those with
  // z > r^2 / d (the cap inside the tangent cone); here z > 0.01 m.
  const int n = 4000;
  const float r = 0.1f, d = 1.f;
  const auto sphere = fibonacciSphere(n, r);
  const auto visible = visibleFrom(sphere, Eigen::Vector3f(0.f, 0.f, d));
  std::vector<char> kept(sphere->size(), 0);
  for (const auto i : visible)
    kept[i] = 1;
  const float silhouette_z = r * r / d;
  // The hull of a discrete sample cannot hide what lies within one sample spacing beyond the
  // silhouette (about 5.6 mm here): those grazing points may be kept; none farther.
  const float spacing = std::sqrt(4.f * static_cast<float>(M_PI) * r * r / n);
  int facing = 0;
  for (std::size_t i = 0; i < sphere->size(); ++i) {
    const float z = (*sphere)[i].z;
    if (z > silhouette_z) {
      EXPECT_TRUE(kept[i]) << "visible point " << i << " at z = " << z << " removed";
      ++facing;
    }
    else if (z < silhouette_z - spacing)
      EXPECT_FALSE(kept[i]) << "hidden point " << i << " at z = " << z << " kept";
  }
  EXPECT_EQ(facing, 1800);  // (1 - 0.1) / 2 of the lattice's evenly spaced z
  EXPECT_LT(visible.size(), static_cast<std::size_t>(facing + 100));
}

TEST(HiddenPointRemoval, CubeKeepsTheThreeFacesThatFaceTheCamera)
{
  const int k = 12;
  const float h = 0.05f, cell = 2.f * h / k;
  std::vector<int> face_of;
  const auto cube = cubeFaces(k, h, face_of);
  // A camera in the +X +Y +Z octant sees faces +X, +Y, +Z (0, 2, 4) and nothing else.
  const auto visible = visibleFrom(cube, Eigen::Vector3f(0.6f, 0.45f, 0.3f));
  std::vector<char> kept(cube->size(), 0);
  for (const auto i : visible)
    kept[i] = 1;
  int hidden_kept = 0;
  for (std::size_t i = 0; i < cube->size(); ++i) {
    if (face_of[i] % 2 == 0) {
      EXPECT_TRUE(kept[i]) << "point " << i << " of facing face " << face_of[i] << " removed";
      continue;
    }
    // As on the sphere, only the row of a back face next to a silhouette edge (shared with a
    // facing face, at +h in another coordinate) may be kept.
    const int axis = face_of[i] / 2;
    const Eigen::Vector3f p = (*cube)[i].getVector3fMap();
    const bool next_to_silhouette = p[(axis + 1) % 3] > h - cell || p[(axis + 2) % 3] > h - cell;
    if (!next_to_silhouette)
      EXPECT_FALSE(kept[i]) << "point " << i << " of back face " << face_of[i] << " kept";
    hidden_kept += kept[i];
  }
  EXPECT_LT(hidden_kept, 3 * 2 * k);
}

TEST(HiddenPointRemoval, AgreesWithRayCastingOnAMug)
{
  const pcl_grasp::TriangleMesh mug = pcl_grasp::synthetic::makeMug();
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<const pcl_grasp::TriangleMesh>(mug));
  sampler.setParameters({6000, 3});
  Cloud::Ptr sample(new Cloud);
  sampler.sample(*sample);
  const Eigen::Vector3f eye(0.45f, -0.55f, 0.4f);
  const auto visible = visibleFrom(sample, eye);
  std::vector<char> kept(sample->size(), 0);
  for (const auto i : visible)
    kept[i] = 1;
  std::size_t true_positive = 0, false_positive = 0, false_negative = 0;
  for (std::size_t i = 0; i < sample->size(); ++i) {
    const bool seen =
        !occluded(mug, eye.cast<double>(), (*sample)[i].getVector3fMap().cast<double>());
    true_positive += seen && kept[i];
    false_positive += !seen && kept[i];
    false_negative += seen && !kept[i];
  }
  const double precision = double(true_positive) / (true_positive + false_positive);
  const double recall = double(true_positive) / (true_positive + false_negative);
  // At the default radius HPR almost never keeps a hidden point but drops part of the visible
  // inside of the cup (Katz et al.: concavities need a larger R); 99% and 75% measured.
  EXPECT_GT(precision, 0.97) << true_positive << " " << false_positive;
  EXPECT_GT(recall, 0.70) << true_positive << " " << false_negative;
}

TEST(HiddenPointRemoval, LargerRadiusTradesPrecisionForRecallOnAMug)
{
  const pcl_grasp::TriangleMesh mug = pcl_grasp::synthetic::makeMug();
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(std::make_shared<const pcl_grasp::TriangleMesh>(mug));
  sampler.setParameters({6000, 3});
  Cloud::Ptr sample(new Cloud);
  sampler.sample(*sample);
  const Eigen::Vector3f eye(0.45f, -0.55f, 0.4f);
  std::vector<char> seen(sample->size());
  for (std::size_t i = 0; i < sample->size(); ++i)
    seen[i] = !occluded(mug, eye.cast<double>(), (*sample)[i].getVector3fMap().cast<double>());
  std::size_t previous_kept = 0;
  for (const double factor : {10.0, 100.0, 500.0, 1e5}) {
    const auto visible = visibleFrom(sample, eye, factor);
    std::size_t true_positive = 0, n_seen = 0;
    for (const auto i : visible)
      true_positive += seen[i];
    for (const char s : seen)
      n_seen += s;
    EXPECT_GT(visible.size(), previous_kept) << "radius_factor " << factor;
    previous_kept = visible.size();
    if (factor == 500.0) {  // 89% recall at 87% precision measured
      EXPECT_GT(double(true_positive) / n_seen, 0.85);
      EXPECT_GT(double(true_positive) / visible.size(), 0.85);
    }
    if (factor == 1e5)  // about a sphere of radius 2R: nearly every point is extreme
      EXPECT_GT(visible.size(), sample->size() * 9 / 10);
  }
}

TEST(HiddenPointRemoval, NegativeGivesTheHiddenPointsAndRemovedIndicesTheOthers)
{
  const auto sphere = fibonacciSphere(500, 0.1f);
  const Eigen::Vector3f eye(0.f, 0.f, 1.f);
  const auto visible = visibleFrom(sphere, eye);
  HiddenPointRemoval<pcl::PointXYZ> hpr(true);
  hpr.setParameters({eye, 100.0});
  hpr.setInputCloud(sphere);
  hpr.setNegative(true);
  pcl::Indices hidden;
  hpr.filter(hidden);
  EXPECT_EQ(visible.size() + hidden.size(), sphere->size());
  EXPECT_EQ(*hpr.getRemovedIndices(), visible);
  Cloud hidden_cloud;
  hpr.filter(hidden_cloud);
  ASSERT_EQ(hidden_cloud.size(), hidden.size());
  EXPECT_EQ(hidden_cloud[0].z, (*sphere)[hidden[0]].z);
}

TEST(HiddenPointRemoval, UsesOnlyTheSelectedPointsInAscendingOrder)
{
  const auto sphere = fibonacciSphere(400, 0.1f);
  auto selection = std::make_shared<pcl::Indices>();
  for (int i = 399; i >= 0; i -= 2)
    selection->push_back(i);
  HiddenPointRemoval<pcl::PointXYZ> hpr;
  hpr.setParameters({Eigen::Vector3f(0.f, 0.f, 1.f), 100.0});
  hpr.setInputCloud(sphere);
  hpr.setIndices(selection);
  pcl::Indices visible;
  hpr.filter(visible);
  ASSERT_FALSE(visible.empty());
  for (std::size_t k = 0; k < visible.size(); ++k) {
    EXPECT_EQ(visible[k] % 2, 1);
    if (k > 0)
      EXPECT_LT(visible[k - 1], visible[k]);
  }
}

TEST(HiddenPointRemoval, SameInputGivesTheSameIndices)
{
  const auto sphere = fibonacciSphere(1000, 0.1f);
  const Eigen::Vector3f eye(0.3f, -0.2f, 0.8f);
  EXPECT_EQ(visibleFrom(sphere, eye), visibleFrom(sphere, eye));
}

TEST(HiddenPointRemoval, RejectsBadInput)
{
  HiddenPointRemoval<pcl::PointXYZ> hpr;
  pcl::Indices out;
  EXPECT_THROW(hpr.filter(out), pcl_grasp::InputError);  // no input

  hpr.setInputCloud(Cloud::Ptr(new Cloud));
  hpr.setParameters({Eigen::Vector3f(0.f, 0.f, 1.f), 100.0});
  EXPECT_THROW(hpr.filter(out), pcl_grasp::InputError);  // empty

  const auto three = fibonacciSphere(3, 0.1f);
  hpr.setInputCloud(three);
  EXPECT_THROW(hpr.filter(out), pcl_grasp::InputError);  // too few for a hull

  const auto sphere = fibonacciSphere(200, 0.1f);
  hpr.setInputCloud(sphere);
  hpr.setParameters({Eigen::Vector3f::Zero(), 100.0});
  EXPECT_THROW(hpr.filter(out), pcl_grasp::InputError);  // camera inside

  hpr.setParameters({(*sphere)[7].getVector3fMap(), 100.0});
  EXPECT_THROW(hpr.filter(out), pcl_grasp::InputError);  // camera at a point

  Cloud::Ptr with_nan(new Cloud(*sphere));
  (*with_nan)[5].x = std::numeric_limits<float>::quiet_NaN();
  hpr.setInputCloud(with_nan);
  hpr.setParameters({Eigen::Vector3f(0.f, 0.f, 1.f), 100.0});
  EXPECT_THROW(hpr.filter(out), pcl_grasp::InputError);

  Cloud::Ptr flat(new Cloud);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      flat->push_back(pcl::PointXYZ(0.01f * i, 0.01f * j, 0.f));
  hpr.setInputCloud(flat);
  hpr.setParameters({Eigen::Vector3f(0.5f, 0.5f, 0.f), 100.0});  // in the points' plane
  EXPECT_THROW(hpr.filter(out), pcl_grasp::InputError);

  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(hpr.setParameters({Eigen::Vector3f(nan, 0.f, 1.f), 100.0}),
               pcl_grasp::ParameterError);
  EXPECT_THROW(hpr.setParameters({Eigen::Vector3f(0.f, 0.f, 1.f), 1.0}),
               pcl_grasp::ParameterError);
  EXPECT_THROW(hpr.setParameters({Eigen::Vector3f(0.f, 0.f, 1.f), std::nan("")}),
               pcl_grasp::ParameterError);
}
