#pragma once

#include <pcl_grasp/segmentation/table_plane.h>

#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** TablePlaneSegmentation's parameters (one type for every point type, so that a configuration
 * holds them). */
struct TablePlaneSegmentationParameters
{
  /** The up direction in the cloud's frame, if known (a camera-frame Kinect or RealSense
   * cloud: (0, -1, 0), +Y being down). nullopt: any plane facing the sensor qualifies. */
  std::optional<Eigen::Vector3f> expected_up;
  /** With expected_up: the largest angle between a table's normal and it, degrees, in (0, 90].
   * 45: a camera looking down at a table at up to 45 degrees from level. */
  float max_tilt_deg = 45.f;
  /** Inlier distance, m, > 0 (region growing, RANSAC and the final inliers). 0.02: a Kinect's
   * depth noise and quantisation at 2 m, the far end of a table seen from 1 m. */
  float distance_threshold_m = 0.02f;
  /** Fewest full-resolution inliers for a table, >= 3. */
  std::size_t min_inliers = 5000;
  /** Organized: keep every pixel_step-th row and column for the normals and regions, in [1, 16].
   * 4: a 640 x 480 frame becomes 160 x 120 (the regions cost under 2 ms; the refit uses every
   * pixel). */
  int pixel_step = 4;
  /** Organized: largest angle between neighbouring normals within a region, degrees, > 0. */
  float angular_threshold_deg = 3.f;
  /** Organized: pcl::IntegralImageNormalEstimation's max depth change factor, > 0. */
  float max_depth_change_factor = 0.02f;
  /** Organized: its normal smoothing size, in subsampled pixels, >= 1. */
  float normal_smoothing_size = 5.f;
  /** Organized: neighbouring subsampled pixels near the plane closer than this are connected,
   * m, > 0. 0.05: at 4-pixel steps a Kinect's pixels are 7 mm apart at 1 m, 14 mm at 2 m, and
   * small gaps (a thin object's foot) do not cut the table. */
  float connection_distance_m = 0.05f;
  /** Organized: a subsampled pixel is the table's only if its normal (where it has one) lies
   * within this of the plane's, degrees, in (0, 90]. 20: the table's noisy far end passes, an
   * object's wall standing on it does not. */
  float normal_tolerance_deg = 20.f;
  /** Unorganized: RANSAC iterations per plane, >= 1. */
  int max_iterations = 200;
  /** Unorganized: most points RANSAC sees (a random subset beyond), >= 100. */
  std::size_t max_ransac_points = 100000;
  /** Unorganized: planes extracted in turn (the best qualifying one wins), >= 1. */
  int max_planes = 3;
};

/** Finds the plane objects stand on: the largest plane that faces the sensor and, given an
 * expected up, lies within max_tilt_deg of horizontal. Built on PCL's own algorithms:
 *
 * - organized clouds (a depth camera's frame): the image is subsampled every pixel_step rows and
 *   columns, its normals estimated from integral images (pcl::IntegralImageNormalEstimation,
 *   AVERAGE_3D_GRADIENT, in the camera's frame: a cloud in another frame gives the camera's pose
 *   in sensor_origin_ and sensor_orientation_, as PCL's drivers and VirtualScanner do), its
 *   planar regions grown by pcl::OrganizedMultiPlaneSegmentation; the
 *   table is then every subsampled pixel within distance_threshold_m of the chosen region's plane
 *   (and facing its way, within normal_tolerance_deg) and connected to the region in the image (pcl::OrganizedConnectedComponentSegmentation with
 *   a pcl::EuclideanClusterComparator of connection_distance_m): objects cut a table into
 *   several regions, and the noisier depth of its far end into many small ones;
 * - unorganized clouds: pcl::SACSegmentation, RANSAC, SACMODEL_PERPENDICULAR_PLANE about the
 *   expected up when one is given (SACMODEL_PLANE otherwise), on at most max_ransac_points finite
 *   points drawn at random (pcl::RandomSample, fixed seed), up to max_planes planes in turn.
 *
 * The plane is then refitted by least squares to the inliers at full resolution (every finite
 * point within distance_threshold_m of it, and, for an organized cloud, in a cell of the
 * table's subsampled pixels), its normal turned towards the sensor (the cloud's sensor_origin_,
 * the camera at the origin of a camera-frame cloud), and its hull is the 2D convex hull
 * (pcl::ConvexHull) of the inliers projected onto it (organized: of each subsampled row's
 * outermost table pixels, whose hull it is).
 *
 * \code
 * pcl_grasp::TablePlaneSegmentation<pcl::PointXYZRGBA> table;
 * pcl_grasp::TablePlaneSegmentation<pcl::PointXYZRGBA>::Parameters p;
 * p.expected_up = Eigen::Vector3f(0, -1, 0);  // a Kinect's camera frame: +Y down
 * table.setParameters(p);
 * table.setInputCloud(frame);
 * pcl_grasp::TablePlane plane;
 * table.segment(plane);
 * if (!plane.found) std::cerr << plane.problem << "\n";
 * \endcode
 *
 * setIndices is not supported (the whole cloud is searched). Not thread-safe. */
template <typename PointT>
class TablePlaneSegmentation : public pcl::PCLBase<PointT>
{
public:
  using Ptr = std::shared_ptr<TablePlaneSegmentation<PointT>>;
  using ConstPtr = std::shared_ptr<const TablePlaneSegmentation<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using pcl::PCLBase<PointT>::input_;

  using Parameters = TablePlaneSegmentationParameters;

  TablePlaneSegmentation() = default;

  /** Throws ParameterError naming the field out of range. */
  void
  setParameters(const Parameters& parameters);
  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

  /** Finds the table. A cloud without one is not an error: table.found is false and
   * table.problem says why. Throws InputError for no input cloud. */
  void
  segment(TablePlane& table);

  static const char*
  getClassName()
  {
    return "TablePlaneSegmentation";
  }

private:
  struct Candidate
  {
    Eigen::Vector4f plane;  ///< unit normal towards the sensor
    std::size_t support = 0;
  };

  bool
  qualifies(const Eigen::Vector4f& plane, std::string& why) const;
  void
  segmentOrganized(TablePlane& table);
  void
  segmentUnorganized(TablePlane& table);
  /** Least-squares plane of the input's points at indices, turned like reference. */
  Eigen::Vector4f
  refit(const pcl::Indices& indices, const Eigen::Vector4f& reference) const;
  void
  computeHull(TablePlane& table) const;
  Eigen::Vector3f
  sensor() const;
  Eigen::Matrix3f
  sensorRotation() const;

  Parameters parameters_;
  /** Points whose hull is the table's (found by the segment step). */
  std::vector<Eigen::Vector3f> hull_candidates_;
};

}  // namespace pcl_grasp
