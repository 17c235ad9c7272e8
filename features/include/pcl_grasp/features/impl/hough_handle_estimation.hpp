#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/hough_handle_estimation.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace pcl_grasp
{
namespace detail
{
inline void
checkHoughParameter(const std::string& class_name, const char* field, double value, bool valid,
                    const char* range)
{
  if (valid)
    return;
  std::ostringstream message;
  message << class_name << ": parameter " << field << " must be in " << range << ", got " << value;
  throw ParameterError(message.str());
}

/** The `quantile` quantile of the distances from each 2D point to its nearest distinct
 * neighbour; 0 if there are none. */
inline double
nearestNeighbourDistanceQuantile(const std::vector<Eigen::Vector2d>& points, double quantile)
{
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  // Centred and scaled to about unit size, so that float precision is the same in mm and m.
  Eigen::Vector2d lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double scale = std::max((hi - lo).maxCoeff(), std::numeric_limits<double>::min());
  for (const auto& p : points)
    cloud->push_back(pcl::PointXYZ(static_cast<float>((p.x() - lo.x()) / scale),
                                   static_cast<float>((p.y() - lo.y()) / scale), 0.f));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  const int k = std::min<int>(4, static_cast<int>(cloud->size()));
  pcl::Indices neighbours(k);
  std::vector<float> squared(k);
  std::vector<double> distances;
  distances.reserve(cloud->size());
  for (const auto& p : *cloud) {
    const int found = tree.nearestKSearch(p, k, neighbours, squared);
    for (int j = 0; j < found; ++j)
      if (squared[j] > 0.f) {
        distances.push_back(std::sqrt(static_cast<double>(squared[j])) * scale);
        break;
      }
  }
  if (distances.empty())
    return 0.0;
  const auto at = distances.begin() +
                  static_cast<std::ptrdiff_t>(quantile * static_cast<double>(distances.size() - 1));
  std::nth_element(distances.begin(), at, distances.end());
  return *at;
}

/** Fills the background components of a binary image that do not touch its border and cover less
 * than max_area pixels. */
inline void
fillSmallHoles(cv::Mat& image, double max_area)
{
  cv::Mat background = 255 - image;
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(background, labels, stats, centroids, 4);
  std::vector<char> fill(count, 0);
  for (int label = 1; label < count; ++label) {
    const int left = stats.at<int>(label, cv::CC_STAT_LEFT);
    const int top = stats.at<int>(label, cv::CC_STAT_TOP);
    const int width = stats.at<int>(label, cv::CC_STAT_WIDTH);
    const int height = stats.at<int>(label, cv::CC_STAT_HEIGHT);
    const bool touches_border =
        left == 0 || top == 0 || left + width == image.cols || top + height == image.rows;
    fill[label] = !touches_border && stats.at<int>(label, cv::CC_STAT_AREA) < max_area;
  }
  for (int row = 0; row < image.rows; ++row)
    for (int col = 0; col < image.cols; ++col)
      if (fill[labels.at<int>(row, col)])
        image.at<unsigned char>(row, col) = 255;
}
}  // namespace detail

template <typename PointInT>
void
HoughHandleEstimation<PointInT>::setParameters(const Parameters& parameters)
{
  const std::string name = this->getClassName();
  const Parameters& p = parameters;
  detail::checkHoughParameter(name, "raster_resolution", p.raster_resolution,
                              p.raster_resolution >= 16 && p.raster_resolution <= 4096,
                              "[16, 4096]");
  detail::checkHoughParameter(name, "closing_spacing_factor", p.closing_spacing_factor,
                              p.closing_spacing_factor >= 0.0 && p.closing_spacing_factor <= 10.0,
                              "[0, 10]");
  detail::checkHoughParameter(name, "hole_fill_fraction", p.hole_fill_fraction,
                              p.hole_fill_fraction >= 0.0 && p.hole_fill_fraction <= 1.0,
                              "[0, 1]");
  detail::checkHoughParameter(name, "hough_rho_resolution_px", p.hough_rho_resolution_px,
                              p.hough_rho_resolution_px > 0.0 && p.hough_rho_resolution_px <= 10.0,
                              "(0, 10]");
  detail::checkHoughParameter(
      name, "hough_theta_resolution_rad", p.hough_theta_resolution_rad,
      p.hough_theta_resolution_rad > 0.0 && p.hough_theta_resolution_rad <= 0.2, "(0, 0.2]");
  detail::checkHoughParameter(
      name, "hough_threshold_fraction", p.hough_threshold_fraction,
      p.hough_threshold_fraction > 0.0 && p.hough_threshold_fraction <= 1.0, "(0, 1]");
  detail::checkHoughParameter(
      name, "hough_min_votes_fraction", p.hough_min_votes_fraction,
      p.hough_min_votes_fraction > 0.0 && p.hough_min_votes_fraction <= 1.0, "(0, 1]");
  detail::checkHoughParameter(name, "max_line_tilt_rad", p.max_line_tilt_rad,
                              p.max_line_tilt_rad > 0.0 && p.max_line_tilt_rad < M_PI / 2,
                              "(0, pi/2)");
  detail::checkHoughParameter(name, "line_cluster_fraction", p.line_cluster_fraction,
                              p.line_cluster_fraction >= 0.0 && p.line_cluster_fraction <= 0.5,
                              "[0, 0.5]");
  detail::checkHoughParameter(name, "min_relative_votes", p.min_relative_votes,
                              p.min_relative_votes >= 0.0 && p.min_relative_votes <= 1.0,
                              "[0, 1]");
  detail::checkHoughParameter(name, "max_outside_fraction", p.max_outside_fraction,
                              p.max_outside_fraction > 0.0 && p.max_outside_fraction <= 1.0,
                              "(0, 1]");
  detail::checkHoughParameter(
      name, "boundary_margin_fraction", p.boundary_margin_fraction,
      p.boundary_margin_fraction >= 0.0 && p.boundary_margin_fraction <= 0.5, "[0, 0.5]");
  detail::checkHoughParameter(
      name, "asymmetry_ratio_threshold", p.asymmetry_ratio_threshold,
      p.asymmetry_ratio_threshold >= 0.0 && p.asymmetry_ratio_threshold < 1.0, "[0, 1)");
  detail::checkHoughParameter(name, "c", p.c, std::isfinite(p.c) && p.c > 0.0,
                              "(0, inf) and finite");
  parameters_ = parameters;
}

template <typename PointInT>
typename HoughHandleEstimation<PointInT>::Projection
HoughHandleEstimation<PointInT>::analyseProjection(const std::vector<Eigen::Vector3d>& points,
                                                   int axis, std::vector<char>& outside) const
{
  Projection result;
  outside.assign(points.size(), 0);
  std::vector<Eigen::Vector2d> uv(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    uv[i] = Eigen::Vector2d(points[i][axis], points[i].z());
  const Eigen::Vector2d com(centroid_[axis], centroid_.z());
  Eigen::Vector2d lo = uv.front(), hi = uv.front();
  for (const auto& p : uv) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d extent = hi - lo;
  const double longer = extent.maxCoeff();
  if (!(longer > 0.0))
    return result;

  // 1. Raster with a closing sized to the sampling density.
  const int resolution = parameters_.raster_resolution;
  const double s = longer / (resolution - 1);
  // A high quantile: the points of walls seen edge-on stack up on the silhouette's outline, and
  // the median spacing would be theirs, not that of the sparse faces inside it.
  const double spacing = detail::nearestNeighbourDistanceQuantile(uv, 0.9);
  const int closing_radius = std::min(
      resolution / 16,
      static_cast<int>(std::ceil(parameters_.closing_spacing_factor * spacing / s - 1e-9)));
  const int pad = std::max(closing_radius, 0) + 2;
  const int cols = static_cast<int>(std::lround(extent.x() / s)) + 1 + 2 * pad;
  const int rows = static_cast<int>(std::lround(extent.y() / s)) + 1 + 2 * pad;
  cv::Mat image = cv::Mat::zeros(rows, cols, CV_8UC1);
  for (const auto& p : uv) {
    const int col = static_cast<int>(std::lround((p.x() - lo.x()) / s)) + pad;
    const int row = static_cast<int>(std::lround((p.y() - lo.y()) / s)) + pad;
    image.at<unsigned char>(row, col) = 255;
  }
  if (closing_radius > 0) {
    const cv::Mat disc = cv::getStructuringElement(
        cv::MORPH_ELLIPSE, cv::Size(2 * closing_radius + 1, 2 * closing_radius + 1));
    cv::morphologyEx(image, image, cv::MORPH_CLOSE, disc);
  }
  detail::fillSmallHoles(image, parameters_.hole_fill_fraction * cv::countNonZero(image));

  // 2. Inner boundary of the silhouette, and its Hough lines.
  cv::Mat eroded, edges;
  cv::erode(image, eroded, cv::getStructuringElement(cv::MORPH_CROSS, cv::Size(3, 3)));
  cv::subtract(image, eroded, edges);
  const double height_px = extent.y() / s + 1.0;
  const int threshold = std::max(
      1, static_cast<int>(std::ceil(std::max(parameters_.hough_threshold_fraction * height_px,
                                             parameters_.hough_min_votes_fraction * resolution))));
  std::vector<cv::Vec3f> hough;
  cv::HoughLines(edges, hough, parameters_.hough_rho_resolution_px,
                 parameters_.hough_theta_resolution_rad, threshold);

  // 3. Near-vertical lines about the centre of mass, strongest of each cluster.
  const auto uAt = [&com](const BoundaryLine& line, double v) {
    return com.x() + (line.distance - (v - com.y()) * std::sin(line.angle_rad)) /
                         std::cos(line.angle_rad);
  };
  const double cluster_distance =
      std::max(parameters_.line_cluster_fraction * extent.x(), 2.5 * s);
  std::array<std::vector<BoundaryLine>, 2> candidates;
  for (const auto& h : hough) {
    const double rho = h[0], phi = h[1];
    const double tilt = std::min(phi, M_PI - phi);
    if (tilt > parameters_.max_line_tilt_rad)
      continue;
    const double c = std::cos(phi), sn = std::sin(phi);
    double distance = s * (rho - pad * (c + sn)) - (com.x() - lo.x()) * c - (com.y() - lo.y()) * sn;
    double angle = phi;
    if (distance < 0.0) {
      distance = -distance;
      angle += M_PI;
    }
    angle = std::atan2(std::sin(angle), std::cos(angle));
    BoundaryLine line;
    line.found = true;
    line.distance = distance;
    line.angle_rad = angle;
    line.votes = static_cast<int>(std::lround(h[2]));
    auto& side = candidates[std::cos(angle) > 0.0 ? 1 : 0];
    const bool duplicate = std::any_of(side.begin(), side.end(), [&](const BoundaryLine& other) {
      return std::abs(uAt(line, lo.y()) - uAt(other, lo.y())) <= cluster_distance &&
             std::abs(uAt(line, hi.y()) - uAt(other, hi.y())) <= cluster_distance;
    });
    if (!duplicate)
      side.push_back(line);
  }

  // 4. On each side the innermost strong line that keeps the body inside.
  const double margin = std::max(parameters_.boundary_margin_fraction * extent.x(), s);
  const auto beyond = [&](const BoundaryLine& line, const Eigen::Vector2d& p) {
    return (p.x() - com.x()) * std::cos(line.angle_rad) +
               (p.y() - com.y()) * std::sin(line.angle_rad) - line.distance >
           margin;
  };
  const auto countBeyond = [&](const BoundaryLine& line) {
    return static_cast<std::size_t>(
        std::count_if(uv.begin(), uv.end(), [&](const Eigen::Vector2d& p) { return beyond(line, p); }));
  };
  const double n = static_cast<double>(points.size());
  for (int side = 0; side < 2; ++side) {
    auto& lines = candidates[side];
    std::sort(lines.begin(), lines.end(), [](const BoundaryLine& a, const BoundaryLine& b) {
      return a.distance < b.distance;
    });
    std::vector<BoundaryLine> qualifying;
    std::size_t fewest = std::numeric_limits<std::size_t>::max();
    int strongest = 0;
    for (const auto& line : lines) {
      const std::size_t count = countBeyond(line);
      if (count / n <= parameters_.max_outside_fraction) {
        qualifying.push_back(line);
        strongest = std::max(strongest, line.votes);
      }
      else if (qualifying.empty() && count < fewest) {
        fewest = count;
        result.lines[side] = line;
      }
    }
    for (const auto& line : qualifying)
      if (line.votes >= parameters_.min_relative_votes * strongest) {
        result.lines[side] = line;
        break;
      }
  }

  // 5. Points outside, per side.
  std::array<std::size_t, 2> counts{0, 0};
  std::size_t either = 0;
  std::array<std::vector<char>, 2> flags{std::vector<char>(uv.size(), 0),
                                         std::vector<char>(uv.size(), 0)};
  for (std::size_t i = 0; i < uv.size(); ++i) {
    bool any = false;
    for (int side = 0; side < 2; ++side)
      if (result.lines[side].found && beyond(result.lines[side], uv[i])) {
        flags[side][i] = 1;
        ++counts[side];
        any = true;
      }
    either += any ? 1 : 0;
  }
  result.handle_side = counts[0] > counts[1] ? -1 : 1;
  outside = flags[result.handle_side > 0 ? 1 : 0];
  result.outside_ratio = either / n;
  result.asymmetric = result.outside_ratio > parameters_.asymmetry_ratio_threshold;
  return result;
}

template <typename PointInT>
Eigen::Vector3d
HoughHandleEstimation<PointInT>::inwardNormal(const Projection& projection, int axis)
{
  const BoundaryLine& line = projection.lines[projection.handle_side > 0 ? 1 : 0];
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  if (line.found) {
    normal[axis] = -std::cos(line.angle_rad);
    normal.z() = -std::sin(line.angle_rad);
  }
  else {
    normal[axis] = -projection.handle_side;
  }
  return normal;
}

template <typename PointInT>
void
HoughHandleEstimation<PointInT>::computeFeature(PointCloudOut& output)
{
  std::vector<Eigen::Vector3d> points;
  pcl::Indices indices;
  points.reserve(this->indices_->size());
  indices.reserve(this->indices_->size());
  for (const auto index : *this->indices_) {
    const PointInT& p = (*this->input_)[index];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      points.emplace_back(p.x, p.y, p.z);
      indices.push_back(index);
    }
  }
  if (points.size() < kMinPoints)
    throw InputError(this->getClassName() + ": needs at least " + std::to_string(kMinPoints) +
                     " finite points, got " + std::to_string(points.size()));

  centroid_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    centroid_ += p;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  centroid_ /= static_cast<double>(points.size());
  if (!((hi - lo).maxCoeff() > 0.0))
    throw InputError(this->getClassName() + ": all " + std::to_string(points.size()) +
                     " points are identical");

  std::array<std::vector<char>, 2> outside;
  projections_[kXZ] = analyseProjection(points, 0, outside[kXZ]);
  projections_[kYZ] = analyseProjection(points, 1, outside[kYZ]);

  handle_indices_.clear();
  approach_direction_ = -Eigen::Vector3d::UnitX();
  handle_centroid_ = centroid_;
  const bool xz = projections_[kXZ].asymmetric, yz = projections_[kYZ].asymmetric;
  if (xz || yz) {
    const int larger =
        projections_[kXZ].outside_ratio >= projections_[kYZ].outside_ratio ? kXZ : kYZ;
    const auto collect = [&](bool both) {
      for (std::size_t i = 0; i < points.size(); ++i) {
        const bool in = both ? (outside[kXZ][i] && outside[kYZ][i])
                             : static_cast<bool>(outside[xz && yz ? larger : (xz ? kXZ : kYZ)][i]);
        if (in)
          handle_indices_.push_back(indices[i]);
      }
    };
    collect(xz && yz);
    if (handle_indices_.empty())
      collect(false);
    std::sort(handle_indices_.begin(), handle_indices_.end());

    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    for (int k = 0; k < 2; ++k)
      if (projections_[k].asymmetric)
        direction += projections_[k].outside_ratio * inwardNormal(projections_[k], k);
    if (direction.norm() > 0.0)
      approach_direction_ = direction.normalized();

    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    for (const auto index : handle_indices_) {
      const PointInT& p = (*this->input_)[index];
      sum += Eigen::Vector3d(p.x, p.y, p.z);
      ++count;
    }
    if (count > 0)
      handle_centroid_ = sum / static_cast<double>(count);
  }

  const double ratio =
      std::max(projections_[kXZ].outside_ratio, projections_[kYZ].outside_ratio);
  this->makeSinglePoint(output);
  output[0].histogram[0] =
      static_cast<float>(std::min(1.0, std::max(0.0, 1.0 - std::exp(-parameters_.c * ratio))));
}

}  // namespace pcl_grasp
