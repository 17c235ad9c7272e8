#pragma once

#include <pybind11/pybind11.h>

namespace pcl_grasp_python
{
// One per binding file; module.cpp calls them in this order (a class before the functions and
// classes that return it, so that help() names it).
void
bindGripperModel(pybind11::module_& m);
void
bindGrasp(pybind11::module_& m);
void
bindResult(pybind11::module_& m);
void
bindSceneResult(pybind11::module_& m);
void
bindPipeline(pybind11::module_& m);
void
bindIo(pybind11::module_& m);
void
bindSignature(pybind11::module_& m);

}  // namespace pcl_grasp_python
