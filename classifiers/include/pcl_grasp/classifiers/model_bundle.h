#pragma once

#include <pcl_grasp/classifiers/one_vs_rest_svm.h>

#include <cstddef>
#include <map>
#include <string>

namespace pcl_grasp
{
class SignatureEstimator;

/** A trained classifier as a folder:
 * - `<class>.svm` for each class: libsvm's model file of that binary SVM;
 * - `scaling.txt`: the FeatureScaling learned on the training rows;
 * - `parameters.txt`: the class order and the SvmParameters;
 * - `signature.txt`: the exact SignatureEstimator::configuration() the rows came from, and its
 *   entry count;
 * - `metadata.yaml`: free training metadata (data, split, parameters, CV scores) as flat
 *   `key: "value"` lines (valid YAML; keys of letters, digits, '_', '.', '-').
 *
 * A bundle is only usable with the signature it was trained on: checkSignature. */
struct ModelBundle
{
  std::string folder;
  OneVsRestSvm svm;
  std::string signature_configuration;
  std::size_t signature_size = 0;
  std::map<std::string, std::string> metadata;

  static constexpr const char* kSignatureFile = "signature.txt";
  static constexpr const char* kMetadataFile = "metadata.yaml";
};

/** Writes the bundle into folder (created if needed; files of the same names are replaced).
 * Throws ParameterError for an untrained svm, a configuration that is empty or spans lines, a
 * signature_size differing from svm.numFeatures(), or a bad metadata key; ModelError if a file
 * cannot be written. */
void
saveBundle(const std::string& folder, const OneVsRestSvm& svm,
           const std::string& signature_configuration, std::size_t signature_size,
           const std::map<std::string, std::string>& metadata = {});

/** Reads a bundle. Throws ModelError naming the file for a missing folder or file, a malformed
 * or truncated file, a corrupt libsvm model, or a scaling whose size differs from the
 * signature's. */
ModelBundle
loadBundle(const std::string& folder);

/** Throws ModelError "model bundle <folder> was trained on signature '<a>' but the pipeline
 * computes '<b>'" if the estimator's configuration (or size) differs from the bundle's. */
void
checkSignature(const ModelBundle& bundle, const SignatureEstimator& estimator);

}  // namespace pcl_grasp
