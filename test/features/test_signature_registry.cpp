#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/concatenated_signature_estimator.h>
#include <pcl_grasp/features/esf_signature_estimator.h>
#include <pcl_grasp/features/shape_signature_estimator.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/features/vfh_signature_estimator.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

using pcl_grasp::makeSignatureEstimator;
using pcl_grasp::ParameterError;
using pcl_grasp::registerSignatureEstimator;
using pcl_grasp::SignatureEstimator;
using pcl_grasp::signatureEstimatorNames;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

namespace
{
/** An upright 0.1 m wide, 0.2 m tall cylinder. */
Cloud
cylinder()
{
  pcl_grasp::MeshSampler sampler;
  sampler.setInputMesh(
      std::make_shared<pcl_grasp::TriangleMesh>(pcl_grasp::synthetic::makeCylinder(0.05f, 0.2f)));
  sampler.setParameters({2000, 3});
  Cloud cloud;
  sampler.sample(cloud);
  return cloud;
}

/** Two values: the point count and a constant. */
class CountingEstimator : public SignatureEstimator
{
public:
  explicit CountingEstimator(float constant) : constant_(constant) {}
  std::string
  name() const override
  {
    return "counting";
  }
  std::vector<std::string>
  entryNames() const override
  {
    return {"count", "constant"};
  }
  std::string
  configuration() const override
  {
    return "counting(" + std::to_string(constant_) + ")";
  }
  std::vector<float>
  compute(const Cloud& cloud) override
  {
    return {static_cast<float>(cloud.size()), constant_};
  }

private:
  float constant_;
};

std::string
errorOf(const std::string& name)
{
  try {
    makeSignatureEstimator(name);
  }
  catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

std::vector<float>
slice(const std::vector<float>& v, std::size_t begin, std::size_t end)
{
  return std::vector<float>(v.begin() + begin, v.begin() + end);
}
}  // namespace

TEST(SignatureRegistry, NamesAreSortedAndContainTheBuiltIns)
{
  const auto names = signatureEstimatorNames();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const char* built_in : {"esf", "ours", "vfh"})
    EXPECT_NE(std::find(names.begin(), names.end(), built_in), names.end()) << built_in;
}

TEST(SignatureRegistry, BuiltInsHaveTheirNamesAndSizes)
{
  EXPECT_EQ(makeSignatureEstimator("ours")->size(), 14u);
  EXPECT_NE(std::dynamic_pointer_cast<pcl_grasp::ShapeSignatureEstimator>(
                makeSignatureEstimator("ours")),
            nullptr);
  EXPECT_EQ(makeSignatureEstimator("esf")->size(), 640u);
  EXPECT_EQ(makeSignatureEstimator("vfh")->size(), 308u);
  for (const char* name : {"ours", "esf", "vfh"})
    EXPECT_EQ(makeSignatureEstimator(name)->name(), name);
}

TEST(SignatureRegistry, EachCallGivesANewEstimator)
{
  EXPECT_NE(makeSignatureEstimator("vfh"), makeSignatureEstimator("vfh"));
}

TEST(SignatureRegistry, UnknownNameIsAnErrorListingTheKnownOnes)
{
  const std::string message = errorOf("no_such_signature");
  EXPECT_NE(message.find("no_such_signature"), std::string::npos) << message;
  for (const auto& known : signatureEstimatorNames())
    EXPECT_NE(message.find(known), std::string::npos) << known << " in " << message;
}

TEST(SignatureRegistry, UnknownPartOfAConcatenationIsAnErrorNamingIt)
{
  const std::string message = errorOf("ours+nope");
  EXPECT_NE(message.find("\"nope\""), std::string::npos) << message;
  EXPECT_NE(message.find("ours+nope"), std::string::npos) << message;
  EXPECT_NE(message.find("esf"), std::string::npos) << message;
}

TEST(SignatureRegistry, EmptyPartsAreErrors)
{
  for (const char* name : {"", "ours+", "+esf", "ours++esf"})
    EXPECT_THROW(makeSignatureEstimator(name), ParameterError) << name;
}

TEST(SignatureRegistry, OursPlusEsfConcatenatesNamesAndConfiguration)
{
  const auto both = makeSignatureEstimator("ours+esf");
  const auto ours = makeSignatureEstimator("ours"), esf = makeSignatureEstimator("esf");
  EXPECT_EQ(both->name(), "ours+esf");
  ASSERT_EQ(both->size(), 654u);
  auto expected_names = ours->entryNames();
  const auto esf_names = esf->entryNames();
  expected_names.insert(expected_names.end(), esf_names.begin(), esf_names.end());
  EXPECT_EQ(both->entryNames(), expected_names);
  EXPECT_EQ(both->configuration(), ours->configuration() + " + " + esf->configuration());
}

TEST(SignatureRegistry, OursPlusEsfComputesThePartsInOrder)
{
  const Cloud cloud = cylinder();
  const auto both = makeSignatureEstimator("ours+esf");
  const auto ours = makeSignatureEstimator("ours"), esf = makeSignatureEstimator("esf");
  const auto ours_values = ours->compute(cloud);
  // ESF reseeds rand() from the clock (seconds): compare only when the ESF values computed just
  // before and just after agree, i.e. all three calls drew the same triples.
  for (int attempt = 0; attempt < 3; ++attempt) {
    const auto before = esf->compute(cloud);
    const auto values = both->compute(cloud);
    const auto after = esf->compute(cloud);
    if (before != after)
      continue;
    ASSERT_EQ(values.size(), 654u);
    EXPECT_EQ(slice(values, 0, 14), ours_values);
    EXPECT_EQ(slice(values, 14, 654), before);
    return;
  }
  FAIL() << "ESF changed between calls three times in a row";
}

TEST(SignatureRegistry, VfhPlusOursComputesThePartsInOrder)
{
  const Cloud cloud = cylinder();
  const auto values = makeSignatureEstimator("vfh+ours")->compute(cloud);
  ASSERT_EQ(values.size(), 322u);
  EXPECT_EQ(slice(values, 0, 308), makeSignatureEstimator("vfh")->compute(cloud));
  EXPECT_EQ(slice(values, 308, 322), makeSignatureEstimator("ours")->compute(cloud));
}

TEST(SignatureRegistry, CustomRegisteredEstimatorIsReturned)
{
  registerSignatureEstimator("test_counting",
                             []() { return std::make_shared<CountingEstimator>(7.f); });
  const auto names = signatureEstimatorNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "test_counting"), names.end());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  Cloud cloud;
  cloud.resize(5);
  EXPECT_EQ(makeSignatureEstimator("test_counting")->compute(cloud),
            (std::vector<float>{5.f, 7.f}));
  const auto with_ours = makeSignatureEstimator("test_counting+ours");
  EXPECT_EQ(with_ours->size(), 16u);
  EXPECT_EQ(with_ours->entryNames().front(), "count");
}

TEST(SignatureRegistry, RegisteringAgainReplaces)
{
  registerSignatureEstimator("test_replaced",
                             []() { return std::make_shared<CountingEstimator>(1.f); });
  registerSignatureEstimator("test_replaced",
                             []() { return std::make_shared<CountingEstimator>(2.f); });
  EXPECT_EQ(makeSignatureEstimator("test_replaced")->compute(Cloud())[1], 2.f);
}

TEST(SignatureRegistry, NamesWithPlusOrEmptyAreRejected)
{
  auto factory = []() { return std::make_shared<CountingEstimator>(0.f); };
  EXPECT_THROW(registerSignatureEstimator("a+b", factory), ParameterError);
  EXPECT_THROW(registerSignatureEstimator("", factory), ParameterError);
  EXPECT_THROW(registerSignatureEstimator("no_factory", nullptr), ParameterError);
  const auto names = signatureEstimatorNames();
  EXPECT_EQ(std::find(names.begin(), names.end(), "a+b"), names.end());
}

TEST(ConcatenatedSignatureEstimator, NoPartsOrANullPartIsAParameterError)
{
  EXPECT_THROW(pcl_grasp::ConcatenatedSignatureEstimator({}), ParameterError);
  EXPECT_THROW(pcl_grasp::ConcatenatedSignatureEstimator(
                   {std::make_shared<CountingEstimator>(0.f), nullptr}),
               ParameterError);
}
