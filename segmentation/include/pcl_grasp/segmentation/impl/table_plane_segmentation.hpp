#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/segmentation/table_plane_segmentation.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/common/centroid.h>
#include <pcl/features/integral_image_normal.h>
#include <pcl/filters/random_sample.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/search.h>
#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace pcl_grasp
{
namespace table_plane_detail
{
inline std::string
text(double value)
{
  std::ostringstream out;
  out << value;
  return out.str();
}

inline float
degToRad(float degrees)
{
  return degrees * static_cast<float>(M_PI / 180.0);
}

/** The plane with a unit normal, turned so that the sensor lies on its positive side; false for a
 * plane without a finite, non-zero normal. */
inline bool
orientTowards(Eigen::Vector4f& plane, const Eigen::Vector3f& sensor)
{
  const float norm = plane.head<3>().norm();
  if (!plane.allFinite() || !(norm > 0.f))
    return false;
  plane /= norm;
  if (plane.head<3>().dot(sensor) + plane[3] < 0.f)
    plane = -plane;
  return true;
}

/** The search pcl::Feature makes every estimator set up: the integral-image normals never search,
 * and the default for an organized cloud (pcl::search::OrganizedNeighbor) estimates a projection
 * matrix on every call, and complains on stderr about a cloud that is not a camera's. */
class UnusedSearch : public pcl::search::Search<pcl::PointXYZ>
{
public:
  UnusedSearch() : pcl::search::Search<pcl::PointXYZ>("UnusedSearch") {}
  int
  nearestKSearch(const pcl::PointXYZ&, int, pcl::Indices& indices,
                 std::vector<float>& distances) const override
  {
    indices.clear();
    distances.clear();
    return 0;
  }
  int
  radiusSearch(const pcl::PointXYZ&, double, pcl::Indices& indices, std::vector<float>& distances,
               unsigned int = 0) const override
  {
    indices.clear();
    distances.clear();
    return 0;
  }
};

/** Smallest organized image the integral-image normals are run on, pixels per side. */
constexpr unsigned kMinOrganizedSide = 8;
}  // namespace table_plane_detail

template <typename PointT>
void
TablePlaneSegmentation<PointT>::setParameters(const Parameters& parameters)
{
  using table_plane_detail::text;
  const std::string who = std::string(getClassName()) + ": ";
  const auto positive = [&](const char* field, float value) {
    if (!(std::isfinite(value) && value > 0.f))
      throw ParameterError(who + field + " (" + text(value) + ") must be finite and > 0");
  };
  if (parameters.expected_up &&
      (!parameters.expected_up->allFinite() || !(parameters.expected_up->norm() > 0.f)))
    throw ParameterError(who + "expected_up must be finite and non-zero");
  if (!(std::isfinite(parameters.max_tilt_deg) && parameters.max_tilt_deg > 0.f &&
        parameters.max_tilt_deg <= 90.f))
    throw ParameterError(who + "max_tilt_deg (" + text(parameters.max_tilt_deg) +
                         ") must lie in (0, 90]");
  positive("distance_threshold_m", parameters.distance_threshold_m);
  if (parameters.min_inliers < 3)
    throw ParameterError(who + "min_inliers must be >= 3");
  if (parameters.pixel_step < 1 || parameters.pixel_step > 16)
    throw ParameterError(who + "pixel_step (" + std::to_string(parameters.pixel_step) +
                         ") must lie in [1, 16]");
  positive("angular_threshold_deg", parameters.angular_threshold_deg);
  positive("max_depth_change_factor", parameters.max_depth_change_factor);
  if (!(std::isfinite(parameters.normal_smoothing_size) && parameters.normal_smoothing_size >= 1.f))
    throw ParameterError(who + "normal_smoothing_size (" +
                         text(parameters.normal_smoothing_size) + ") must be finite and >= 1");
  positive("connection_distance_m", parameters.connection_distance_m);
  if (!(std::isfinite(parameters.normal_tolerance_deg) && parameters.normal_tolerance_deg > 0.f &&
        parameters.normal_tolerance_deg <= 90.f))
    throw ParameterError(who + "normal_tolerance_deg (" + text(parameters.normal_tolerance_deg) +
                         ") must lie in (0, 90]");
  if (parameters.max_iterations < 1)
    throw ParameterError(who + "max_iterations must be >= 1");
  if (parameters.max_ransac_points < 100)
    throw ParameterError(who + "max_ransac_points must be >= 100");
  if (parameters.max_planes < 1)
    throw ParameterError(who + "max_planes must be >= 1");
  parameters_ = parameters;
  if (parameters_.expected_up)
    parameters_.expected_up->normalize();
}

template <typename PointT>
Eigen::Vector3f
TablePlaneSegmentation<PointT>::sensor() const
{
  const Eigen::Vector3f origin = input_->sensor_origin_.template head<3>();
  return origin.allFinite() ? origin : Eigen::Vector3f::Zero();
}

template <typename PointT>
Eigen::Matrix3f
TablePlaneSegmentation<PointT>::sensorRotation() const
{
  const Eigen::Quaternionf q = input_->sensor_orientation_;
  return q.coeffs().allFinite() && q.norm() > 0.f ? q.normalized().toRotationMatrix()
                                                 : Eigen::Matrix3f::Identity();
}

template <typename PointT>
bool
TablePlaneSegmentation<PointT>::qualifies(const Eigen::Vector4f& plane, std::string& why) const
{
  if (!parameters_.expected_up)
    return true;
  const float cosine = std::clamp(plane.head<3>().dot(*parameters_.expected_up), -1.f, 1.f);
  const float angle = std::acos(cosine) * static_cast<float>(180.0 / M_PI);
  if (angle <= parameters_.max_tilt_deg)
    return true;
  why = table_plane_detail::text(std::round(angle)) + " deg";
  return false;
}

template <typename PointT>
void
TablePlaneSegmentation<PointT>::segment(TablePlane& table)
{
  table = TablePlane{};
  if (!input_)
    throw InputError(std::string(getClassName()) + ": no input cloud");
  if (input_->isOrganized() && input_->width >= table_plane_detail::kMinOrganizedSide &&
      input_->height >= table_plane_detail::kMinOrganizedSide)
    segmentOrganized(table);
  else
    segmentUnorganized(table);
  if (table.found)
    computeHull(table);
}

template <typename PointT>
void
TablePlaneSegmentation<PointT>::segmentOrganized(TablePlane& table)
{
  using table_plane_detail::orientTowards;
  const Eigen::Vector3f sensor_position = sensor();
  const unsigned width = input_->width, height = input_->height;
  // A step that still leaves an image the normals can be estimated on.
  unsigned step = static_cast<unsigned>(parameters_.pixel_step);
  while (step > 1 && (width / step < table_plane_detail::kMinOrganizedSide ||
                      height / step < table_plane_detail::kMinOrganizedSide))
    --step;
  const unsigned small_width = width / step, small_height = height / step;
  auto small = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(small_width, small_height);
  small->is_dense = false;
  for (unsigned v = 0; v < small_height; ++v)
    for (unsigned u = 0; u < small_width; ++u) {
      const PointT& p = (*input_)[static_cast<std::size_t>(v) * step * width + u * step];
      (*small)[static_cast<std::size_t>(v) * small_width + u].getVector3fMap() =
          p.getVector3fMap();
    }

  // The normals and the regions are found in the camera's own frame: the integral images take z
  // for the depth. A cloud in another frame says where its camera is (sensor_origin_,
  // sensor_orientation_, as PCL's drivers set them).
  const Eigen::Matrix3f rotation = sensorRotation();
  const bool camera_frame = sensor_position.isZero(0.f) && rotation.isIdentity(0.f);
  pcl::PointCloud<pcl::PointXYZ>::Ptr in_camera = small;
  if (!camera_frame) {
    in_camera = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(*small);
    for (auto& p : *in_camera)
      p.getVector3fMap() = rotation.transpose() * (p.getVector3fMap() - sensor_position);
  }
  auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setNormalEstimationMethod(estimation.AVERAGE_3D_GRADIENT);
  estimation.setMaxDepthChangeFactor(parameters_.max_depth_change_factor);
  estimation.setNormalSmoothingSize(parameters_.normal_smoothing_size);
  estimation.setViewPoint(0.f, 0.f, 0.f);
  estimation.setSearchMethod(std::make_shared<table_plane_detail::UnusedSearch>());
  estimation.setInputCloud(in_camera);
  estimation.compute(*normals);

  const std::size_t cell_area = static_cast<std::size_t>(step) * step;
  pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label> planes;
  planes.setMinInliers(
      static_cast<unsigned>(std::max<std::size_t>(3, parameters_.min_inliers / cell_area)));
  planes.setAngularThreshold(table_plane_detail::degToRad(parameters_.angular_threshold_deg));
  planes.setDistanceThreshold(parameters_.distance_threshold_m);
  planes.setInputNormals(normals);
  planes.setInputCloud(in_camera);
  std::vector<pcl::ModelCoefficients> coefficients;
  std::vector<pcl::PointIndices> region_inliers;
  planes.segment(coefficients, region_inliers);
  table.candidates = coefficients.size();

  std::vector<Eigen::Vector4f> oriented(coefficients.size(), Eigen::Vector4f::Zero());
  std::vector<bool> valid(coefficients.size(), false);
  int best = -1;
  std::string tilted;
  for (std::size_t i = 0; i < coefficients.size(); ++i) {
    if (coefficients[i].values.size() != 4)
      continue;
    Eigen::Vector4f plane(coefficients[i].values[0], coefficients[i].values[1],
                          coefficients[i].values[2], coefficients[i].values[3]);
    if (!camera_frame) {
      // n . (R^T (p - o)) + d = (R n) . p - (R n) . o + d
      const Eigen::Vector3f n = rotation * plane.head<3>();
      plane = Eigen::Vector4f(n.x(), n.y(), n.z(), plane[3] - n.dot(sensor_position));
    }
    if (!orientTowards(plane, sensor_position))
      continue;
    oriented[i] = plane;
    valid[i] = true;
    std::string why;
    if (!qualifies(plane, why)) {
      tilted += (tilted.empty() ? "" : ", ") + why;
      continue;
    }
    if (best < 0 || region_inliers[i].indices.size() > region_inliers[best].indices.size())
      best = static_cast<int>(i);
  }
  if (best < 0) {
    table.problem =
        coefficients.empty()
            ? "no planar region of at least " + std::to_string(parameters_.min_inliers) +
                  " points (the frame holds no plane, or only one seen edge-on)"
            : std::to_string(coefficients.size()) + " planar regions, none within " +
                  table_plane_detail::text(parameters_.max_tilt_deg) +
                  " deg of the expected up (their normals at " + tilted + ")";
    return;
  }

  // The table: the pixels near the chosen plane connected to its region (objects cut a table into
  // several regions, and its far end, where the depth is noisier, into many small ones).
  const Eigen::Vector4f chosen = oriented[best];
  const float threshold = parameters_.distance_threshold_m;
  pcl::PointXYZ nan;
  nan.x = nan.y = nan.z = std::numeric_limits<float>::quiet_NaN();
  auto near_plane =
      std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(small_width, small_height, nan);
  near_plane->is_dense = false;
  // Near the plane and facing the same way: the foot of an object standing on the table is as
  // near, but its wall's normal is not the table's.
  const float normal_cosine =
      std::cos(table_plane_detail::degToRad(parameters_.normal_tolerance_deg));
  for (std::size_t k = 0; k < small->size(); ++k) {
    const Eigen::Vector3f p = (*small)[k].getVector3fMap();
    const Eigen::Vector3f n = rotation * (*normals)[k].getNormalVector3fMap();
    if (p.allFinite() && std::abs(chosen.head<3>().dot(p) + chosen[3]) <= threshold &&
        (!n.allFinite() || std::abs(n.dot(chosen.head<3>())) >= normal_cosine))
      (*near_plane)[k].getVector3fMap() = p;
  }
  auto comparator = std::make_shared<pcl::EuclideanClusterComparator<pcl::PointXYZ, pcl::Label>>();
  comparator->setInputCloud(near_plane);
  comparator->setDistanceThreshold(parameters_.connection_distance_m, false);
  pcl::OrganizedConnectedComponentSegmentation<pcl::PointXYZ, pcl::Label> components(comparator);
  components.setInputCloud(near_plane);
  pcl::PointCloud<pcl::Label> labels;
  std::vector<pcl::PointIndices> parts;
  components.segment(labels, parts);
  std::vector<std::uint8_t> keep_label(parts.size(), 0);
  for (const int k : region_inliers[best].indices)
    if (std::isfinite((*near_plane)[k].x) && labels[k].label < parts.size())
      keep_label[labels[k].label] = 1;
  std::vector<std::uint8_t> in_table(small->size(), 0);
  for (std::size_t label = 0; label < parts.size(); ++label)
    if (keep_label[label])
      for (const int k : parts[label].indices)
        in_table[k] = 1;
  // The hull's candidates: each row's outermost table pixels. An image row is a straight line on
  // the plane (a perspective view maps lines to lines, and keeps convexity on the side of the
  // horizon the table is seen on), so the hull of these is the hull of every table pixel.
  hull_candidates_.clear();
  for (unsigned v = 0; v < small_height; ++v) {
    int first = -1, last = -1;
    for (unsigned u = 0; u < small_width; ++u)
      if (in_table[static_cast<std::size_t>(v) * small_width + u]) {
        if (first < 0)
          first = static_cast<int>(u);
        last = static_cast<int>(u);
      }
    if (first >= 0) {
      hull_candidates_.push_back(
          (*small)[static_cast<std::size_t>(v) * small_width + first].getVector3fMap());
      if (last != first)
        hull_candidates_.push_back(
            (*small)[static_cast<std::size_t>(v) * small_width + last].getVector3fMap());
    }
  }

  // Every pixel whose cell is the table's and which lies near the plane (the last cell of a row
  // or column also holds the pixels beyond the subsampled image's edge).
  table.inliers.reserve(static_cast<std::size_t>(width) * height / 2);
  const Eigen::Vector3f normal = chosen.head<3>();
  for (unsigned v = 0; v < height; ++v) {
    const std::size_t small_row = static_cast<std::size_t>(std::min(v / step, small_height - 1)) *
                                  small_width;
    const std::size_t row = static_cast<std::size_t>(v) * width;
    for (unsigned cell = 0; cell < small_width; ++cell) {
      if (!in_table[small_row + cell])
        continue;
      const unsigned u_end = cell + 1 == small_width ? width : (cell + 1) * step;
      for (unsigned u = cell * step; u < u_end; ++u) {
        const Eigen::Vector3f p = (*input_)[row + u].getVector3fMap();
        // NaN fails the comparison.
        if (std::abs(normal.dot(p) + chosen[3]) <= threshold)
          table.inliers.push_back(static_cast<pcl::index_t>(row + u));
      }
    }
  }
  if (table.inliers.size() < parameters_.min_inliers) {
    table.problem = "the largest plane within the tilt limit has " +
                    std::to_string(table.inliers.size()) + " points, under min_inliers = " +
                    std::to_string(parameters_.min_inliers);
    table.inliers.clear();
    return;
  }
  table.coefficients = refit(table.inliers, chosen);
  table.found = true;
}

template <typename PointT>
void
TablePlaneSegmentation<PointT>::segmentUnorganized(TablePlane& table)
{
  using table_plane_detail::orientTowards;
  const Eigen::Vector3f sensor_position = sensor();
  auto finite = std::make_shared<pcl::Indices>();
  for (std::size_t i = 0; i < input_->size(); ++i)
    if ((*input_)[i].getVector3fMap().allFinite())
      finite->push_back(static_cast<pcl::index_t>(i));
  if (finite->size() < parameters_.min_inliers) {
    table.problem = "the cloud has " + std::to_string(finite->size()) +
                    " finite points, under min_inliers = " +
                    std::to_string(parameters_.min_inliers);
    return;
  }
  auto remaining = std::make_shared<pcl::Indices>();
  if (finite->size() > parameters_.max_ransac_points) {
    pcl::RandomSample<PointT> sample;
    sample.setInputCloud(input_);
    sample.setIndices(finite);
    sample.setSample(static_cast<unsigned>(parameters_.max_ransac_points));
    sample.setSeed(1);
    sample.filter(*remaining);
  }
  else
    *remaining = *finite;
  const double scale = static_cast<double>(finite->size()) / static_cast<double>(remaining->size());

  std::vector<Candidate> candidates;
  std::string tilted;
  int best = -1;
  for (int k = 0; k < parameters_.max_planes && remaining->size() >= 3; ++k) {
    pcl::SACSegmentation<PointT> sac;
    sac.setOptimizeCoefficients(true);
    sac.setMethodType(pcl::SAC_RANSAC);
    sac.setMaxIterations(parameters_.max_iterations);
    sac.setDistanceThreshold(parameters_.distance_threshold_m);
    if (parameters_.expected_up) {
      sac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
      sac.setAxis(*parameters_.expected_up);
      sac.setEpsAngle(table_plane_detail::degToRad(parameters_.max_tilt_deg));
    }
    else
      sac.setModelType(pcl::SACMODEL_PLANE);
    sac.setInputCloud(input_);
    sac.setIndices(remaining);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    sac.segment(inliers, coefficients);
    if (inliers.indices.size() < 3 || coefficients.values.size() != 4)
      break;
    Eigen::Vector4f plane(coefficients.values[0], coefficients.values[1],
                          coefficients.values[2], coefficients.values[3]);
    if (orientTowards(plane, sensor_position)) {
      const std::size_t support =
          static_cast<std::size_t>(std::llround(scale * inliers.indices.size()));
      std::string why;
      if (qualifies(plane, why)) {
        if (best < 0 || support > candidates[best].support)
          best = static_cast<int>(candidates.size());
      }
      else
        tilted += (tilted.empty() ? "" : ", ") + why;
      candidates.push_back({plane, support});
    }
    // The next plane among the points left.
    std::vector<std::uint8_t> taken(input_->size(), 0);
    for (const int i : inliers.indices)
      taken[i] = 1;
    auto rest = std::make_shared<pcl::Indices>();
    for (const int i : *remaining)
      if (!taken[i])
        rest->push_back(i);
    remaining = rest;
  }
  table.candidates = candidates.size();
  if (best < 0) {
    table.problem = candidates.empty()
                        ? std::string("RANSAC found no plane")
                        : std::to_string(candidates.size()) + " planes, none within " +
                              table_plane_detail::text(parameters_.max_tilt_deg) +
                              " deg of the expected up (their normals at " + tilted + ")";
    return;
  }
  const Eigen::Vector4f chosen = candidates[best].plane;
  for (const int i : *finite)
    if (std::abs(chosen.head<3>().dot((*input_)[i].getVector3fMap()) + chosen[3]) <=
        parameters_.distance_threshold_m)
      table.inliers.push_back(i);
  if (table.inliers.size() < parameters_.min_inliers) {
    table.problem = "the largest plane within the tilt limit has " +
                    std::to_string(table.inliers.size()) + " points, under min_inliers = " +
                    std::to_string(parameters_.min_inliers);
    table.inliers.clear();
    return;
  }
  table.coefficients = refit(table.inliers, chosen);
  table.found = true;
  // A subset bounds qhull's cost on a huge table.
  constexpr std::size_t kMaxHullPoints = 20000;
  const std::size_t stride = std::max<std::size_t>(1, table.inliers.size() / kMaxHullPoints);
  hull_candidates_.clear();
  for (std::size_t k = 0; k < table.inliers.size(); k += stride)
    hull_candidates_.push_back((*input_)[table.inliers[k]].getVector3fMap());
}

template <typename PointT>
Eigen::Vector4f
TablePlaneSegmentation<PointT>::refit(const pcl::Indices& indices,
                                      const Eigen::Vector4f& reference) const
{
  // One pass of sums in doubles about a point of the table (a table a metre away keeps its
  // digits); the covariance is then the sums' central moments.
  const auto fit = [this](const pcl::Indices& subset, const Eigen::Vector4f& turn_like) {
    const Eigen::Vector3d origin = (*input_)[subset.front()].getVector3fMap().template cast<double>();
    double sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
    for (const auto i : subset) {
      const Eigen::Vector3f& p = (*input_)[i].getVector3fMap();
      const double x = p.x() - origin.x(), y = p.y() - origin.y(), z = p.z() - origin.z();
      sx += x;
      sy += y;
      sz += z;
      sxx += x * x;
      sxy += x * y;
      sxz += x * z;
      syy += y * y;
      syz += y * z;
      szz += z * z;
    }
    const double n = static_cast<double>(subset.size());
    const Eigen::Vector3d mean(sx / n, sy / n, sz / n);
    Eigen::Matrix3d covariance;
    covariance << sxx - sx * mean.x(), sxy - sx * mean.y(), sxz - sx * mean.z(),  //
        sxy - sx * mean.y(), syy - sy * mean.y(), syz - sy * mean.z(),            //
        sxz - sx * mean.z(), syz - sy * mean.z(), szz - sz * mean.z();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    Eigen::Vector3d normal = solver.eigenvectors().col(0);
    if (!normal.allFinite())
      return turn_like;
    if (normal.dot(turn_like.head<3>().cast<double>()) < 0.0)
      normal = -normal;
    Eigen::Vector4f plane;
    plane.head<3>() = normal.cast<float>();
    plane[3] = static_cast<float>(-normal.dot(mean + origin));
    return plane;
  };
  const Eigen::Vector4f first = fit(indices, reference);
  // Again without the points farther than three robust standard deviations (1.4826 median
  // absolute distances): the feet of the objects standing on the table lie within the inlier
  // distance, and would tilt a least-squares plane towards them.
  std::vector<float> distances(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k)
    distances[k] =
        std::abs(first.head<3>().dot((*input_)[indices[k]].getVector3fMap()) + first[3]);
  // The median of at most 20000 of them (evenly spaced through the inliers) is as good.
  const std::size_t stride = std::max<std::size_t>(1, distances.size() / 20000);
  std::vector<float> sample;
  sample.reserve(distances.size() / stride + 1);
  for (std::size_t k = 0; k < distances.size(); k += stride)
    sample.push_back(distances[k]);
  std::nth_element(sample.begin(), sample.begin() + sample.size() / 2, sample.end());
  const float limit = std::max(3.f * 1.4826f * sample[sample.size() / 2], 1e-5f);
  pcl::Indices core;
  core.reserve(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k)
    if (distances[k] <= limit)
      core.push_back(indices[k]);
  return core.size() >= 3 ? fit(core, first) : first;
}

template <typename PointT>
void
TablePlaneSegmentation<PointT>::computeHull(TablePlane& table) const
{
  auto projected = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  projected->reserve(hull_candidates_.size());
  const Eigen::Vector3f normal = table.normal();
  for (const auto& p : hull_candidates_) {
    pcl::PointXYZ q;
    q.getVector3fMap() = p - table.height(p) * normal;
    projected->push_back(q);
  }
  pcl::ConvexHull<pcl::PointXYZ> hull;
  hull.setDimension(2);
  hull.setInputCloud(projected);
  pcl::PointCloud<pcl::PointXYZ> vertices;
  hull.reconstruct(vertices);
  for (const auto& v : vertices)
    table.hull.push_back(v.getVector3fMap());
  if (table.hull.size() < 3) {
    table.found = false;
    table.problem = "the table's points have no 2D hull (they lie on a line)";
    table.inliers.clear();
    table.hull.clear();
  }
}

}  // namespace pcl_grasp
