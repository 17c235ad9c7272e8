// Fuzz target: a model bundle folder through loadBundle, then one prediction with what loaded.
//
// The input is the bundle's files joined by kSeparator, in the order of kFiles; a missing part
// leaves its file out. The seed is the shipped models/default bundle.
#include "fuzz_support.h"

#include <pcl_grasp/classifiers/model_bundle.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace
{
constexpr const char* kTarget = "fuzz_model_bundle";
constexpr std::string_view kSeparator = "\n@@@@\n";
constexpr std::array<const char*, 7> kFiles = {"parameters.txt", "scaling.txt",   "signature.txt",
                                               "metadata.yaml",  "bottle.svm",    "mug.svm",
                                               "plate.svm"};
}  // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  namespace fs = std::filesystem;
  using pcl_grasp::fuzz::check;
  const std::string folder = pcl_grasp::fuzz::scratchFolder() + "/bundle";
  std::error_code ec;
  fs::remove_all(folder, ec);
  fs::create_directories(folder);

  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::size_t begin = 0;
  for (std::size_t f = 0; f < kFiles.size() && begin <= bytes.size(); ++f) {
    std::size_t end = bytes.find(kSeparator, begin);
    if (end == std::string_view::npos)
      end = bytes.size();
    std::ofstream(folder + "/" + kFiles[f], std::ios::binary)
        .write(bytes.data() + begin, static_cast<std::streamsize>(end - begin));
    begin = end + kSeparator.size();
  }

  pcl_grasp::fuzz::acceptsOrRefuses([&] {
    const pcl_grasp::ModelBundle bundle = pcl_grasp::loadBundle(folder);
    const auto& svm = bundle.svm;
    check(svm.isTrained(), kTarget, "a loaded bundle is not trained");
    check(svm.numFeatures() == bundle.signature_size, kTarget,
          "the model's feature count differs from the signature's");
    const std::vector<float> row(svm.numFeatures(), 0.5f);
    const auto prediction = svm.predict(row);
    check(prediction.margins.size() == svm.classes().size(), kTarget, "a margin per class");
    for (double margin : prediction.margins)
      check(std::isfinite(margin), kTarget, "a non-finite margin from a loaded model");
    for (double p : prediction.probabilities)
      check(p >= 0.0 && p <= 1.0, kTarget, "a probability outside [0, 1]");
    bool known = prediction.rejected;
    for (const auto& name : svm.classes())
      known = known || name == prediction.label;
    check(known, kTarget, "a label that is not one of the classes: " + prediction.label);
  });
  return 0;
}
