#pragma once
// Internal: a strict check of a libsvm model file before svm_load_model parses it. libsvm 3.24
// trusts its input: a header field that is missing leaves its value uninitialised, "nr_class" or
// "total_sv" sizes its allocations, and a short or empty SV line makes it call strtod(NULL).
// Not installed.

#include <cstddef>
#include <string>

namespace pcl_grasp
{
namespace detail
{
/** What the header of a valid binary C-SVC model file says. */
struct LibsvmModelHeader
{
  std::string kernel_type;  ///< "linear", "polynomial" or "rbf"
  int degree = 0;
  int total_sv = 0;
  bool probability = false;
  int max_index = 0;  ///< largest feature index (1-based) among the support vectors
};

/** Checks text as a libsvm binary C-SVC model (labels +1 and -1, kernel linear, polynomial or rbf,
 * every header field its kernel needs, exactly total_sv well-formed support vector lines whose
 * indices are increasing and in [1, max_features]). Throws ModelError "model file <path>: ..." on
 * the first problem. */
LibsvmModelHeader
validateLibsvmModel(const std::string& text, const std::string& path, std::size_t max_features);

}  // namespace detail
}  // namespace pcl_grasp
