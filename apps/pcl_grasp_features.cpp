// pcl_grasp_features: object files in, one CSV row of signature values per file out.
#include "app_main.h"
#include "command_line.h"
#include "read_limits_options.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/io/dataset_manifest.h>
#include <pcl_grasp/io/load_options.h>
#include <pcl_grasp/io/object_loader.h>

#include <pcl/point_types.h>

#include <boost/program_options.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace
{
namespace po = boost::program_options;
using pcl_grasp::ParameterError;

constexpr const char* kApp = "pcl_grasp_features";
// Counts taken from the command line are bounded before anything is allocated from them.
constexpr std::size_t kMaxPoints = 100000000;

struct Job
{
  std::string name;  ///< as given on the command line or in the manifest
  std::string path;
  std::optional<std::string> label;
  pcl_grasp::io::LoadOptions load;
};

/** A CSV field, quoted (RFC 4180) only when it needs to be. */
std::string
csvField(const std::string& text)
{
  if (text.find_first_of(",\"\r\n") == std::string::npos)
    return text;
  std::string quoted = "\"";
  for (const char c : text)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

/** The values of one file, in the aligned frame (Z up, base on z = 0, principal axis on X). */
std::vector<float>
signatureOf(const Job& job, pcl_grasp::SignatureEstimator& signature, long long& microseconds)
{
  const auto cloud = pcl_grasp::io::loadObject<pcl::PointXYZ>(job.path, job.load);
  pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
  pcl_grasp::UprightAlignment<pcl::PointXYZ>::Parameters alignment;
  alignment.normalize_yaw = true;
  align.setParameters(alignment);
  align.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  align.filter(aligned);
  // The filter keeps the input's sensor origin (a partial view's camera); VFH wants it in the
  // aligned frame.
  if (!cloud->sensor_origin_.head<3>().isZero(0.f))
    aligned.sensor_origin_.head<3>() = align.getTransform() * cloud->sensor_origin_.head<3>();

  const auto start = std::chrono::steady_clock::now();
  std::vector<float> values = signature.compute(aligned);
  microseconds = std::chrono::duration_cast<std::chrono::microseconds>(
                     std::chrono::steady_clock::now() - start)
                     .count();
  if (values.size() != signature.size())
    throw pcl_grasp::InputError("signature " + signature.name() + " gave " +
                                std::to_string(values.size()) + " values, " +
                                std::to_string(signature.size()) + " expected");
  return values;
}

/** The library's messages about a file usually start with its path already. */
std::string
withoutPrefix(const std::string& message, const std::string& path)
{
  const std::string prefix = path + ": ";
  return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}

int
run(int argc, char** argv)
{
  std::vector<std::string> files;
  std::string output, manifest, units = "m", up = "+Z", rotation, signature_name = "ours";
  std::size_t points = 5000;
  std::uint32_t seed = 0;
  bool include_broken = false;
  pcl_grasp::io::ReadLimits limits;

  po::options_description visible(
      "Usage: pcl_grasp_features [options] FILE...\n"
      "       pcl_grasp_features [options] --manifest MANIFEST.tsv\n"
      "Loads each object file (PCD, PLY, OBJ, STL, OFF; meshes are sampled), converts it to\n"
      "metres with +Z up, stands it upright (UprightAlignment with the principal horizontal axis\n"
      "on X), computes the chosen signature and writes one CSV row per file:\n"
      "  file,<entry names>,microseconds   (with --manifest: file,label,<entry names>,...)\n"
      "microseconds is the time of the signature computation alone. A file that fails is\n"
      "reported on stderr and left out; the others are still processed, and the exit status is\n"
      "then 1. With --manifest the files, rotations and units come from the dataset manifest\n"
      "(rows of quality other than ok are skipped unless --include-broken).\n"
      "Options");
  // clang-format off
  visible.add_options()
    ("help,h", "show this help")
    ("output,o", po::value(&output), "write the CSV to this file instead of stdout")
    ("signature", po::value(&signature_name)->default_value(signature_name),
     "signature: ours, esf, vfh, any registered name, or a concatenation such as ours+esf")
    ("list-signatures", "print the registered signature names, one per line")
    ("units", po::value(&units)->default_value(units), "file units: m, mm, cm or a factor to m")
    ("up", po::value(&up)->default_value(up), "the file axis that points up: +X -X +Y -Y +Z -Z")
    ("rotation", po::value(&rotation), "file -> +Z-up rotation r00,...,r22 (instead of --up)")
    ("points", po::value(&points)->default_value(points), "points sampled from a mesh file")
    ("seed", po::value(&seed)->default_value(seed), "seed of the mesh sampler")
    ("manifest", po::value(&manifest), "take the files from a dataset manifest (TSV)")
    ("include-broken", po::bool_switch(&include_broken), "with --manifest: also broken rows");
  // clang-format on
  pcl_grasp_apps::addReadLimitOptions(visible, limits);
  po::variables_map vm;
  if (!pcl_grasp_apps::parseCommandLine(argc, argv, visible, "file", po::value(&files), -1, vm))
    return 0;
  if (vm.count("list-signatures")) {
    for (const auto& name : pcl_grasp::signatureEstimatorNames())
      std::cout << name << '\n';
    return 0;
  }

  if (points == 0 || points > kMaxPoints)
    throw ParameterError("--points must be in [1, " + std::to_string(kMaxPoints) + "]");
  pcl_grasp::io::LoadOptions load;
  load.mesh_points = points;
  load.seed = seed;
  load.limits = limits;
  std::vector<Job> jobs;
  if (!manifest.empty()) {
    if (!files.empty())
      throw ParameterError("--manifest takes no FILE arguments");
    if (!vm["units"].defaulted() || !vm["up"].defaulted() || vm.count("rotation"))
      throw ParameterError("--units, --up and --rotation come from the manifest with --manifest");
    for (const auto& entry : pcl_grasp::readManifest(manifest)) {
      if (entry.isBroken() && !include_broken)
        continue;
      Job job{entry.relative_path, entry.path, entry.label, load};
      job.load.rotation = entry.rotation;
      job.load.scale_to_m = entry.scale_to_m;
      jobs.push_back(job);
    }
  }
  else {
    if (files.empty())
      throw ParameterError("no input files given (see --help)");
    load.scale_to_m = pcl_grasp::io::parseUnitScale(units);
    load.rotation = rotation.empty() ? pcl_grasp::io::upAxisRotation(up)
                                     : pcl_grasp::io::parseRotation(rotation);
    for (const auto& file : files)
      jobs.push_back({file, file, std::nullopt, load});
  }
  pcl_grasp::io::validateLoadOptions(load);

  const auto signature = pcl_grasp::makeSignatureEstimator(signature_name);
  std::ofstream file_out;
  if (!output.empty()) {
    file_out.open(output, std::ios::binary);
    if (!file_out)
      throw pcl_grasp::InputError(output + ": cannot open for writing");
  }
  std::ostream& out = output.empty() ? std::cout : file_out;

  out << "file";
  if (!manifest.empty())
    out << ",label";
  for (const auto& name : signature->entryNames())
    out << ',' << csvField(name);
  out << ",microseconds\n";

  int failed = 0;
  char number[32];
  for (const auto& job : jobs) {
    std::vector<float> values;
    long long microseconds = 0;
    try {
      values = signatureOf(job, *signature, microseconds);
    }
    catch (const std::exception& e) {
      out.flush();
      std::cerr << kApp << ": error: " << job.name << ": " << withoutPrefix(e.what(), job.path)
                << std::endl;
      ++failed;
      continue;
    }
    out << csvField(job.name);
    if (job.label)
      out << ',' << csvField(*job.label);
    for (const float v : values) {
      std::snprintf(number, sizeof(number), "%.6g", v);
      out << ',' << number;
    }
    out << ',' << microseconds << '\n';
    out.flush();
  }
  if (!out)
    throw pcl_grasp::InputError((output.empty() ? std::string("stdout") : output) +
                                ": write failed (disk full?)");
  return failed > 0 ? 1 : 0;
}
}  // namespace

int
main(int argc, char** argv)
{
  return pcl_grasp_apps::runApp(kApp, [&]() { return run(argc, argv); });
}
