#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** A whole-object descriptor behind one interface, so that the classifier, the evaluation, the
 * apps and the benchmarks can put our shape signature and PCL's peers (ESF, VFH) side by side.
 *
 * The input is the object in the frame UprightAlignment gives (Z up, base on z = 0, centred on
 * the Z axis, principal horizontal axis along X). The output always has size() finite values.
 * Implementations are not thread-safe: use one instance per thread. */
class SignatureEstimator
{
public:
  using Ptr = std::shared_ptr<SignatureEstimator>;
  using ConstPtr = std::shared_ptr<const SignatureEstimator>;
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  virtual ~SignatureEstimator() = default;

  /** The registry name: "ours", "esf", "vfh", or a concatenation such as "ours+esf". */
  virtual std::string
  name() const = 0;

  /** One name per value, e.g. "axis_ratio_minor_major" or "esf_000". */
  virtual std::vector<std::string>
  entryNames() const = 0;

  std::size_t
  size() const
  {
    return entryNames().size();
  }

  /** Everything that changes the values (name and every parameter), as one line of text. A model
   * bundle stores it, and loading a bundle with a differing configuration is a ModelError. */
  virtual std::string
  configuration() const = 0;

  /** The descriptor of the object. Throws InputError for input the descriptor cannot use (empty,
   * too few finite points, degenerate). */
  virtual std::vector<float>
  compute(const Cloud& cloud) = 0;
};

using SignatureFactory = std::function<SignatureEstimator::Ptr()>;

/** Adds (or replaces) a signature under name, so that a pipeline configuration can name it.
 * Throws ParameterError for an empty name or a name containing '+'. */
void
registerSignatureEstimator(const std::string& name, SignatureFactory factory);

/** Names of the registered signatures, sorted. Built in: "ours", "esf", "vfh". */
std::vector<std::string>
signatureEstimatorNames();

/** A new estimator for name with its default parameters. "a+b+..." concatenates the registered
 * signatures a, b, ... in that order (entry names and configuration joined likewise). Throws
 * ParameterError naming the unknown signature and listing the known ones. */
SignatureEstimator::Ptr
makeSignatureEstimator(const std::string& name);

}  // namespace pcl_grasp
