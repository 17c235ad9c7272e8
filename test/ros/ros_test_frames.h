#pragma once
// The frames the ROS tests and the latency tool publish: a synthetic tabletop (generated objects
// on a table, scanned by VirtualScanner into an organized cloud in the camera's optical frame, as
// a depth camera's driver publishes it), and one object cut out of it (a pre-segmented cloud).

#include "synthetic_scene.h"

#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <vector>

namespace pcl_grasp_ros_test
{
/** Half a Kinect (320 x 240) unless full; shift_m moves every object along the table's x (a
 * different frame for each value). */
inline pcl_grasp_test::SyntheticScene
tabletopScene(bool full_resolution = false, float shift_m = 0.f)
{
  pcl_grasp::synthetic::BottleParameters bottle;
  bottle.segments = 48;
  pcl_grasp::synthetic::MugParameters mug;
  mug.segments = 48;
  pcl_grasp::synthetic::BowlParameters bowl;
  bowl.segments = 48;
  pcl_grasp_test::SceneCamera camera;
  if (full_resolution)
    camera.intrinsics = pcl_grasp::VirtualScanner::CameraIntrinsics{};
  return pcl_grasp_test::makeSyntheticScene(
      {{pcl_grasp::synthetic::makeBottle(bottle), {-0.2f + shift_m, 0.05f}},
       {pcl_grasp::synthetic::makeMug(mug), {0.f + shift_m, -0.05f}, 0.7f},
       {pcl_grasp::synthetic::makeBowl(bowl), {0.22f + shift_m, 0.05f}}},
      camera);
}

/** The frame's x, y, z only (organized, NaN where nothing was seen). */
inline pcl::PointCloud<pcl::PointXYZ>::Ptr
xyzOf(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud)
{
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(cloud.width, cloud.height);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    out->at(i).getVector3fMap() = cloud[i].getVector3fMap();
  out->is_dense = cloud.is_dense;
  return out;
}

/** The frame's measured points with their colour, as an unorganized cloud. */
inline pcl::PointCloud<pcl::PointXYZRGB>::Ptr
unorganizedColouredOf(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud)
{
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  for (const auto& p : cloud) {
    if (!p.getVector3fMap().allFinite())
      continue;
    pcl::PointXYZRGB q;
    q.getVector3fMap() = p.getVector3fMap();
    q.r = p.r;
    q.g = p.g;
    q.b = p.b;
    out->push_back(q);
  }
  return out;
}

/** The points of object `label` (1-based, as SyntheticScene::labels) higher than 1 cm above the
 * table: what a segmenter upstream would hand over, unorganized, in the camera's frame. */
inline pcl::PointCloud<pcl::PointXYZ>::Ptr
objectOf(const pcl_grasp_test::SyntheticScene& scene, int label)
{
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const int i : pcl_grasp_test::labelledPixels(scene, label, 0.01f))
    out->push_back(pcl::PointXYZ((*scene.cloud)[i].x, (*scene.cloud)[i].y, (*scene.cloud)[i].z));
  return out;
}

}  // namespace pcl_grasp_ros_test
