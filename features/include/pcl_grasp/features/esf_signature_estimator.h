#pragma once

#include <pcl_grasp/features/signature_estimator.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Parameters of EsfSignatureEstimator. */
struct EsfSignatureParameters
{
  /** Fewest finite points accepted; >= 3 (ESF draws triples of distinct points). */
  std::size_t min_points = 10;
  /** Fewest of the random triples, as a fraction, that must pass ESF's own triangle-area test
   * (estimated on 1000 triples before calling PCL); in (0, 1]. PCL redraws a failing triple, so
   * this bounds its running time at 1 / fraction times the normal. */
  double min_valid_triple_fraction = 0.05;
};

/** PCL's Ensemble of Shape Functions (pcl::ESFEstimation<pcl::PointXYZ, pcl::ESFSignature640>)
 * as the signature "esf": 640 values esf_000 ... esf_639, ten 64-bin histograms (A3, D3 and D2 of
 * random point triples, each split into in / out / mixed by a 64^3 voxel grid, and the D2 in/out
 * ratio) that PCL weights and normalises to sum 1. ESF has no parameters of its own; Parameters
 * only decide which input is rejected.
 *
 * Repeatability trap: pcl::ESFEstimation::compute() calls srand(time(nullptr)) and then draws its
 * 20000 triples with rand(). So (1) two calls in the same second give the same values and calls in
 * different seconds differ: on a 5000-point cylinder over 5 calls 1 s apart, mean |difference|
 * per bin 9e-5 and max 3e-3 (largest bin 0.03), an L1 distance of 0.06 between runs, as large as
 * that between two different samplings of the cylinder (0.065) and a fifth of that between the
 * cylinder and a box (0.33) (docs/features.md, "Peer signatures"); (2) it reseeds the process-wide
 * rand() state, so any code relying on srand() for reproducibility loses it after a call.
 * Neither can be controlled from outside; use one estimator per thread (rand() is shared) and do
 * not expect bit-identical ESF values across runs.
 *
 * Input: non-finite points are dropped first. Throws InputError for fewer than
 * Parameters::min_points finite points, and for a degenerate cloud (all points identical,
 * collinear, or so concentrated that random triples rarely span a triangle) on which PCL's
 * rejection loop would divide by zero, read out of its voxel grid or never end. */
class EsfSignatureEstimator : public SignatureEstimator
{
public:
  using Ptr = std::shared_ptr<EsfSignatureEstimator>;
  using ConstPtr = std::shared_ptr<const EsfSignatureEstimator>;

  using Parameters = EsfSignatureParameters;

  /** Throws ParameterError for parameters out of range. */
  explicit EsfSignatureEstimator(const Parameters& parameters = {});

  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

  std::string
  name() const override;

  std::vector<std::string>
  entryNames() const override;

  std::string
  configuration() const override;

  std::vector<float>
  compute(const Cloud& cloud) override;

  static constexpr std::size_t kSize = 640;

private:
  std::string
  getClassName() const
  {
    return "EsfSignatureEstimator";
  }

  Parameters parameters_;
};

}  // namespace pcl_grasp
