#include <pcl_grasp/classifiers/model_bundle.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/signature_estimator.h>

#include "svm_test_helpers.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

using pcl_grasp::ModelBundle;
using pcl_grasp::OneVsRestSvm;
using pcl_grasp::SvmParameters;
using pcl_grasp_test::blobClasses;
using pcl_grasp_test::makeBlobs;
using pcl_grasp_test::readFile;
using pcl_grasp_test::TempDir;
using pcl_grasp_test::writeFile;

namespace
{
const std::string kConfiguration = "fake scale=1";

/** A signature whose configuration the test chooses. */
class FakeSignature : public pcl_grasp::SignatureEstimator
{
public:
  FakeSignature(std::string configuration, std::size_t size)
    : configuration_(std::move(configuration)), size_(size)
  {}
  std::string
  name() const override
  {
    return "fake";
  }
  std::vector<std::string>
  entryNames() const override
  {
    return std::vector<std::string>(size_, "value");
  }
  std::string
  configuration() const override
  {
    return configuration_;
  }
  std::vector<float>
  compute(const Cloud&) override
  {
    return std::vector<float>(size_, 0.f);
  }

private:
  std::string configuration_;
  std::size_t size_;
};

OneVsRestSvm
trainedSvm(SvmParameters parameters = {})
{
  const auto data = makeBlobs({15, 15, 15}, 5, 0.05f);
  OneVsRestSvm svm;
  svm.train(data.rows, data.labels, blobClasses(), parameters);
  return svm;
}

/** The message of the ModelError loadBundle throws, or "no error". */
std::string
loadError(const std::string& folder)
{
  try {
    pcl_grasp::loadBundle(folder);
  }
  catch (const pcl_grasp::ModelError& e) {
    return e.what();
  }
  return "no error";
}

void
saveDefault(const std::string& folder)
{
  pcl_grasp::saveBundle(folder, trainedSvm(), kConfiguration, 14, {{"data", "blobs"}});
}
}  // namespace

TEST(ModelBundle, SavedAndLoadedBundleGivesTheSameMargins)
{
  const auto probe = makeBlobs({10, 10, 10}, 6, 0.1f);
  for (const auto kernel : {SvmParameters::Kernel::linear, SvmParameters::Kernel::quadratic,
                            SvmParameters::Kernel::rbf}) {
    TempDir dir;
    SvmParameters parameters;
    parameters.kernel = kernel;
    parameters.probability = kernel == SvmParameters::Kernel::rbf;
    const OneVsRestSvm svm = trainedSvm(parameters);
    pcl_grasp::saveBundle(dir.file("bundle"), svm, kConfiguration, 14, {});
    const ModelBundle bundle = pcl_grasp::loadBundle(dir.file("bundle"));
    EXPECT_EQ(bundle.svm.classes(), blobClasses());
    EXPECT_EQ(bundle.svm.parameters().toString(), parameters.toString());
    for (const auto& row : probe.rows) {
      const auto expected = svm.predict(row);
      const auto loaded = bundle.svm.predict(row);
      EXPECT_EQ(loaded.label, expected.label);
      ASSERT_EQ(loaded.margins.size(), 3u);
      // libsvm writes support vector values with %.8g, coefficients and rho with %.17g.
      for (std::size_t c = 0; c < 3; ++c)
        EXPECT_NEAR(loaded.margins[c], expected.margins[c],
                    1e-6 * std::max(1.0, std::abs(expected.margins[c])));
      ASSERT_EQ(loaded.probabilities.size(), expected.probabilities.size());
      for (std::size_t c = 0; c < expected.probabilities.size(); ++c)
        EXPECT_NEAR(loaded.probabilities[c], expected.probabilities[c], 1e-6);
    }
  }
}

namespace
{
/** The same decision function written the other way round: labels "-1 1", nr_sv swapped, rho and
 * every coefficient negated. libsvm 3.24 itself always puts +1 first in a binary model it trains,
 * so only such a file exercises the orientation by svm_get_labels. */
std::string
withMinusOneFirst(const std::string& model)
{
  std::istringstream in(model);
  std::string out;
  std::string line;
  bool in_vectors = false;
  auto negated = [](const std::string& token) {
    char text[64];
    std::snprintf(text, sizeof(text), "%.17g", -std::stod(token));
    return std::string(text);
  };
  while (std::getline(in, line)) {
    std::istringstream tokens(line);
    std::string key;
    tokens >> key;
    if (in_vectors) {
      std::string rest;
      std::getline(tokens, rest);
      out += negated(key) + rest + "\n";
      continue;
    }
    if (key == "label")
      out += "label -1 1\n";
    else if (key == "rho") {
      std::string value;
      tokens >> value;
      out += "rho " + negated(value) + "\n";
    }
    else if (key == "nr_sv") {
      std::string a;
      std::string b;
      tokens >> a >> b;
      out += "nr_sv " + b + " " + a + "\n";
    }
    else
      out += line + "\n";
    in_vectors = in_vectors || key == "SV";
  }
  return out;
}
}  // namespace

TEST(ModelBundle, ModelFileWithMinusOneLabelFirstKeepsMarginSigns)
{
  TempDir dir;
  const OneVsRestSvm svm = trainedSvm();
  pcl_grasp::saveBundle(dir.file("b"), svm, kConfiguration, 14);
  const std::string path = (dir.path() / "b" / "plate.svm").string();
  const std::string original = readFile(path);
  ASSERT_NE(original.find("label 1 -1"), std::string::npos);
  writeFile(path, withMinusOneFirst(original));
  const auto bundle = pcl_grasp::loadBundle(dir.file("b"));
  const auto probe = makeBlobs({5, 5, 5}, 9, 0.1f);
  for (const auto& row : probe.rows) {
    const auto expected = svm.decisionValues(row);
    const auto loaded = bundle.svm.decisionValues(row);
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_NEAR(loaded[c], expected[c], 1e-6 * std::max(1.0, std::abs(expected[c])));
  }
}

TEST(ModelBundle, SignatureAndMetadataRoundTrip)
{
  TempDir dir;
  const std::map<std::string, std::string> metadata = {
      {"data", "../shared/datasets/manifest.tsv"},
      {"cv.accuracy", "0.9625"},
      {"note", "quotes \" backslash \\ colon: tab\t newline\n bell\x07 utf-8 \xc3\xa9"},
      {"empty", ""}};
  pcl_grasp::saveBundle(dir.file("b"), trainedSvm(), "ours axis=1 taper=0.25", 14, metadata);
  const auto bundle = pcl_grasp::loadBundle(dir.file("b"));
  EXPECT_EQ(bundle.signature_configuration, "ours axis=1 taper=0.25");
  EXPECT_EQ(bundle.signature_size, 14u);
  EXPECT_EQ(bundle.metadata, metadata);
  EXPECT_EQ(bundle.folder, dir.file("b"));
  EXPECT_NO_THROW(pcl_grasp::checkSignature(bundle, FakeSignature("ours axis=1 taper=0.25", 14)));
}

TEST(ModelBundle, SaveAndLoadLeaveTheLocaleUnchanged)
{
  const std::string original = std::setlocale(LC_ALL, nullptr);
  // A composite locale, which libsvm's setlocale(LC_ALL, "C") would flatten.
  ASSERT_NE(std::setlocale(LC_CTYPE, "C.UTF-8"), nullptr);
  const std::string before = std::setlocale(LC_ALL, nullptr);
  TempDir dir;
  saveDefault(dir.file("b"));
  const std::string after_save = std::setlocale(LC_ALL, nullptr);
  pcl_grasp::loadBundle(dir.file("b"));
  const std::string after_load = std::setlocale(LC_ALL, nullptr);
  std::setlocale(LC_ALL, original.c_str());
  EXPECT_EQ(after_save, before);
  EXPECT_EQ(after_load, before);
}

TEST(ModelBundle, MismatchedSignatureIsModelError)
{
  TempDir dir;
  saveDefault(dir.file("b"));
  const auto bundle = pcl_grasp::loadBundle(dir.file("b"));
  try {
    pcl_grasp::checkSignature(bundle, FakeSignature("fake scale=2", 14));
    FAIL() << "no error";
  }
  catch (const pcl_grasp::ModelError& e) {
    EXPECT_EQ(std::string(e.what()), "model bundle " + dir.file("b") +
                                         " was trained on signature 'fake scale=1' but the "
                                         "pipeline computes 'fake scale=2'");
  }
  EXPECT_THROW(pcl_grasp::checkSignature(bundle, FakeSignature(kConfiguration, 13)),
               pcl_grasp::ModelError);
}

TEST(ModelBundle, MissingFileIsModelErrorNamingIt)
{
  for (const std::string file :
       {"parameters.txt", "scaling.txt", "signature.txt", "metadata.yaml", "plate.svm"}) {
    TempDir dir;
    saveDefault(dir.file("b"));
    std::filesystem::remove(dir.path() / "b" / file);
    EXPECT_NE(loadError(dir.file("b")).find(file), std::string::npos)
        << file << ": " << loadError(dir.file("b"));
  }
  EXPECT_NE(loadError("/nonexistent/bundle").find("/nonexistent/bundle"), std::string::npos);
}

TEST(ModelBundle, GarbageOrTruncatedModelFileIsModelErrorNamingIt)
{
  TempDir dir;
  saveDefault(dir.file("b"));
  const std::string path = (dir.path() / "b" / "mug.svm").string();
  const std::string good = readFile(path);
  const auto sv = good.find("SV\n");
  ASSERT_NE(sv, std::string::npos);
  const std::string header = good.substr(0, sv + 3);
  const std::string rows = good.substr(sv + 3);
  std::string binary(256, '\0');
  for (std::size_t i = 0; i < binary.size(); ++i)
    binary[i] = static_cast<char>(i * 37 + 11);
  const std::vector<std::string> corrupt = {
      "",
      binary,
      "hello world\n",
      "svm_type c_svc\n",
      good.substr(0, good.size() / 2),                         // cut inside the support vectors
      header,                                                  // no support vectors
      "rho 0.5\n" + good,                                      // before nr_class; given twice
      good.substr(0, good.find("total_sv")) + "total_sv 2000000000\n" +
          good.substr(good.find('\n', good.find("total_sv")) + 1),  // huge count
      good.substr(0, good.find("nr_class")) + "nr_class 1000000\n" +
          good.substr(good.find('\n', good.find("nr_class")) + 1),
      header + "\n" + rows,                                    // empty support vector line
      header + "0.5 15:1\n" + rows,                            // index beyond the 14 features
      header + "0.5 3:1 2:1\n" + rows,                         // decreasing indices
      header + "nan 1:1\n" + rows,                             // non-finite coefficient
      header + "0.5 1:abc\n" + rows,
      good + "0.5 1:1\n",                                      // more than total_sv
      std::string("svm_type c_svc\nkernel_type polynomial\nnr_class 2\ntotal_sv 1\nrho 0\n"
                  "label 1 -1\nnr_sv 1 0\nSV\n1 1:1\n"),     // polynomial without degree, gamma
  };
  for (std::size_t i = 0; i < corrupt.size(); ++i) {
    writeFile(path, corrupt[i]);
    const std::string message = loadError(dir.file("b"));
    EXPECT_NE(message.find("mug.svm"), std::string::npos) << "case " << i << ": " << message;
  }
  writeFile(path, good);
  EXPECT_NO_THROW(pcl_grasp::loadBundle(dir.file("b")));
}

TEST(ModelBundle, TruncatedScalingIsModelErrorNamingIt)
{
  TempDir dir;
  saveDefault(dir.file("b"));
  const std::string path = (dir.path() / "b" / "scaling.txt").string();
  const std::string good = readFile(path);
  writeFile(path, good.substr(0, good.size() / 2));
  EXPECT_NE(loadError(dir.file("b")).find("scaling.txt"), std::string::npos);
  writeFile(path, "garbage\n");
  EXPECT_NE(loadError(dir.file("b")).find("scaling.txt"), std::string::npos);
}

TEST(ModelBundle, ScalingSizeDifferingFromSignatureIsModelError)
{
  TempDir dir;
  saveDefault(dir.file("b"));
  writeFile((dir.path() / "b" / "signature.txt").string(),
            "configuration " + kConfiguration + "\nsize 13\n");
  const std::string message = loadError(dir.file("b"));
  EXPECT_NE(message.find("scaling.txt"), std::string::npos) << message;
  EXPECT_NE(message.find("signature.txt"), std::string::npos) << message;
}

TEST(ModelBundle, MalformedSmallFilesAreModelErrorsNamingThem)
{
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"signature.txt", "size 14\n"},
      {"metadata.yaml", "key without quotes: value\n"},
      {"parameters.txt", "pcl_grasp_one_vs_rest_svm 1\nclasses bottle plate mug\n"
                         "parameters kernel=quadratic C=-1\n"},
      // The parameters say linear but the model files hold polynomial kernels.
      {"parameters.txt", "pcl_grasp_one_vs_rest_svm 1\nclasses bottle plate mug\n"
                         "parameters kernel=linear\n"},
      {"parameters.txt", "pcl_grasp_one_vs_rest_svm 1\nclasses bottle ../plate mug\n"
                         "parameters kernel=quadratic\n"}};
  for (const auto& [file, text] : cases) {
    TempDir dir;
    saveDefault(dir.file("b"));
    writeFile((dir.path() / "b" / file).string(), text);
    const std::string message = loadError(dir.file("b"));
    EXPECT_TRUE(message.find(file) != std::string::npos ||
                message.find(".svm") != std::string::npos)
        << file << ": " << message;
  }
}

TEST(ModelBundle, SaveRejectsInconsistentArguments)
{
  TempDir dir;
  const OneVsRestSvm svm = trainedSvm();
  EXPECT_THROW(pcl_grasp::saveBundle(dir.file("b"), OneVsRestSvm(), kConfiguration, 14),
               pcl_grasp::ParameterError);
  EXPECT_THROW(pcl_grasp::saveBundle(dir.file("b"), svm, "two\nlines", 14),
               pcl_grasp::ParameterError);
  EXPECT_THROW(pcl_grasp::saveBundle(dir.file("b"), svm, "", 14), pcl_grasp::ParameterError);
  EXPECT_THROW(pcl_grasp::saveBundle(dir.file("b"), svm, kConfiguration, 13),
               pcl_grasp::ParameterError);
  EXPECT_THROW(pcl_grasp::saveBundle(dir.file("b"), svm, kConfiguration, 14, {{"bad key", "x"}}),
               pcl_grasp::ParameterError);
}
