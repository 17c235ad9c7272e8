// The extension pcl_grasp._pcl_grasp; the package pcl_grasp re-exports it (docs/python.md).
#include "bindings.h"
#include "python_errors.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace py = pybind11;

PYBIND11_MODULE(_pcl_grasp, m)
{
  m.doc() = "pcl_grasp's C++ library as the Python module pcl_grasp (import that instead).";
  m.attr("__version__") = PCL_GRASP_VERSION;
  // pybind11 (2.10) looks numpy's C API up into a function-local static on first use. Done here,
  // under the import lock, rather than in the first classify: two threads making that first call
  // at once would deadlock (one holds the static's guard and waits for the GIL, the other holds
  // the GIL and waits for the guard).
  (void)pybind11::dtype::of<double>();
  pcl_grasp_python::registerErrors(m);
  // The classes and functions are defined as the package's (what help() and the signatures in
  // docstrings name: pcl_grasp.Result rather than pcl_grasp._pcl_grasp.Result); the package
  // re-exports them.
  const py::object extension_name = m.attr("__name__");
  m.attr("__name__") = "pcl_grasp";
  pcl_grasp_python::bindGripperModel(m);
  pcl_grasp_python::bindGrasp(m);
  pcl_grasp_python::bindResult(m);
  pcl_grasp_python::bindSceneResult(m);
  pcl_grasp_python::bindPipeline(m);
  pcl_grasp_python::bindIo(m);
  pcl_grasp_python::bindSignature(m);
  m.attr("__name__") = extension_name;
}
