#pragma once

#include <pcl_grasp/segmentation/table_plane.h>
#include <pcl_grasp/segmentation/tabletop_object.h>

#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace pcl_grasp
{
/** TabletopObjectExtraction's parameters (one type for every point type). */
struct TabletopObjectExtractionParameters
{
  /** Lowest height above the table a point of an object may have, m, >= 0. 0.01: the table's
   * own points (its noise is a few millimetres) stay out. */
  float min_height_m = 0.01f;
  /** Highest, m, > min_height_m. */
  float max_height_m = 0.5f;
  /** Points closer than this are one object, m, > 0. 0.035: an open bowl's inside and outside
   * join across its rim; objects standing closer than this are reported as one. */
  float cluster_tolerance_m = 0.035f;
  /** Measure the distances along the table, between the points seen from above (their
   * footprints), rather than in space: the parts of one object at different heights join (an open
   * bowl's inside and the strip of its outside below the rim, which a camera above the table sees
   * apart by more than the tolerance), and so do objects stacked on each other, which touch
   * anyway. Objects side by side are as far apart either way. */
  bool measure_along_table = true;
  /** Organized: neighbouring pixels closer than this are one surface, m, in (0,
   * cluster_tolerance_m]. */
  float surface_tolerance_m = 0.01f;
  /** Organized: surfaces of fewer points are dropped before they are joined, >= 1. */
  std::size_t min_surface_points = 20;
  /** Fewest points of an object, >= 1. */
  std::size_t min_cluster_points = 500;
  /** Most points of an object, >= min_cluster_points. */
  std::size_t max_cluster_points = 1'000'000;
};

/** Cuts the objects standing on a table out of a cloud, with PCL's own algorithms: the points
 * above the table's hull within a height range (pcl::ExtractPolygonalPrismData), then clusters of
 * them.
 *
 * Points closer than cluster_tolerance_m (by default measured along the table: seen from above)
 * belong to one object (single linkage, as pcl::EuclideanClusterExtraction defines a cluster):
 * - organized clouds: pcl::OrganizedConnectedComponentSegmentation with a
 *   pcl::EuclideanClusterComparator joins neighbouring pixels closer than surface_tolerance_m into
 *   surfaces, then surfaces closer than cluster_tolerance_m are joined. The two steps give the
 *   same objects as one Euclidean clustering at cluster_tolerance_m (less the surfaces of fewer
 *   than min_surface_points, dropped as noise), at the cost of one pass over the image instead of
 *   a radius search per point: an open bowl's inside and outside, which a depth camera sees as two
 *   surfaces meeting only along a rim it barely catches, become one object;
 * - unorganized clouds: pcl::EuclideanClusterExtraction with a k-d tree.
 * Clusters of fewer than min_cluster_points or more than max_cluster_points are dropped; the
 * largest come first.
 *
 * \code
 * pcl_grasp::TabletopObjectExtraction<pcl::PointXYZRGBA> extraction;
 * extraction.setInputCloud(frame);
 * extraction.setTable(table);  // from TablePlaneSegmentation
 * std::vector<pcl_grasp::TabletopObject> objects;
 * extraction.segment(objects);
 * \endcode
 *
 * setIndices is not supported (the whole cloud is searched). Not thread-safe. */
template <typename PointT>
class TabletopObjectExtraction : public pcl::PCLBase<PointT>
{
public:
  using Ptr = std::shared_ptr<TabletopObjectExtraction<PointT>>;
  using ConstPtr = std::shared_ptr<const TabletopObjectExtraction<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using pcl::PCLBase<PointT>::input_;

  using Parameters = TabletopObjectExtractionParameters;

  TabletopObjectExtraction() = default;

  /** Throws ParameterError naming the field out of range. */
  void
  setParameters(const Parameters& parameters);
  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

  /** The table the objects stand on (TablePlaneSegmentation's result, in the input's frame).
   * Throws InputError for a table not found or with fewer than 3 hull vertices. */
  void
  setTable(const TablePlane& table);

  /** The objects, largest first. Throws InputError for no input cloud or no table. */
  void
  segment(std::vector<TabletopObject>& objects);

  /** The points the prism kept (above the table's hull within the height range) in the last
   * segment(), ascending. */
  const pcl::Indices&
  getAboveTableIndices() const
  {
    return above_;
  }

  static const char*
  getClassName()
  {
    return "TabletopObjectExtraction";
  }

private:
  /** The candidates (finite points within the height range over the hull's bounding rectangle),
   * then the prism. */
  void
  extractAboveTable();
  std::vector<pcl::Indices>
  clusterOrganized() const;
  std::vector<pcl::Indices>
  clusterUnorganized() const;
  /** The point as the clustering measures it: seen from above (on the table's plane), or as it
   * is. */
  std::function<Eigen::Vector3f(const Eigen::Vector3f&)>
  measuredPoint() const;
  TabletopObject
  describe(pcl::Indices indices) const;

  Parameters parameters_;
  TablePlane table_;
  bool has_table_ = false;
  pcl::Indices above_;
};

namespace tabletop_detail
{
/** Whether some point of a lies closer than distance to some point of b (a grid of cells of that
 * size over b; exact). */
bool
closerThan(const std::vector<Eigen::Vector3f>& a, const std::vector<Eigen::Vector3f>& b,
           float distance);
}  // namespace tabletop_detail

}  // namespace pcl_grasp
