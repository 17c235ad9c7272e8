#include "points_view.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/pipeline/pipeline.h>

#include <cmath>
#include <cstring>
#include <string>

namespace py = pybind11;

namespace pcl_grasp_python
{
namespace
{
using pcl_grasp::InputError;

std::string
shapeText(const py::array& array)
{
  std::string text = "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i)
    text += (i ? ", " : "") + std::to_string(array.shape(i));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

/** "float64", "int64", "<U7", ">f8": numpy's str of the dtype. */
std::string
dtypeName(const py::dtype& dtype)
{
  return dtype.attr("__str__")().cast<std::string>();
}

/** A value read with memcpy: numpy does not promise aligned elements (np.frombuffer at an odd
 * offset, a field of a packed structured array). */
template <typename T>
T
valueAt(const char* p)
{
  T value;
  std::memcpy(&value, p, sizeof(T));
  return value;
}

template <typename T>
std::size_t
copyRows(const PointsView& view, pcl::PointCloud<pcl::PointXYZ>& cloud, const char* what)
{
  constexpr T kMax = static_cast<T>(pcl_grasp::Pipeline<pcl::PointXYZ>::kMaxCoordinateM);
  cloud.resize(static_cast<std::size_t>(view.rows));
  std::size_t kept = 0;
  for (py::ssize_t i = 0; i < view.rows; ++i) {
    const char* row = view.data + i * view.row_stride;
    const T x = valueAt<T>(row), y = valueAt<T>(row + view.column_stride),
            z = valueAt<T>(row + 2 * view.column_stride);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      continue;
    // Checked before the cast: a float64 beyond float's range would become infinite and be
    // dropped silently.
    if (std::abs(x) > kMax || std::abs(y) > kMax || std::abs(z) > kMax)
      throw InputError(std::string(what) + ": row " + std::to_string(i) + " lies beyond " +
                       std::to_string(static_cast<long>(kMax)) +
                       " m of the origin (are the points in metres?)");
    pcl::PointXYZ& point = cloud[kept++];
    point.x = static_cast<float>(x);
    point.y = static_cast<float>(y);
    point.z = static_cast<float>(z);
  }
  cloud.resize(kept);
  cloud.is_dense = true;
  cloud.sensor_origin_.setZero();
  cloud.sensor_orientation_.setIdentity();
  if (kept == 0)
    throw InputError(std::string(what) + ": all " + std::to_string(view.rows) +
                     " rows have a NaN or infinite coordinate");
  return static_cast<std::size_t>(view.rows) - kept;
}
}  // namespace

PointsView
viewPoints(const py::handle& points, const char* what)
{
  PointsView view;
  if (py::isinstance<py::array>(points))
    view.array = py::reinterpret_borrow<py::array>(points);
  else
    view.array = py::module_::import("numpy").attr("asarray")(points);
  const py::array& array = view.array;
  const py::dtype dtype = array.dtype();
  if (dtype.kind() != 'f' || (dtype.itemsize() != 4 && dtype.itemsize() != 8))
    throw InputError(std::string(what) + ": expected float32 or float64 values, got " +
                     dtypeName(dtype) +
                     " (convert with .astype(numpy.float64))");
  if (!dtype.attr("isnative").cast<bool>())
    throw InputError(std::string(what) + ": values in non-native byte order (" +
                     dtypeName(dtype) +
                     "); convert with .astype(numpy.float64)");
  if (array.ndim() != 2 || array.shape(1) != 3)
    throw InputError(std::string(what) + ": expected an (N, 3) array of x, y, z, got shape " +
                     shapeText(array));
  if (array.shape(0) == 0)
    throw InputError(std::string(what) + ": the array is empty (0 points)");
  view.data = static_cast<const char*>(array.data());
  view.rows = array.shape(0);
  view.row_stride = array.strides(0);
  view.column_stride = array.strides(1);
  view.is_double = dtype.itemsize() == 8;
  return view;
}

std::size_t
copyFinitePoints(const PointsView& view, pcl::PointCloud<pcl::PointXYZ>& cloud, const char* what)
{
  return view.is_double ? copyRows<double>(view, cloud, what) : copyRows<float>(view, cloud, what);
}

}  // namespace pcl_grasp_python
