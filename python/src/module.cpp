// The extension pcl_grasp._pcl_grasp; the package pcl_grasp re-exports it (docs/python.md).
#include "bindings.h"
#include "python_errors.h"

#include <pybind11/pybind11.h>

PYBIND11_MODULE(_pcl_grasp, m)
{
  m.doc() = "pcl_grasp's C++ library as the Python module pcl_grasp (import that instead).";
  m.attr("__version__") = PCL_GRASP_VERSION;
  pcl_grasp_python::registerErrors(m);
  pcl_grasp_python::bindGripperModel(m);
  pcl_grasp_python::bindGrasp(m);
  pcl_grasp_python::bindResult(m);
  pcl_grasp_python::bindPipeline(m);
  pcl_grasp_python::bindIo(m);
  pcl_grasp_python::bindSignature(m);
}
