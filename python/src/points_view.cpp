#include "points_view.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/pipeline/pipeline.h>

#include <cmath>
#include <cstdint>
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

constexpr float kMaxCoordinate = pcl_grasp::Pipeline<pcl::PointXYZ>::kMaxCoordinateM;

[[noreturn]] void
throwBeyondRange(const char* what, py::ssize_t row)
{
  throw InputError(std::string(what) + ": row " + std::to_string(row) + " lies beyond " +
                   std::to_string(static_cast<long>(kMaxCoordinate)) +
                   " m of the origin (are the points in metres?)");
}

/** Any row, any strides: the rows with three finite values into out[0, kept); returns kept.
 * Finiteness is judged on the array's own values, the range (as the pipeline judges it) on the
 * float ones: a float64 beyond float's range becomes infinite, and is out of range rather than
 * dropped. */
template <typename T>
std::size_t
copyCheckedRows(const PointsView& view, pcl::PointXYZ* out, const char* what)
{
  std::size_t kept = 0;
  for (py::ssize_t i = 0; i < view.rows; ++i) {
    const char* row = view.data + i * view.row_stride;
    const T x = valueAt<T>(row), y = valueAt<T>(row + view.column_stride),
            z = valueAt<T>(row + 2 * view.column_stride);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      continue;
    float* point = out[kept++].data;
    point[0] = static_cast<float>(x);
    point[1] = static_cast<float>(y);
    point[2] = static_cast<float>(z);
    if (!(std::abs(point[0]) <= kMaxCoordinate && std::abs(point[1]) <= kMaxCoordinate &&
          std::abs(point[2]) <= kMaxCoordinate))
      throwBeyondRange(what, i);
  }
  return kept;
}

/** Packed, aligned rows (C order, the common case) in two loops GCC vectorises: the conversion
 * into out[0, rows), then whether every float (the padding, 1, included) is finite and in range,
 * as a flag without a branch per value. False if not: copyCheckedRows then sorts the rows out. */
template <typename T>
bool
copyPackedRowsInRange(const T* values, std::size_t rows, pcl::PointXYZ* out)
{
  if (rows == 0)
    return true;
  for (std::size_t i = 0; i < rows; ++i) {
    float* point = out[i].data;
    point[0] = static_cast<float>(values[3 * i]);
    point[1] = static_cast<float>(values[3 * i + 1]);
    point[2] = static_cast<float>(values[3 * i + 2]);
  }
  static_assert(sizeof(pcl::PointXYZ) == 4 * sizeof(float), "PointXYZ is x, y, z, padding");
  const float* floats = out[0].data;
  unsigned out_of_range = 0;  // |v| <= kMax fails for NaN and infinity too
  for (std::size_t k = 0; k < 4 * rows; ++k)
    out_of_range |= !(std::abs(floats[k]) <= kMaxCoordinate);
  return out_of_range == 0;
}

template <typename T>
std::size_t
copyRows(const PointsView& view, pcl::PointCloud<pcl::PointXYZ>& cloud, const char* what)
{
  cloud.resize(static_cast<std::size_t>(view.rows));
  const bool packed = view.row_stride == static_cast<py::ssize_t>(3 * sizeof(T)) &&
                      view.column_stride == static_cast<py::ssize_t>(sizeof(T)) &&
                      reinterpret_cast<std::uintptr_t>(view.data) % alignof(T) == 0;
  const std::size_t rows = static_cast<std::size_t>(view.rows);
  const std::size_t kept =
      packed && copyPackedRowsInRange(reinterpret_cast<const T*>(view.data), rows, cloud.data())
          ? rows
          : copyCheckedRows<T>(view, cloud.data(), what);
  cloud.resize(kept);
  cloud.is_dense = true;
  cloud.sensor_origin_.setZero();
  cloud.sensor_orientation_.setIdentity();
  if (kept == 0)
    throw InputError(std::string(what) + ": all " + std::to_string(view.rows) +
                     " rows have a NaN or infinite coordinate");
  return rows - kept;
}

/** points as a numpy array of float32 or float64 in native byte order (numpy.asarray of anything
 * else first); InputError otherwise. */
py::array
floatArray(const py::handle& points, const char* what)
{
  py::array array = py::isinstance<py::array>(points)
                        ? py::reinterpret_borrow<py::array>(points)
                        : py::array(py::module_::import("numpy").attr("asarray")(points));
  const py::dtype dtype = array.dtype();
  if (dtype.kind() != 'f' || (dtype.itemsize() != 4 && dtype.itemsize() != 8))
    throw InputError(std::string(what) + ": expected float32 or float64 values, got " +
                     dtypeName(dtype) + " (convert with .astype(numpy.float64))");
  // '=' native, '|' not applicable, '<' or '>' explicit (numpy writes '=' for the machine's own).
  const char order = dtype.byteorder();
  constexpr char kNative = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? '<' : '>';
  if (order != '=' && order != '|' && order != kNative)
    throw InputError(std::string(what) + ": values in non-native byte order (" +
                     dtypeName(dtype) + "); convert with .astype(numpy.float64)");
  return array;
}
}  // namespace

PointsView
viewPoints(const py::handle& points, const char* what)
{
  PointsView view;
  view.array = floatArray(points, what);
  const py::array& array = view.array;
  if (array.ndim() != 2 || array.shape(1) != 3)
    throw InputError(std::string(what) + ": expected an (N, 3) array of x, y, z, got shape " +
                     shapeText(array));
  if (array.shape(0) == 0)
    throw InputError(std::string(what) + ": the array is empty (0 points)");
  view.data = static_cast<const char*>(array.data());
  view.rows = array.shape(0);
  view.row_stride = array.strides(0);
  view.column_stride = array.strides(1);
  view.is_double = array.dtype().itemsize() == 8;
  return view;
}

FrameView
viewFrame(const py::handle& points, const char* what)
{
  FrameView view;
  view.array = floatArray(points, what);
  const py::array& array = view.array;
  const bool organized = array.ndim() == 3 && array.shape(2) == 3;
  if (!organized && !(array.ndim() == 2 && array.shape(1) == 3))
    throw InputError(std::string(what) +
                     ": expected an (H, W, 3) organized frame or an (N, 3) array of x, y, z, got "
                     "shape " + shapeText(array));
  if (array.size() == 0)
    throw InputError(std::string(what) + ": the array is empty (0 points)");
  view.data = static_cast<const char*>(array.data());
  view.height = organized ? array.shape(0) : 1;
  view.width = organized ? array.shape(1) : array.shape(0);
  view.image_row_stride = organized ? array.strides(0) : 0;
  view.point_stride = array.strides(organized ? 1 : 0);
  view.column_stride = array.strides(organized ? 2 : 1);
  view.is_double = array.dtype().itemsize() == 8;
  return view;
}

void
copyFrame(const FrameView& view, pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  cloud.resize(static_cast<std::size_t>(view.width), static_cast<std::size_t>(view.height));
  pcl::PointXYZ* out = cloud.data();
  for (py::ssize_t r = 0; r < view.height; ++r)
    for (py::ssize_t c = 0; c < view.width; ++c, ++out) {
      const char* p = view.data + r * view.image_row_stride + c * view.point_stride;
      for (int k = 0; k < 3; ++k)
        out->data[k] = view.is_double
                           ? static_cast<float>(valueAt<double>(p + k * view.column_stride))
                           : valueAt<float>(p + k * view.column_stride);
    }
  cloud.is_dense = false;
  cloud.sensor_origin_.setZero();
  cloud.sensor_orientation_.setIdentity();
}

std::size_t
copyFinitePoints(const PointsView& view, pcl::PointCloud<pcl::PointXYZ>& cloud, const char* what)
{
  return view.is_double ? copyRows<double>(view, cloud, what) : copyRows<float>(view, cloud, what);
}

}  // namespace pcl_grasp_python
