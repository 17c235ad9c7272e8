#include "python_errors.h"

#include <pcl_grasp/core/errors.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace py = pybind11;

namespace pcl_grasp_python
{
namespace
{
// Created once per process and referenced by the module for as long as the interpreter lives;
// never released, so that no destructor touches Python after the interpreter has finalized.
PyObject* error_type = nullptr;
PyObject* input_error_type = nullptr;
PyObject* parameter_error_type = nullptr;
PyObject* model_error_type = nullptr;
PyObject* config_error_type = nullptr;

PyObject*
newExceptionType(py::module_& m, const char* name, const char* doc, py::tuple bases)
{
  const std::string qualified = std::string("pcl_grasp.") + name;
  PyObject* type =
      PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), /*dict=*/nullptr);
  if (!type)
    throw py::error_already_set();
  m.attr(name) = py::reinterpret_borrow<py::object>(type);
  return type;
}
}  // namespace

void
requireExists(const std::string& path)
{
  std::error_code error;
  if (!std::filesystem::exists(path, error))
    throw FileNotFound(path);
}

void
registerErrors(py::module_& m)
{
  const py::handle runtime_error(PyExc_RuntimeError), value_error(PyExc_ValueError);
  error_type = newExceptionType(
      m, "Error", "Base of every error the pcl_grasp library raises (a RuntimeError).",
      py::make_tuple(runtime_error));
  const py::handle error(error_type);
  input_error_type = newExceptionType(
      m, "InputError",
      "Input that cannot be used: a malformed file, an array of the wrong shape or dtype, an "
      "empty or all-NaN cloud, a degenerate shape (also a ValueError).",
      py::make_tuple(error, value_error));
  parameter_error_type = newExceptionType(
      m, "ParameterError", "A parameter out of its documented range (also a ValueError).",
      py::make_tuple(error, value_error));
  model_error_type = newExceptionType(
      m, "ModelError",
      "A model bundle that is missing, corrupt or trained on another signature.",
      py::make_tuple(error));
  config_error_type = newExceptionType(
      m, "ConfigError",
      "A pipeline configuration that cannot be parsed or names an unknown stage.",
      py::make_tuple(error));

  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown)
        std::rethrow_exception(thrown);
    }
    catch (const FileNotFound& e) {
      // FileNotFoundError(errno, strerror, filename), as open() raises it; the file name decoded
      // as os.fsdecode would (a path need not be UTF-8).
      const py::object filename =
          py::reinterpret_steal<py::object>(PyUnicode_DecodeFSDefault(e.path().c_str()));
      if (!filename)
        return;  // the decoding error is set
      const py::object exception = py::reinterpret_steal<py::object>(PyObject_CallFunction(
          PyExc_FileNotFoundError, "isO", ENOENT, std::strerror(ENOENT), filename.ptr()));
      if (exception)
        PyErr_SetObject(PyExc_FileNotFoundError, exception.ptr());
    }
    catch (const pcl_grasp::InputError& e) {
      PyErr_SetString(input_error_type, e.what());
    }
    catch (const pcl_grasp::ParameterError& e) {
      PyErr_SetString(parameter_error_type, e.what());
    }
    catch (const pcl_grasp::ModelError& e) {
      PyErr_SetString(model_error_type, e.what());
    }
    catch (const pcl_grasp::ConfigError& e) {
      PyErr_SetString(config_error_type, e.what());
    }
    catch (const pcl_grasp::Error& e) {
      PyErr_SetString(error_type, e.what());
    }
  });
}

}  // namespace pcl_grasp_python
