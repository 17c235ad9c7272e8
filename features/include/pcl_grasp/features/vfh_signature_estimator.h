#pragma once

#include <pcl_grasp/features/signature_estimator.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Parameters of VfhSignatureEstimator. */
struct VfhSignatureParameters
{
  /** Normal search radius as a fraction of the bounding-box diagonal; in (0, 1]. 0.1: on a
   * 5000-point sample of a mug-sized solid about 60 neighbours (surface area about 2.4 d^2 for
   * diagonal d, so n * pi * 0.1^2 / 2.4 neighbours), still about 12 on a 1000-point partial
   * view, while a mug's handle (about a tenth of the diagonal thick) is not smoothed away.
   * The neighbour count grows with n, so the cost grows as n^2: downsample dense clouds. */
  double normal_radius_fraction = 0.1;
  /** Use the cloud's sensor_origin_ as the viewpoint when it is not (0, 0, 0). */
  bool use_sensor_origin = true;
  /** Otherwise the viewpoint is the bounding-box centre + default_view_distance * diagonal *
   * default_view_direction (normalised; non-zero): a camera 45 degrees above the table on the
   * +X side (the side UprightAlignment with normalize_yaw turns a mug's handle to), two
   * diagonals away. Relative to the object, so it scales with it. */
  Eigen::Vector3f default_view_direction = Eigen::Vector3f(1.f, 0.f, 1.f);
  double default_view_distance = 2.0;  ///< in bounding-box diagonals; > 0
  /** Fewest points (finite, with a normal) accepted; >= 3. */
  std::size_t min_points = 10;
};

/** PCL's Viewpoint Feature Histogram (pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal,
 * pcl::VFHSignature308>) with its normals estimated inside, as the signature "vfh": 308 values
 * vfh_000 ... vfh_307 (f1, f2, f3 angle histograms of 45 bins each about the centroid, the f4
 * distance histogram of 45 bins, and the 128-bin viewpoint histogram).
 *
 * Normals: pcl::NormalEstimation with a kd-tree radius search of radius
 * normal_radius_fraction * (diagonal of the axis-aligned bounding box), oriented toward the
 * viewpoint. The radius follows the object's size, so the cloud scaled by 1000 (mm versus m) gives
 * the same neighbourhoods and the same VFH. VFH runs with normalize_bins (each angle histogram
 * sums to 100 * (pairs used) / (n - 1), the viewpoint histogram to 100), PCL's default
 * normalize_distances off and size_component off, so the f4 bins are 0: PCL's un-normalised
 * distance bins (distance * 100) would depend on the units. The centroid is handed to VFH
 * (setCentroidToUse): PCL's own keeps a homogeneous w = 1 in the view direction, which makes the
 * viewpoint histogram depend on the units.
 *
 * Viewpoint (for the orientation of the normals and the viewpoint histogram): the cloud's
 * sensor_origin_ when it is not (0, 0, 0) and use_sensor_origin is set, else a point placed
 * relative to the bounding box (see Parameters). Not a fixed point such as the origin: in the
 * upright frame the origin lies on the base, in the plane of the base's normals, whose orientation
 * would then be decided by rounding noise. A sensor_origin_ must be in the cloud's frame (after
 * UprightAlignment, which leaves it unchanged, map it with getTransform()).
 *
 * Input: non-finite points are dropped, then points whose normal is undefined (fewer than 3
 * neighbours in the radius, e.g. isolated points, or a collinear neighbourhood) are dropped.
 * Throws InputError for fewer than min_points finite points or points with a normal (a collinear
 * cloud), or for a cloud of zero extent. */
class VfhSignatureEstimator : public SignatureEstimator
{
public:
  using Ptr = std::shared_ptr<VfhSignatureEstimator>;
  using ConstPtr = std::shared_ptr<const VfhSignatureEstimator>;

  using Parameters = VfhSignatureParameters;

  /** Throws ParameterError for parameters out of range. */
  explicit VfhSignatureEstimator(const Parameters& parameters = {});

  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

  std::string
  name() const override;

  std::vector<std::string>
  entryNames() const override;

  std::string
  configuration() const override;

  std::vector<float>
  compute(const Cloud& cloud) override;

  /** Points left out of the last compute() for an undefined normal. */
  std::size_t
  getDroppedPointCount() const
  {
    return dropped_points_;
  }

  static constexpr std::size_t kSize = 308;

private:
  std::string
  getClassName() const
  {
    return "VfhSignatureEstimator";
  }

  Parameters parameters_;
  std::size_t dropped_points_ = 0;
};

}  // namespace pcl_grasp
