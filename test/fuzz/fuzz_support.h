#pragma once

// Shared by the fuzz targets. A target feeds bytes to one input path of the library and accepts
// exactly two outcomes: a result that passes its checks, or a pcl_grasp::Error (the library's
// documented way to refuse bad input). Anything else - another exception, a crash, a sanitizer
// report, a result that breaks its documented invariants - ends the run as a finding.

#include <pcl_grasp/core/errors.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace pcl_grasp
{
namespace fuzz
{
/** Aborts with a message: a result broke an invariant the library documents. */
[[noreturn]] inline void
fail(const char* target, const std::string& what)
{
  std::fprintf(stderr, "%s: invariant broken: %s\n", target, what.c_str());
  std::abort();
}

inline void
check(bool ok, const char* target, const std::string& what)
{
  if (!ok)
    fail(target, what);
}

inline bool
isFinite(const Eigen::Vector3f& v)
{
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

/** How many calls of acceptsOrRefuses returned and how many refused, for the replay driver. */
struct Outcomes
{
  std::size_t accepted = 0;
  std::size_t refused = 0;
  bool print_refusals = false;  ///< replay driver: print each refusal's message to stderr
};
Outcomes& outcomes();

/** Runs f; a pcl_grasp::Error is a refusal and fine, every other exception propagates (and
 * libFuzzer reports it as a crash). Returns true if f returned normally. */
template <typename F>
bool
acceptsOrRefuses(F&& f)
{
  try {
    f();
    ++outcomes().accepted;
    return true;
  }
  catch (const pcl_grasp::Error& e) {
    check(e.what()[0] != '\0', "fuzz", "an error without a message");
    ++outcomes().refused;
    if (outcomes().print_refusals)
      std::fprintf(stderr, "refused: %s\n", e.what());
    return false;
  }
}

/** A folder of its own for this process under $TMPDIR (default /tmp; /dev/shm when present),
 * created on first use and removed at exit. */
std::string scratchFolder();

/** The source tree's models/default bundle folder (PCL_GRASP_SOURCE_DIR at build time, or
 * $PCL_GRASP_MODEL_DIR). */
std::string shippedModelFolder();

}  // namespace fuzz
}  // namespace pcl_grasp

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
