#pragma once

#include <pcl_grasp/core/triangle_mesh.h>

#include <pcl/point_cloud.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_grasp
{
/** A pinhole depth camera that renders a triangle mesh and returns the visible surface as a cloud.
 *
 * Gives the single partial view a robot's camera sees. Each pixel centre casts a ray; the nearest
 * triangle it hits wins regardless of winding (meshes from the wild are often inconsistently
 * wound). A hit whose depth (camera z, as a Kinect reports it, not the range) lies outside
 * [min_depth_m, max_depth_m] gives no measurement, but still occludes what is behind it.
 * Geometry within 1 mm of the camera plane is ignored; a triangle that crosses that plane is
 * clipped for its pixel bounds only and otherwise ray-cast whole, so its visible part is exact.
 * Rendering is a CPU ray cast per pixel over each triangle's projected bounding box with a depth
 * buffer (about 25 ms for 640 x 480 pixels and 20k triangles filling a third of the image).
 *
 * The camera frame is the optical one (x right, y down, z forward). The output cloud is in the
 * world frame, with sensor_origin_ = eye and sensor_orientation_ = the camera-to-world rotation,
 * so that sensor_orientation_ * (0, 0, 1) is the viewing direction.
 *
 * Optional depth noise follows the Kinect axial model of Nguyen et al. (2012),
 * sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2 metres, applied along the pixel ray; optional grazing
 * dropout (max_incidence_deg) removes hits seen nearly edge-on and edge shadows (edge_shadow_px)
 * the far side of depth edges, as real depth cameras do. Same mesh,
 * parameters and seed always give the same cloud.
 *
 * \code
 * pcl_grasp::VirtualScanner scanner;
 * scanner.setInputMesh(mesh);
 * pcl_grasp::VirtualScanner::Parameters p;
 * pcl_grasp::VirtualScanner::lookAtSpherical(p, {0.f, 0.f, 0.1f}, 0.f, 0.5f, 1.0f);
 * scanner.setParameters(p);
 * pcl::PointCloud<pcl::PointXYZ> view;
 * scanner.scan(view);
 * \endcode */
class VirtualScanner
{
public:
  using Ptr = std::shared_ptr<VirtualScanner>;
  using ConstPtr = std::shared_ptr<const VirtualScanner>;

  /** Pinhole model, pixels. Pixel (u, v) has its centre at image coordinates (u, v). Defaults are
   * the Kinect v1 depth camera. */
  struct CameraIntrinsics
  {
    int width = 640;   ///< pixels, in [1, 8192]
    int height = 480;  ///< pixels, in [1, 8192]
    float fx = 525.f;  ///< focal length along x, pixels; > 0
    float fy = 525.f;  ///< focal length along y, pixels; > 0
    float cx = 319.5f; ///< principal point x, pixels
    float cy = 239.5f; ///< principal point y, pixels
  };

  struct Parameters
  {
    CameraIntrinsics intrinsics;
    /** Camera centre, world frame, metres. The default looks at a tabletop object from 1.1 m
     * away, 27 degrees above the table. */
    Eigen::Vector3f eye = Eigen::Vector3f(0.f, -1.f, 0.5f);
    /** Point the optical axis passes through, world frame, metres; != eye. */
    Eigen::Vector3f target = Eigen::Vector3f(0.f, 0.f, 0.05f);
    /** World direction that appears upward in the image; not parallel to target - eye. */
    Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
    float min_depth_m = 0.4f;  ///< nearest measurable depth (camera z), metres; >= 0
    float max_depth_m = 4.0f;  ///< farthest measurable depth, metres; > min_depth_m
    bool add_noise = false;    ///< add Kinect axial depth noise
    float noise_scale = 1.f;   ///< multiplies noiseSigma when add_noise; finite, >= 0
    /** A pixel whose ray meets its surface more than this many degrees from the surface normal
     * gives no measurement (a structured-light camera loses surfaces seen at a grazing angle: a
     * cylinder's flanks, a rim's top); in (0, 90], 90 keeps every hit. */
    float max_incidence_deg = 90.f;
    /** A pixel with a surface more than edge_jump_m nearer within edge_shadow_px pixels (a square
     * window) gives no measurement: a structured-light camera's correlation window loses the far
     * side of a depth edge (the inside wall behind a mug's rim, the table behind a handle). In
     * [0, 16]; 0 keeps them. */
    int edge_shadow_px = 0;
    float edge_jump_m = 0.02f;  ///< depth step that makes an edge, metres; > 0
    std::uint32_t seed = 0;    ///< seed of the noise engine (std::mt19937)
    /** true: a width x height cloud with NaN points for pixels without a measurement;
     * false: only the measured points, row-major pixel order, dense. */
    bool organized = false;
  };

  void setInputMesh(const TriangleMesh::ConstPtr& mesh) { mesh_ = mesh; }
  const TriangleMesh::ConstPtr& getInputMesh() const { return mesh_; }
  void setParameters(const Parameters& parameters) { parameters_ = parameters; }
  const Parameters& getParameters() const { return parameters_; }

  /** Sets eye, target and up of parameters for a camera distance_m from target, at azimuth_rad
   * about +Z (measured from +X) and elevation_rad above the horizontal plane through target,
   * looking at target. up is world +Z projected onto the image plane, so the view stays defined
   * straight from above or below. Throws ParameterError for a distance that is not > 0 or a
   * non-finite angle. */
  static void
  lookAtSpherical(Parameters& parameters, const Eigen::Vector3f& target, float azimuth_rad,
                  float elevation_rad, float distance_m);

  /** Renders the mesh. Throws InputError for a missing mesh, one without triangles or one whose
   * triangles index past its vertices; ParameterError (naming the field) for intrinsics out of
   * range, eye == target, up zero or parallel to the view direction, or min_depth_m >= max_depth_m.
   * A view that sees nothing gives an empty cloud (or an all-NaN organized one). */
  template <typename PointT>
  void scan(pcl::PointCloud<PointT>& output);

  /** Measured depth (camera z, metres, noise included) of the last scan, row-major, NaN where
   * there is no measurement. */
  const std::vector<float>& getDepthImage() const { return depth_image_; }
  /** Triangle seen at each pixel of the last scan, row-major, -1 where there is no measurement. */
  const std::vector<int>& getTriangleImage() const { return triangle_image_; }
  /** Pixels with a measurement in the last scan. */
  std::size_t getVisiblePixelCount() const { return visible_pixel_count_; }
  /** Camera-to-world transform (optical frame) of the current parameters. Throws ParameterError
   * like scan() for an undefined pose. */
  Eigen::Affine3f getCameraPose() const;

  /** Standard deviation of the depth noise at depth z_m, metres. */
  static float noiseSigma(float z_m) { return 0.0012f + 0.0019f * (z_m - 0.4f) * (z_m - 0.4f); }

  static const char* getClassName() { return "VirtualScanner"; }

private:
  void validateParameters() const;
  /** Validates, then fills depth_image_, triangle_image_ and the camera pose for scan(). */
  void renderAndMeasure();
  /** Nearest hit of each pixel ray, before range limits and noise. */
  void render();
  /** Pixels of the rendered depth image in the shadow of a nearer edge (edge_shadow_px); empty
   * when off. */
  std::vector<bool> edgeShadow() const;
  /** Drops depths out of range, grazing hits and edge shadows, adds noise, counts the visible
   * pixels. */
  void measure();

  TriangleMesh::ConstPtr mesh_;
  Parameters parameters_;
  std::vector<float> depth_image_;
  std::vector<int> triangle_image_;
  std::size_t visible_pixel_count_ = 0;
  // Pose of the last scan in double, so that rendering and back-projection agree to 1e-12 m.
  Eigen::Matrix3d camera_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d camera_origin_ = Eigen::Vector3d::Zero();
};

}  // namespace pcl_grasp
