#pragma once

// A tabletop frame built in code, as a depth camera sees it: a table top (a thin box whose upper
// face is z = 0 in the world) with generated objects standing on it, rendered by VirtualScanner
// into an organized cloud in the camera's optical frame (x right, y down, z forward), with the
// object each pixel sees (the ground truth the segmentation tests compare with).

#include <pcl_grasp/core/triangle_mesh.h>
#include <pcl_grasp/filters/virtual_scanner.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp_test
{
/** An object standing on the table: its mesh (base on z = 0), where its origin goes on the table
 * (world x, y) and its turn about the vertical. */
struct SceneObject
{
  pcl_grasp::TriangleMesh mesh;
  Eigen::Vector2f position = Eigen::Vector2f::Zero();
  float yaw_rad = 0.f;
  /** Lifted off the table by this much (a stacked or floating object), m. */
  float lift_m = 0.f;
};

struct SceneCamera
{
  /** 320 x 240, half a Kinect's resolution (fx = fy = 262.5): the tests stay fast. */
  pcl_grasp::VirtualScanner::CameraIntrinsics intrinsics{320, 240, 262.5f, 262.5f, 159.5f, 119.5f};
  Eigen::Vector3f eye = Eigen::Vector3f(0.f, -0.8f, 0.7f);
  Eigen::Vector3f target = Eigen::Vector3f(0.f, 0.f, 0.f);
  bool add_noise = false;
};

struct SyntheticScene
{
  /** Organized, camera frame, NaN where nothing is seen; sensor_origin_ zero (the camera). The
   * colour is grey for the table, one colour per object. */
  pcl::PointCloud<pcl::PointXYZRGBA>::Ptr cloud;
  /** Per pixel: -1 nothing, 0 the table, k + 1 object k. */
  std::vector<int> labels;
  /** The table's top face in the camera frame, normal up (towards the camera). */
  Eigen::Vector4f table_plane = Eigen::Vector4f::Zero();
  /** Maps world coordinates (table top z = 0, objects at their positions) to the camera frame. */
  Eigen::Isometry3f world_to_camera = Eigen::Isometry3f::Identity();
  /** The world up (+Z) in the camera frame. */
  Eigen::Vector3f up_in_camera = Eigen::Vector3f::Zero();
};

inline std::uint32_t
sceneColour(int label)
{
  static const std::uint32_t colours[] = {0x808080, 0xd04040, 0x40d040, 0x4040d0,
                                          0xd0d040, 0xd040d0, 0x40d0d0, 0xe09030};
  return colours[label < 0 ? 0 : label % 8] | 0xff000000u;
}

/** Renders the table (table_size_m along world x and y, centred on the origin) and the objects. */
inline SyntheticScene
makeSyntheticScene(const std::vector<SceneObject>& objects, const SceneCamera& camera = {},
                   const Eigen::Vector2f& table_size_m = Eigen::Vector2f(1.2f, 0.8f))
{
  const float table_thickness = 0.04f;
  pcl_grasp::TriangleMesh world =
      pcl_grasp::synthetic::makeBox(table_size_m.x(), table_size_m.y(), table_thickness);
  world.transform(Eigen::Affine3f(Eigen::Translation3f(0.f, 0.f, -table_thickness)));
  std::vector<std::size_t> first_triangle{0};
  for (const auto& object : objects) {
    first_triangle.push_back(world.triangles.size());
    pcl_grasp::TriangleMesh placed = object.mesh;
    placed.transform(Eigen::Translation3f(object.position.x(), object.position.y(), object.lift_m) *
                     Eigen::AngleAxisf(object.yaw_rad, Eigen::Vector3f::UnitZ()));
    world.append(placed);
  }
  first_triangle.push_back(world.triangles.size());

  pcl_grasp::VirtualScanner scanner;
  scanner.setInputMesh(std::make_shared<const pcl_grasp::TriangleMesh>(world));
  pcl_grasp::VirtualScanner::Parameters parameters;
  parameters.intrinsics = camera.intrinsics;
  parameters.eye = camera.eye;
  parameters.target = camera.target;
  parameters.up = Eigen::Vector3f::UnitZ();
  parameters.organized = true;
  parameters.add_noise = camera.add_noise;
  parameters.seed = 3;
  parameters.min_depth_m = 0.2f;
  scanner.setParameters(parameters);
  pcl::PointCloud<pcl::PointXYZ> view;
  scanner.scan(view);

  SyntheticScene scene;
  const Eigen::Affine3f camera_to_world = scanner.getCameraPose();
  scene.world_to_camera = Eigen::Isometry3f(camera_to_world.inverse().matrix());
  scene.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>(view.width, view.height);
  scene.cloud->is_dense = false;
  scene.labels.assign(view.size(), -1);
  const std::vector<int>& triangle_of = scanner.getTriangleImage();
  for (std::size_t i = 0; i < view.size(); ++i) {
    pcl::PointXYZRGBA& p = (*scene.cloud)[i];
    const Eigen::Vector3f q = view[i].getVector3fMap();
    if (!q.allFinite() || triangle_of[i] < 0) {
      p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
      p.rgba = 0;
      continue;
    }
    p.getVector3fMap() = scene.world_to_camera * q;
    int label = 0;
    for (std::size_t k = 1; k + 1 < first_triangle.size(); ++k)
      if (static_cast<std::size_t>(triangle_of[i]) >= first_triangle[k] &&
          static_cast<std::size_t>(triangle_of[i]) < first_triangle[k + 1])
        label = static_cast<int>(k);
    scene.labels[i] = label;
    p.rgba = sceneColour(label);
  }
  scene.up_in_camera = scene.world_to_camera.linear() * Eigen::Vector3f::UnitZ();
  scene.table_plane.head<3>() = scene.up_in_camera;
  scene.table_plane[3] = -scene.up_in_camera.dot(scene.world_to_camera * Eigen::Vector3f::Zero());
  return scene;
}

/** The pixels labelled label whose height above the table exceeds min_height_m (what the
 * extraction keeps of an object), ascending. */
inline std::vector<int>
labelledPixels(const SyntheticScene& scene, int label, float min_height_m = -1.f)
{
  std::vector<int> out;
  for (std::size_t i = 0; i < scene.labels.size(); ++i) {
    if (scene.labels[i] != label)
      continue;
    const Eigen::Vector3f p = (*scene.cloud)[i].getVector3fMap();
    if (scene.table_plane.head<3>().dot(p) + scene.table_plane[3] > min_height_m)
      out.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace pcl_grasp_test
