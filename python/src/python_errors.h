#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

namespace pcl_grasp_python
{
/** A path that does not exist, raised in Python as FileNotFoundError(ENOENT, ..., path): found
 * with std::filesystem before the library is called, so that it never depends on the wording of
 * the library's message about a file it could not open. */
class FileNotFound : public std::runtime_error
{
public:
  explicit FileNotFound(const std::string& path)
    : std::runtime_error(path + ": No such file or directory"), path_(path)
  {}
  const std::string&
  path() const
  {
    return path_;
  }

private:
  std::string path_;
};

/** Throws FileNotFound unless path names something that exists. */
void
requireExists(const std::string& path);

/** The library's exceptions as Python exceptions with the library's message, on module m:
 *
 *   pcl_grasp::Error          -> pcl_grasp.Error(RuntimeError)
 *   pcl_grasp::InputError     -> pcl_grasp.InputError(pcl_grasp.Error, ValueError)
 *   pcl_grasp::ParameterError -> pcl_grasp.ParameterError(pcl_grasp.Error, ValueError)
 *   pcl_grasp::ModelError     -> pcl_grasp.ModelError(pcl_grasp.Error)
 *   pcl_grasp::ConfigError    -> pcl_grasp.ConfigError(pcl_grasp.Error)
 *   FileNotFound              -> FileNotFoundError
 *
 * Anything else pybind11 translates (std::bad_alloc to MemoryError, other std::exceptions to
 * RuntimeError), so no C++ exception reaches the interpreter untranslated. */
void
registerErrors(pybind11::module_& m);

}  // namespace pcl_grasp_python
