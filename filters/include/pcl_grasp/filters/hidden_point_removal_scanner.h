#pragma once

#include <pcl_grasp/core/triangle_mesh.h>
#include <pcl_grasp/filters/kinect_depth_noise.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <memory>

namespace pcl_grasp
{
/** A depth-camera simulator unlike VirtualScanner: the single view of a mesh as hidden-point
 * removal of a dense surface sample, with Kinect-like noise.
 *
 * The mesh is sampled by area (MeshSampler, sample_points points), HiddenPointRemoval keeps the
 * points the camera sees, points whose depth (camera z) lies outside [min_depth_m, max_depth_m]
 * are dropped, and KinectDepthNoise perturbs the rest in the camera's optical frame. A model
 * trained only on VirtualScanner views fits its artefacts (pixel-grid sampling, exact occlusion
 * boundaries); views from this one have none of them, so training or testing on both measures how
 * much a model depends on one simulator.
 *
 * Output as VirtualScanner's: world frame, unorganised, sensor_origin_ = eye and
 * sensor_orientation_ = the camera-to-world rotation of the optical frame (x right, y down, z
 * forward), built from eye, target and up the same way (VirtualScanner::lookAtSpherical fills
 * them). Same mesh, parameters and seed always give the same cloud.
 *
 * \code
 * pcl_grasp::VirtualScanner::Parameters camera;
 * pcl_grasp::VirtualScanner::lookAtSpherical(camera, {0.f, 0.f, 0.1f}, 0.f, 0.5f, 1.0f);
 * pcl_grasp::HiddenPointRemovalScanner scanner;
 * pcl_grasp::HiddenPointRemovalScanner::Parameters p;
 * p.eye = camera.eye; p.target = camera.target; p.up = camera.up;
 * scanner.setInputMesh(mesh);
 * scanner.setParameters(p);
 * pcl::PointCloud<pcl::PointXYZ> view;
 * scanner.scan(view);
 * \endcode */
class HiddenPointRemovalScanner
{
public:
  using Ptr = std::shared_ptr<HiddenPointRemovalScanner>;
  using ConstPtr = std::shared_ptr<const HiddenPointRemovalScanner>;

  struct Parameters
  {
    Eigen::Vector3f eye = Eigen::Vector3f(0.f, -1.f, 0.5f);     ///< camera centre, world, metres
    Eigen::Vector3f target = Eigen::Vector3f(0.f, 0.f, 0.05f);  ///< on the optical axis; != eye
    Eigen::Vector3f up = Eigen::Vector3f::UnitZ();  ///< not parallel to target - eye
    float min_depth_m = 0.4f;  ///< nearest measurable depth (camera z), metres; >= 0
    float max_depth_m = 4.0f;  ///< farthest measurable depth, metres; > min_depth_m
    /** Points of the dense surface sample; in [4, MeshSampler::kMaxPoints]. 20k points put about
     * one point per 3 mm voxel on the visible side of a 30 cm plate. */
    std::size_t sample_points = 20000;
    double radius_factor = 100.0;  ///< HiddenPointRemovalParameters::radius_factor; > 1
    bool add_noise = true;         ///< apply noise (below)
    KinectDepthNoise::Parameters noise;
    std::uint32_t seed = 0;  ///< seeds the sample and the noise
  };

  void setInputMesh(const TriangleMesh::ConstPtr& mesh) { mesh_ = mesh; }
  const TriangleMesh::ConstPtr& getInputMesh() const { return mesh_; }
  void setParameters(const Parameters& parameters) { parameters_ = parameters; }
  const Parameters& getParameters() const { return parameters_; }

  /** Renders the mesh. Throws InputError for a missing or empty mesh or a camera inside the
   * object's convex hull; ParameterError naming the field for a bad parameter. A view that sees
   * nothing in range gives an empty cloud. */
  void scan(pcl::PointCloud<pcl::PointXYZ>& output);

  /** Camera-to-world transform (optical frame) of the current parameters; ParameterError for an
   * undefined pose. */
  Eigen::Affine3d getCameraPose() const;

  static const char* getClassName() { return "HiddenPointRemovalScanner"; }

private:
  void validateParameters() const;

  TriangleMesh::ConstPtr mesh_;
  Parameters parameters_;
};

}  // namespace pcl_grasp
