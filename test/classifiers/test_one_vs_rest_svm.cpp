#include <pcl_grasp/classifiers/feature_scaling.h>
#include <pcl_grasp/classifiers/one_vs_rest_svm.h>
#include <pcl_grasp/classifiers/prediction.h>
#include <pcl_grasp/classifiers/svm_parameters.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/shape_signature_estimator.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include "svm_test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

using pcl_grasp::OneVsRestSvm;
using pcl_grasp::SvmParameters;
using pcl_grasp_test::blobClasses;
using pcl_grasp_test::makeBlobs;

namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();

double
accuracy(const OneVsRestSvm& svm, const pcl_grasp_test::LabelledRows& data)
{
  std::size_t correct = 0;
  for (std::size_t i = 0; i < data.rows.size(); ++i)
    correct += svm.predict(data.rows[i]).label == data.labels[i] ? 1 : 0;
  return static_cast<double>(correct) / static_cast<double>(data.rows.size());
}

SvmParameters
withKernel(SvmParameters::Kernel kernel)
{
  SvmParameters parameters;
  parameters.kernel = kernel;
  return parameters;
}
}  // namespace

// ---- decideClass: the paper's rule, on hand-made margins ----

TEST(DecideClass, OnePositiveMarginWins)
{
  const auto prediction = pcl_grasp::decideClass({-0.2, 0.3, -1.5}, blobClasses());
  EXPECT_EQ(prediction.label, "plate");
  EXPECT_FALSE(prediction.rejected);
  EXPECT_EQ(prediction.margins, (std::vector<double>{-0.2, 0.3, -1.5}));
  EXPECT_TRUE(prediction.probabilities.empty());
}

TEST(DecideClass, SeveralPositiveTheLargestWins)
{
  EXPECT_EQ(pcl_grasp::decideClass({0.4, 0.1, 0.9}, blobClasses()).label, "mug");
  EXPECT_EQ(pcl_grasp::decideClass({1.2, 0.1, 0.9}, blobClasses()).label, "bottle");
}

TEST(DecideClass, NonePositiveTheLeastNegativeWins)
{
  EXPECT_EQ(pcl_grasp::decideClass({-0.9, -0.05, -0.3}, blobClasses()).label, "plate");
  EXPECT_EQ(pcl_grasp::decideClass({-2.0, -3.0, -1.0}, blobClasses()).label, "mug");
}

TEST(DecideClass, TieGoesToTheEarlierClass)
{
  EXPECT_EQ(pcl_grasp::decideClass({0.5, 0.5, 0.1}, blobClasses()).label, "bottle");
}

TEST(DecideClass, RejectsWhenTheLargestMarginIsBelowTheThreshold)
{
  const auto rejected = pcl_grasp::decideClass({-0.9, -0.6, -0.7}, blobClasses(), -0.5);
  EXPECT_EQ(rejected.label, pcl_grasp::kUnknownLabel);
  EXPECT_TRUE(rejected.rejected);
  EXPECT_EQ(rejected.margins.size(), 3u);
  // At or above the threshold, the paper's rule applies unchanged.
  const auto kept = pcl_grasp::decideClass({-0.9, -0.5, -0.7}, blobClasses(), -0.5);
  EXPECT_EQ(kept.label, "plate");
  EXPECT_FALSE(kept.rejected);
  // -inf (the default) never rejects.
  EXPECT_FALSE(pcl_grasp::decideClass({-50.0, -60.0, -70.0}, blobClasses()).rejected);
}

TEST(DecideClass, RejectsMalformedInput)
{
  EXPECT_THROW(pcl_grasp::decideClass({}, {}), pcl_grasp::InputError);
  EXPECT_THROW(pcl_grasp::decideClass({0.1, 0.2}, blobClasses()), pcl_grasp::InputError);
  EXPECT_THROW(pcl_grasp::decideClass({0.1, std::nan(""), 0.2}, blobClasses()),
               pcl_grasp::InputError);
  EXPECT_THROW(pcl_grasp::decideClass({0.1, 0.2, 0.3}, blobClasses(), std::nan("")),
               pcl_grasp::ParameterError);
}

// ---- FeatureScaling ----

TEST(FeatureScaling, MapsTrainingRangeToMinusOneOneAndConstantColumnToZero)
{
  pcl_grasp::FeatureScaling scaling;
  scaling.fit({{0.f, 5.f, 2.f}, {1.f, 5.f, 4.f}, {0.5f, 5.f, 3.f}});
  EXPECT_EQ(scaling.apply({0.f, 5.f, 2.f}), (std::vector<double>{-1.0, 0.0, -1.0}));
  EXPECT_EQ(scaling.apply({1.f, 7.f, 4.f}), (std::vector<double>{1.0, 0.0, 1.0}));
  EXPECT_EQ(scaling.apply({0.5f, 5.f, 3.f}), (std::vector<double>{0.0, 0.0, 0.0}));
  // Outside the training range: not clipped.
  EXPECT_EQ(scaling.apply({2.f, 5.f, 0.f}), (std::vector<double>{3.0, 0.0, -3.0}));
}

TEST(FeatureScaling, TextRoundTripIsExact)
{
  pcl_grasp::FeatureScaling scaling;
  scaling.fit({{0.1f, 1e-7f, -3.3f}, {0.7f, 2.5e-7f, 12345.678f}});
  const auto loaded = pcl_grasp::FeatureScaling::fromString(scaling.toString());
  EXPECT_EQ(loaded.minimum(), scaling.minimum());
  EXPECT_EQ(loaded.maximum(), scaling.maximum());
  EXPECT_EQ(loaded.apply({0.3f, 2e-7f, 7.f}), scaling.apply({0.3f, 2e-7f, 7.f}));
}

TEST(FeatureScaling, RejectsSizeMismatchAndNonFiniteValues)
{
  pcl_grasp::FeatureScaling scaling;
  EXPECT_THROW(scaling.apply({1.f}), pcl_grasp::ModelError);
  EXPECT_THROW(scaling.fit({}), pcl_grasp::InputError);
  EXPECT_THROW(scaling.fit({{1.f, 2.f}, {1.f}}), pcl_grasp::InputError);
  EXPECT_THROW(scaling.fit({{1.f, std::nanf("")}}), pcl_grasp::InputError);
  scaling.fit({{1.f, 2.f}, {3.f, 4.f}});
  EXPECT_THROW(scaling.apply({1.f}), pcl_grasp::InputError);
  EXPECT_THROW(scaling.apply({1.f, std::numeric_limits<float>::infinity()}),
               pcl_grasp::InputError);
}

TEST(FeatureScaling, MalformedTextIsModelError)
{
  EXPECT_THROW(pcl_grasp::FeatureScaling::fromString("garbage"), pcl_grasp::ModelError);
  EXPECT_THROW(pcl_grasp::FeatureScaling::fromString(
                   "pcl_grasp_feature_scaling 1 min_max\nsize 99999999999\n"),
               pcl_grasp::ModelError);
  EXPECT_THROW(pcl_grasp::FeatureScaling::fromString(
                   "pcl_grasp_feature_scaling 1 min_max\nsize 2\n0 1 2\n1 3 1\n"),
               pcl_grasp::ModelError);  // min > max
}

// ---- SvmParameters ----

TEST(SvmParameters, StringRoundTrip)
{
  SvmParameters parameters;
  parameters.kernel = SvmParameters::Kernel::rbf;
  parameters.C = 0.1 + 0.2;
  parameters.gamma = 1.0 / 3.0;
  parameters.degree = 3;
  parameters.coef0 = -0.0625;
  parameters.probability = true;
  parameters.class_weights = false;
  parameters.rejection_margin = -0.75;
  parameters.seed = 4000000000u;
  const auto loaded = SvmParameters::fromString(parameters.toString());
  EXPECT_EQ(loaded.kernel, parameters.kernel);
  EXPECT_EQ(loaded.C, parameters.C);
  EXPECT_EQ(loaded.gamma, parameters.gamma);
  EXPECT_EQ(loaded.degree, parameters.degree);
  EXPECT_EQ(loaded.coef0, parameters.coef0);
  EXPECT_EQ(loaded.probability, parameters.probability);
  EXPECT_EQ(loaded.class_weights, parameters.class_weights);
  EXPECT_EQ(loaded.rejection_margin, parameters.rejection_margin);
  EXPECT_EQ(loaded.seed, parameters.seed);
  EXPECT_EQ(SvmParameters::fromString(SvmParameters().toString()).rejection_margin, -kInf);
  EXPECT_EQ(SvmParameters().toString(), "kernel=quadratic C=1 gamma=0 degree=2 coef0=1 "
                                        "probability=false class_weights=true "
                                        "rejection_margin=-inf seed=1");
}

TEST(SvmParameters, ErrorsNameTheField)
{
  auto message = [](const std::string& text) {
    try {
      SvmParameters::fromString(text);
    }
    catch (const pcl_grasp::ParameterError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("C=0").find("C"), std::string::npos);
  EXPECT_NE(message("gamma=-1").find("gamma"), std::string::npos);
  EXPECT_NE(message("degree=0").find("degree"), std::string::npos);
  EXPECT_NE(message("kernel=sigmoid").find("kernel"), std::string::npos);
  EXPECT_NE(message("rejection_margin=inf").find("rejection_margin"), std::string::npos);
  EXPECT_NE(message("probability=maybe").find("probability"), std::string::npos);
  EXPECT_NE(message("colour=red").find("colour"), std::string::npos);
  SvmParameters bad;
  bad.coef0 = std::nan("");
  EXPECT_THROW(bad.validate(), pcl_grasp::ParameterError);
}

// ---- OneVsRestSvm ----

TEST(OneVsRestSvm, SeparatesBlobsWithEveryKernel)
{
  const auto train = makeBlobs({30, 30, 30}, 7);
  const auto test = makeBlobs({20, 20, 20}, 8);
  for (const auto kernel : {SvmParameters::Kernel::linear, SvmParameters::Kernel::quadratic,
                            SvmParameters::Kernel::rbf}) {
    OneVsRestSvm svm;
    svm.train(train.rows, train.labels, blobClasses(), withKernel(kernel));
    EXPECT_EQ(accuracy(svm, train), 1.0) << pcl_grasp::kernelName(kernel);
    EXPECT_EQ(accuracy(svm, test), 1.0) << pcl_grasp::kernelName(kernel);
    EXPECT_EQ(svm.classes(), blobClasses());
    EXPECT_EQ(svm.numFeatures(), 14u);
  }
}

TEST(OneVsRestSvm, MarginSignsDoNotDependOnWhichClassComesFirst)
{
  const auto base = makeBlobs({25, 25, 25}, 11);
  const auto test = makeBlobs({10, 10, 10}, 12);
  std::vector<std::vector<std::string>> predicted;
  for (std::size_t first = 0; first < 3; ++first) {
    // Rotate the data so that its first row is of class `first`: libsvm then sees +1 first for
    // that SVM and -1 first for the others.
    auto data = base;
    std::size_t offset = 0;
    while (data.labels[offset] != blobClasses()[first])
      ++offset;
    std::rotate(data.rows.begin(), data.rows.begin() + offset, data.rows.end());
    std::rotate(data.labels.begin(), data.labels.begin() + offset, data.labels.end());
    ASSERT_EQ(data.labels.front(), blobClasses()[first]);
    OneVsRestSvm svm;
    svm.train(data.rows, data.labels, blobClasses(), withKernel(SvmParameters::Kernel::linear));
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < test.rows.size(); ++i) {
      const auto margins = svm.decisionValues(test.rows[i]);
      for (std::size_t c = 0; c < 3; ++c) {
        if (blobClasses()[c] == test.labels[i])
          EXPECT_GT(margins[c], 0.0) << "first class " << first << ", row " << i;
        else
          EXPECT_LT(margins[c], 0.0) << "first class " << first << ", row " << i;
      }
      labels.push_back(svm.predict(test.rows[i]).label);
    }
    EXPECT_EQ(labels, test.labels);
    predicted.push_back(labels);
  }
  EXPECT_EQ(predicted[0], predicted[1]);
  EXPECT_EQ(predicted[1], predicted[2]);
}

TEST(OneVsRestSvm, ClassWeightsRaiseMinorityRecall)
{
  // Overlapping blobs; "mug" has a tenth of the rows of the others.
  const auto train = makeBlobs({100, 100, 10}, 21, 0.12f, 0.25f);
  const auto test = makeBlobs({0, 0, 200}, 22, 0.12f, 0.25f);
  auto recall = [&](bool class_weights) {
    SvmParameters parameters = withKernel(SvmParameters::Kernel::linear);
    parameters.class_weights = class_weights;
    OneVsRestSvm svm;
    svm.train(train.rows, train.labels, blobClasses(), parameters);
    return accuracy(svm, test);
  };
  const double weighted = recall(true);
  const double unweighted = recall(false);
  // Measured: 0.695 weighted, 0.245 unweighted.
  EXPECT_GT(weighted, unweighted + 0.2);
  EXPECT_GE(weighted, 0.6);
}

TEST(OneVsRestSvm, ProbabilitiesAreReproducibleAndFavourTheTrueClass)
{
  const auto train = makeBlobs({20, 20, 20}, 31);
  const auto test = makeBlobs({5, 5, 5}, 32);
  SvmParameters parameters;
  parameters.probability = true;
  OneVsRestSvm first;
  first.train(train.rows, train.labels, blobClasses(), parameters);
  OneVsRestSvm second;
  second.train(train.rows, train.labels, blobClasses(), parameters);
  for (std::size_t i = 0; i < test.rows.size(); ++i) {
    const auto prediction = first.predict(test.rows[i]);
    ASSERT_EQ(prediction.probabilities.size(), 3u);
    EXPECT_EQ(prediction.probabilities, second.predict(test.rows[i]).probabilities);
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_GE(prediction.probabilities[c], 0.0);
      EXPECT_LE(prediction.probabilities[c], 1.0);
      if (blobClasses()[c] == test.labels[i])
        EXPECT_GT(prediction.probabilities[c], 0.5);
      else
        EXPECT_LT(prediction.probabilities[c], 0.5);
    }
  }
  OneVsRestSvm plain;
  plain.train(train.rows, train.labels, blobClasses());
  EXPECT_TRUE(plain.predict(test.rows[0]).probabilities.empty());
}

TEST(OneVsRestSvm, RejectionMarginTurnsFarAwayRowsIntoUnknown)
{
  const auto train = makeBlobs({20, 20, 20}, 41);
  SvmParameters parameters = withKernel(SvmParameters::Kernel::linear);
  parameters.rejection_margin = -0.25;
  OneVsRestSvm svm;
  svm.train(train.rows, train.labels, blobClasses(), parameters);
  // The shared centre, with no class's distinctive coordinate: like no class, every SVM says no
  // (measured margins -0.45, -0.47, -0.38), while training rows score about +1.
  const std::vector<float> outlier(14, 0.5f);
  const auto prediction = svm.predict(outlier);
  EXPECT_TRUE(prediction.rejected);
  EXPECT_EQ(prediction.label, pcl_grasp::kUnknownLabel);
  EXPECT_LT(*std::max_element(prediction.margins.begin(), prediction.margins.end()), -0.25);
  EXPECT_FALSE(svm.predict(train.rows[0]).rejected);
}

TEST(OneVsRestSvm, RowsOfOtherLabelsAreNegativesForEveryClass)
{
  auto train = makeBlobs({20, 20}, 51);
  const auto mugs = makeBlobs({0, 0, 20}, 52);
  for (std::size_t i = 0; i < mugs.rows.size(); ++i) {
    train.rows.push_back(mugs.rows[i]);
    train.labels.push_back("other");
  }
  OneVsRestSvm svm;
  svm.train(train.rows, train.labels, {"bottle", "plate"});
  for (const auto& row : mugs.rows)
    for (const double margin : svm.decisionValues(row))
      EXPECT_LT(margin, 0.0);
}

TEST(OneVsRestSvm, PredictErrors)
{
  OneVsRestSvm svm;
  EXPECT_THROW(svm.predict(std::vector<float>(14, 0.5f)), pcl_grasp::ModelError);
  EXPECT_THROW(svm.decisionValues(std::vector<float>(14, 0.5f)), pcl_grasp::ModelError);
  const auto train = makeBlobs({10, 10, 10}, 61);
  svm.train(train.rows, train.labels, blobClasses());
  EXPECT_THROW(svm.predict(std::vector<float>(13, 0.5f)), pcl_grasp::InputError);
  std::vector<float> with_nan(14, 0.5f);
  with_nan[3] = std::nanf("");
  EXPECT_THROW(svm.predict(with_nan), pcl_grasp::InputError);
}

TEST(OneVsRestSvm, TrainErrors)
{
  const auto data = makeBlobs({10, 10}, 71);
  OneVsRestSvm svm;
  try {
    svm.train(data.rows, data.labels, blobClasses());  // no "mug" rows
    FAIL() << "no error";
  }
  catch (const pcl_grasp::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("'mug'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(svm.isTrained());
  EXPECT_THROW(svm.train(data.rows, data.labels, {"bottle"}), pcl_grasp::ParameterError);
  EXPECT_THROW(svm.train(data.rows, data.labels, {"bottle", "bottle"}), pcl_grasp::ParameterError);
  EXPECT_THROW(svm.train(data.rows, data.labels, {"bottle", "unknown"}), pcl_grasp::ParameterError);
  EXPECT_THROW(svm.train(data.rows, data.labels, {"bottle", "../plate"}),
               pcl_grasp::ParameterError);
  EXPECT_THROW(svm.train(data.rows, {"bottle"}, {"bottle", "plate"}), pcl_grasp::InputError);
  SvmParameters bad;
  bad.C = -1.0;
  EXPECT_THROW(svm.train(data.rows, data.labels, {"bottle", "plate"}, bad),
               pcl_grasp::ParameterError);
  auto with_nan = data;
  with_nan.rows[2][5] = std::nanf("");
  EXPECT_THROW(svm.train(with_nan.rows, with_nan.labels, {"bottle", "plate"}),
               pcl_grasp::InputError);
}

// ---- generated household objects, our shape signature ----

namespace
{
struct ObjectSpec
{
  std::string kind;
  pcl_grasp::TriangleMesh mesh;
};

std::vector<ObjectSpec>
makeHouseholdObjects()
{
  namespace synthetic = pcl_grasp::synthetic;
  std::vector<ObjectSpec> objects;
  for (int i = 0; i < 10; ++i) {
    const float f = static_cast<float>(i) / 9.f;  // 0 .. 1 across the variants
    synthetic::MugParameters mug;
    mug.radius = 0.036f + 0.008f * f;
    mug.height = 0.085f + 0.02f * (1.f - f);
    mug.handle_height = mug.height * 0.5f;
    mug.segments = 48;
    objects.push_back({"mug", synthetic::makeMug(mug)});
  }
  for (int i = 0; i < 3; ++i) {
    const float f = static_cast<float>(i) / 2.f;
    synthetic::CupParameters cup;
    cup.top_radius = 0.037f + 0.006f * f;
    cup.height = 0.09f + 0.015f * f;
    cup.segments = 48;
    objects.push_back({"cup", synthetic::makeCup(cup)});
    synthetic::GlassParameters glass;
    glass.top_radius = 0.034f + 0.006f * f;
    glass.height = 0.12f + 0.02f * f;
    glass.segments = 48;
    objects.push_back({"glass", synthetic::makeGlass(glass)});
    synthetic::BottleParameters bottle;
    bottle.body_radius = 0.032f + 0.008f * f;
    bottle.body_height = 0.14f + 0.03f * f;
    bottle.segments = 48;
    objects.push_back({"bottle", synthetic::makeBottle(bottle)});
    synthetic::CanParameters can;
    can.radius = 0.03f + 0.005f * f;
    can.height = 0.11f + 0.02f * f;
    can.segments = 48;
    objects.push_back({"can", synthetic::makeCan(can)});
  }
  for (int i = 0; i < 5; ++i) {
    const float f = static_cast<float>(i) / 4.f;
    synthetic::BowlParameters bowl;
    bowl.top_radius = 0.07f + 0.015f * f;
    bowl.height = 0.05f + 0.015f * f;
    bowl.segments = 48;
    objects.push_back({"bowl", synthetic::makeBowl(bowl)});
    synthetic::PlateParameters plate;
    plate.radius = 0.11f + 0.03f * f;
    plate.well_radius = plate.radius * 0.65f;
    plate.height = 0.018f + 0.006f * f;
    plate.segments = 48;
    objects.push_back({"plate", synthetic::makePlate(plate)});
  }
  return objects;
}
}  // namespace

TEST(OneVsRestSvm, SeparatesGeneratedMugsBowlsAndBottles)
{
  const auto objects = makeHouseholdObjects();
  pcl_grasp::ShapeSignatureEstimator estimator;
  pcl_grasp_test::LabelledRows train;
  pcl_grasp_test::LabelledRows test;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    pcl_grasp::MeshSampler sampler;
    sampler.setInputMesh(std::make_shared<pcl_grasp::TriangleMesh>(objects[i].mesh));
    sampler.setParameters({2000, static_cast<std::uint32_t>(100 + i)});
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    sampler.sample(*cloud);
    pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
    pcl_grasp::UprightAlignment<pcl::PointXYZ>::Parameters alignment;
    alignment.normalize_yaw = true;
    align.setParameters(alignment);
    align.setInputCloud(cloud);
    pcl::PointCloud<pcl::PointXYZ> aligned;
    align.filter(aligned);
    auto& side = i % 2 == 0 ? train : test;
    side.rows.push_back(estimator.compute(aligned));
    side.labels.push_back(pcl_grasp::synthetic::objectClass(objects[i].kind));
  }
  OneVsRestSvm svm;
  svm.train(train.rows, train.labels, blobClasses());
  EXPECT_GE(accuracy(svm, test), 0.9);
  EXPECT_EQ(accuracy(svm, train), 1.0);
}
