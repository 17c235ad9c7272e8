#pragma once

#include <pybind11/numpy.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>

namespace pcl_grasp_python
{
/** An (N, 3) array of x, y, z in float32 or float64, any strides (C or Fortran order, a slice
 * such as a[:, :3] of an (N, 4) array): where its values are, so that they can be read without
 * the GIL. Made with the GIL held by viewPoints; holds a reference to the array, so the memory
 * stays valid while the view lives (it must also be destroyed with the GIL held). */
struct PointsView
{
  pybind11::array array;
  const char* data = nullptr;
  pybind11::ssize_t rows = 0;
  pybind11::ssize_t row_stride = 0;     ///< bytes from one point to the next
  pybind11::ssize_t column_stride = 0;  ///< bytes from x to y and from y to z
  bool is_double = false;
};

/** The array (or anything numpy.asarray turns into one, such as a list of triples or Open3D's
 * Vector3dVector) as a PointsView; `what` names the argument in messages. Throws
 * pcl_grasp::InputError for a shape other than (N, 3), N = 0, a dtype other than float32 or
 * float64 (in native byte order); lets numpy's own error through for an object it cannot turn
 * into an array at all. GIL held. */
PointsView
viewPoints(const pybind11::handle& points, const char* what);

/** Copies the rows with three finite coordinates into cloud (resized; its memory is reused) as
 * an unorganised, dense cloud, and returns how many rows were dropped for a NaN or infinite
 * coordinate: what the library's loader does to a file's points. Throws pcl_grasp::InputError if
 * every row was dropped, or a finite coordinate lies beyond Pipeline::kMaxCoordinateM (naming
 * the row). Needs no GIL. */
std::size_t
copyFinitePoints(const PointsView& view, pcl::PointCloud<pcl::PointXYZ>& cloud, const char* what);

/** A whole camera frame given as an array: (H, W, 3) organized (a depth image's points, NaN where
 * the camera measured nothing) or (N, 3), float32 or float64, any strides. Like PointsView, made
 * with the GIL held and holding a reference to the array. */
struct FrameView
{
  pybind11::array array;
  const char* data = nullptr;
  pybind11::ssize_t height = 1;            ///< image rows (1 for an (N, 3) array)
  pybind11::ssize_t width = 0;             ///< image columns, or N
  pybind11::ssize_t image_row_stride = 0;  ///< bytes from one image row to the next
  pybind11::ssize_t point_stride = 0;      ///< bytes from one point to the next in a row
  pybind11::ssize_t column_stride = 0;     ///< bytes from x to y and from y to z
  bool is_double = false;
};

/** The array (or anything numpy.asarray turns into one) as a FrameView. Throws
 * pcl_grasp::InputError for a shape other than (H, W, 3) or (N, 3), no points, a dtype other
 * than float32 or float64 in native byte order. GIL held. */
FrameView
viewFrame(const pybind11::handle& points, const char* what);

/** Every point of the frame into cloud, in row-major order (so that the scene's indices are the
 * array's own: np.unravel_index(i, (H, W)) for an organized one), non-finite points kept as they
 * are, as PCL keeps a depth image: width x height when organized, else N x 1; is_dense false;
 * sensor_origin_ zero, sensor_orientation_ identity. Needs no GIL. */
void
copyFrame(const FrameView& view, pcl::PointCloud<pcl::PointXYZ>& cloud);

}  // namespace pcl_grasp_python
