#include "../pipeline/pipeline_test_helpers.h"
#include "test_support.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/evaluation/grasp_evaluation.h>
#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/pipeline/file_classification.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/result_json.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace pcl_grasp;
using pcl_grasp_test::TempDir;
using pcl_grasp_test::writeFile;

namespace
{
GraspRecord
record(const std::string& true_class, const std::string& planned, GraspKind kind,
       ViewProtocol view, bool success, const std::string& reason = "", bool too_large = false)
{
  GraspRecord r;
  r.object = true_class + "_object";
  r.true_class = true_class;
  r.predicted_class = planned;
  r.planned_class = planned;
  r.kind = kind;
  r.view = view;
  r.success = success;
  r.reason = success ? "" : reason;
  r.too_large = too_large;
  r.strategy = "bottle_side";
  return r;
}

/** Eight records with known sets: see each line. */
GraspEvaluation
knownEvaluation()
{
  const auto full = ViewProtocol::full, partial = ViewProtocol::partial;
  GraspEvaluation e;
  e.records = {
      record("bottle", "bottle", GraspKind::classified, full, true),               // correct_fit
      record("bottle", "bottle", GraspKind::classified, full, false, "collision"),  // correct_fit
      record("mug", "mug", GraspKind::classified, full, true),                     // correct_fit
      record("mug", "bottle", GraspKind::classified, full, true),                  // misclassified
      record("bottle", "bottle", GraspKind::classified, full, false, "width", true),  // too_large
      record("plate", "plate", GraspKind::classified, partial, false, "antipodal"),  // correct_fit
      record("plate", "plate", GraspKind::baseline_centroid, partial, false, "collision"),
      record("other", "bottle", GraspKind::classified, partial, true),  // other
  };
  return e;
}

/** A folder with the small bundle, a pipeline.yaml, generated objects and their manifest. */
class GeneratedDataset
{
public:
  GeneratedDataset()
  {
    pcl_grasp_test::saveSmallBundle(dir_.file("model"));
    writeFile(dir_.file("pipeline.yaml"), pcl_grasp_test::standardConfigText());
    std::filesystem::create_directories(dir_.path() / "objects");
    manifest_ << "path\tlabel\tambiguous\tquality\tup\tR\tscale_to_m\tmetric\theight_m\twidth_m\t"
                 "dup_group\tsource\n";
  }

  void
  add(const std::string& name, const std::string& label, const TriangleMesh& mesh,
      bool metric = true)
  {
    const std::string relative = "objects/" + name + ".ply";
    io::writePlyMesh(dir_.file(relative), mesh);
    manifest_ << relative << '\t' << label << "\t0\tok\t+Z\t1,0,0,0,1,0,0,0,1\t1\t"
              << (metric ? 1 : 0) << "\t0\t0\t" << name << "\tgenerated\n";
    writeFile(manifestPath(), manifest_.str());
  }

  std::string
  manifestPath() const
  {
    return dir_.file("manifest.tsv");
  }

  PipelineConfig
  config() const
  {
    return loadPipelineConfig(dir_.file("pipeline.yaml"));
  }

private:
  TempDir dir_;
  std::ostringstream manifest_;
};

GraspEvaluationParameters
quickParameters(GraspClassSource classes)
{
  GraspEvaluationParameters parameters;
  parameters.classes = classes;
  parameters.views.full_points = 2000;
  parameters.views.partial_views = 1;
  return parameters;
}

/** A bottle-shaped can far wider than the gripper opens (85 mm). */
TriangleMesh
wideCan()
{
  synthetic::CanParameters can;
  can.radius = 0.06f;
  can.height = 0.12f;
  can.segments = 48;
  return synthetic::makeCan(can);
}

std::size_t
count(const GraspEvaluation& e, GraspKind kind, const std::string& object_suffix)
{
  std::size_t n = 0;
  for (const auto& r : e.records)
    if (r.kind == kind && r.object.size() >= object_suffix.size() &&
        r.object.compare(r.object.size() - object_suffix.size(), object_suffix.size(),
                         object_suffix) == 0)
      ++n;
  return n;
}
}  // namespace

TEST(GraspEvaluationSummary, SortsRecordsIntoTheReportsSets)
{
  const GraspEvaluationTables t = summarizeGraspEvaluation(knownEvaluation());
  EXPECT_EQ(t.full.correct_fit.all.n, 3u);
  EXPECT_EQ(t.full.correct_fit.all.successes, 2u);
  EXPECT_DOUBLE_EQ(t.full.correct_fit.all.rate(), 2.0 / 3.0);
  EXPECT_EQ(t.full.correct_fit.by_class.at("bottle").n, 2u);
  EXPECT_EQ(t.full.correct_fit.by_class.at("bottle").successes, 1u);
  EXPECT_EQ(t.full.correct_fit.by_class.at("mug").successes, 1u);
  EXPECT_EQ(t.full.correct_fit.by_reason.at("collision"), 1u);
  EXPECT_EQ(t.full.correct_fit.by_reason.size(), 1u);
  EXPECT_EQ(t.full.misclassified.all.n, 1u);
  EXPECT_EQ(t.full.misclassified.all.successes, 1u);
  EXPECT_EQ(t.full.misclassified.by_predicted.at("bottle").n, 1u);
  EXPECT_EQ(t.full.too_large.all.n, 1u);
  EXPECT_EQ(t.full.too_large.by_reason.at("width"), 1u);
  EXPECT_EQ(t.partial.correct_fit.all.n, 1u);
  EXPECT_EQ(t.partial.correct_fit.all.successes, 0u);
  EXPECT_EQ(t.partial.baseline_fit.all.n, 1u);
  EXPECT_EQ(t.partial.other.all.n, 1u);
  EXPECT_EQ(t.partial.other.all.successes, 1u);
  EXPECT_EQ(t.full.truth_fit.all.n, 0u);
  EXPECT_DOUBLE_EQ(t.full.truth_fit.all.rate(), 0.0);
}

TEST(GraspEvaluationJson, HasTheDocumentedKeysAndRates)
{
  std::istringstream in(graspEvaluationJson(knownEvaluation()));
  boost::property_tree::ptree json;
  ASSERT_NO_THROW(boost::property_tree::read_json(in, json));
  EXPECT_EQ(json.get<int>("full.n"), 3);
  EXPECT_NEAR(json.get<double>("full.success_rate"), 2.0 / 3.0, 1e-5);
  EXPECT_EQ(json.get<int>("full.by_class.bottle.n"), 2);
  EXPECT_EQ(json.get<int>("full.by_reason.collision"), 1);
  EXPECT_EQ(json.get<int>("partial.n"), 1);
  EXPECT_EQ(json.get<int>("partial.by_reason.antipodal"), 1);
  EXPECT_EQ(json.get<int>("baseline_centroid.partial.n"), 1);
  EXPECT_EQ(json.get<int>("baseline_centroid.partial.by_reason.collision"), 1);
  EXPECT_EQ(json.get<int>("misclassified.full.n"), 1);
  EXPECT_EQ(json.get<int>("too_large.full.n"), 1);
  EXPECT_EQ(json.get<int>("other.classified.partial.successes"), 1);
  EXPECT_TRUE(json.get_child_optional("truth.full.by_class"));
  EXPECT_EQ(json.get_child("records").size(), 8u);
  std::istringstream without(graspEvaluationJson(knownEvaluation(), false));
  boost::property_tree::read_json(without, json);
  EXPECT_FALSE(json.get_child_optional("records"));
}

TEST(NarrowestHorizontalWidth, IsTheShortSideOfATurnedBox)
{
  synthetic::BoxParameters box;
  box.size_x = 0.06f;
  box.size_y = 0.1f;
  box.size_z = 0.16f;
  TriangleMesh mesh = synthetic::makeBox(box);
  mesh.transform(Eigen::Affine3f(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ())));
  Eigen::Vector3f lo, hi;
  mesh.getBounds(lo, hi);
  // 1-degree steps: within 0.1 * sin(0.5 deg) ~ 0.9 mm of the exact caliper width.
  EXPECT_NEAR(narrowestHorizontalWidth(mesh, 0.5f * (lo.z() + hi.z()), 0.01f), 0.06, 1e-3);
  EXPECT_EQ(narrowestHorizontalWidth(mesh, hi.z() + 1.f, 0.01f), 0.0);
}

TEST(GraspEvaluator, CountsOnlyWideSideGraspedBodiesAsTooLarge)
{
  GraspEvaluator evaluator(GripperModel{}, GraspQuality::Parameters{});
  evaluator.setObject(wideCan(), "can", "bottle");
  EXPECT_NEAR(evaluator.getObject().side_width_m, 0.12, 1e-3);
  EXPECT_TRUE(evaluator.getObject().too_large);
  evaluator.setObject(wideCan(), "can", "mug");  // a mug is grasped at its handle
  EXPECT_FALSE(evaluator.getObject().too_large);
  evaluator.setObject(pcl_grasp_test::bottleMesh(0.035f), "bottle", "bottle");
  EXPECT_NEAR(evaluator.getObject().side_width_m, 0.07, 1e-3);
  EXPECT_FALSE(evaluator.getObject().too_large);
}

TEST(EvaluateGrasps, TruthClassesGraspTheGeneratedObjectsAndSetTheWideCanApart)
{
  GeneratedDataset data;
  data.add("mug", "mug", pcl_grasp_test::mugMesh());
  data.add("bottle", "bottle", pcl_grasp_test::bottleMesh());
  data.add("bowl", "plate", pcl_grasp_test::bowlMesh());
  data.add("wide_can", "bottle", wideCan());
  data.add("unsized", "bottle", pcl_grasp_test::bottleMesh(), false);  // metric 0: left out
  const GraspEvaluation e =
      evaluateGrasps(data.manifestPath(), data.config(), quickParameters(GraspClassSource::truth));
  ASSERT_EQ(e.objects.size(), 4u);
  // 4 objects x (1 full + 1 partial view) x (classified, truth, baseline).
  ASSERT_EQ(e.records.size(), 24u);
  EXPECT_EQ(count(e, GraspKind::truth, "unsized.ply"), 0u);
  EXPECT_TRUE(e.objects[3].too_large);

  const GraspEvaluationTables t = summarizeGraspEvaluation(e);
  EXPECT_EQ(t.full.correct_fit.all.n, 3u);
  EXPECT_EQ(t.partial.correct_fit.all.n, 3u);
  EXPECT_EQ(t.full.misclassified.all.n, 0u);
  EXPECT_EQ(t.full.too_large.all.n, 1u);
  EXPECT_EQ(t.full.too_large.all.successes, 0u);
  EXPECT_EQ(t.full.truth_fit.all.n, 3u);
  EXPECT_EQ(t.full.baseline_fit.all.n, 3u);
  // The class-aware strategies hold every generated object in its full view; the centroid side
  // grasp cannot close on the 15 cm bowl.
  EXPECT_EQ(t.full.correct_fit.all.successes, 3u);
  EXPECT_EQ(t.full.baseline_fit.by_class.at("plate").successes, 0u);
}

namespace
{
void
addThreeKinds(GeneratedDataset& data)
{
  data.add("mug", "mug", pcl_grasp_test::mugMesh());
  data.add("bottle", "bottle", pcl_grasp_test::bottleMesh());
  data.add("bowl", "plate", pcl_grasp_test::bowlMesh());
}

void
expectSameRecords(const GraspEvaluation& a, const GraspEvaluation& b, float tolerance)
{
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t i = 0; i < a.records.size(); ++i) {
    SCOPED_TRACE(a.records[i].object + " " + toString(a.records[i].kind));
    EXPECT_EQ(a.records[i].predicted_class, b.records[i].predicted_class);
    EXPECT_EQ(a.records[i].strategy, b.records[i].strategy);
    EXPECT_EQ(a.records[i].success, b.records[i].success);
    EXPECT_TRUE(a.records[i].grasp.position.isApprox(b.records[i].grasp.position, tolerance));
    EXPECT_NEAR(a.records[i].grasp.width, b.records[i].grasp.width, tolerance);
  }
}
}  // namespace

TEST(EvaluateGrasps, ViewsThroughPcdFilesGiveTheInMemoryGrasps)
{
  GeneratedDataset data;
  addThreeKinds(data);
  TempDir views;
  GraspEvaluationParameters parameters = quickParameters(GraspClassSource::model);
  const GraspEvaluation in_memory = evaluateGrasps(data.manifestPath(), data.config(), parameters);
  parameters.through_files_folder = views.path().string();
  const GraspEvaluation through_files =
      evaluateGrasps(data.manifestPath(), data.config(), parameters);
  // One file per view, the partial view's camera in its VIEWPOINT (printed to 6 digits).
  const std::string partial = views.file("objects_bottle.ply_partial0.pcd");
  ASSERT_TRUE(std::filesystem::exists(partial));
  EXPECT_TRUE(std::filesystem::exists(views.file("objects_mug.ply_full0.pcd")));
  expectSameRecords(in_memory, through_files, 1e-4f);
}

TEST(EvaluateGrasps, ChecksTheClassifiedGraspsAnAppPrintedForTheViewFiles)
{
  GeneratedDataset data;
  addThreeKinds(data);
  TempDir views;
  GraspEvaluationParameters parameters = quickParameters(GraspClassSource::model);
  parameters.through_files_folder = views.path().string();
  const GraspEvaluation run = evaluateGrasps(data.manifestPath(), data.config(), parameters);

  // The lines an app prints for the view files: the in-process results, except that the
  // bottle's partial view is said to be a plate with no grasp.
  Pipeline<pcl::PointXYZ> pipeline(data.config());
  std::string lines;
  for (const auto& entry : std::filesystem::directory_iterator(views.path())) {
    const std::string file = entry.path().string();
    PipelineResult result = classifyFile(pipeline, file, io::LoadOptions{}).result;
    if (entry.path().filename() == "objects_bottle.ply_partial0.pcd") {
      result.label = "plate";
      result.has_grasp = false;
    }
    lines += resultJson(result, {file, "", SensorOriginSource::file}) + "\n";
  }
  writeFile(views.file("classified.jsonl"), lines);
  parameters.classified_results = views.file("classified.jsonl");
  const GraspEvaluation checked = evaluateGrasps(data.manifestPath(), data.config(), parameters);
  EXPECT_EQ(checked.app_views, 6u);
  EXPECT_EQ(checked.app_views_agreeing, 5u);
  ASSERT_EQ(checked.records.size(), run.records.size());
  for (std::size_t i = 0; i < run.records.size(); ++i) {
    const GraspRecord& r = checked.records[i];
    if (r.kind != GraspKind::classified)
      continue;
    if (r.object == "objects/bottle.ply" && r.view == ViewProtocol::partial) {
      EXPECT_EQ(r.predicted_class, "plate");
      EXPECT_EQ(r.reason, "no_grasp");
    }
    else {
      EXPECT_EQ(r.predicted_class, run.records[i].predicted_class);
      EXPECT_EQ(r.success, run.records[i].success);
    }
  }
  // The app's classes are the bundle's: with cv folds the check would compare other classes.
  parameters.classes = GraspClassSource::cv;
  EXPECT_THROW(parameters.validate(), ParameterError);
}

TEST(EvaluateGrasps, RejectsAManifestWithoutMetricObjects)
{
  GeneratedDataset data;
  data.add("unsized", "bottle", pcl_grasp_test::bottleMesh(), false);
  EXPECT_THROW(
      evaluateGrasps(data.manifestPath(), data.config(), quickParameters(GraspClassSource::model)),
      InputError);
}

TEST(GraspClassSource, ParsesItsNamesAndRejectsOthers)
{
  EXPECT_EQ(parseGraspClassSource("cv"), GraspClassSource::cv);
  EXPECT_EQ(parseGraspClassSource("model"), GraspClassSource::model);
  EXPECT_EQ(parseGraspClassSource("truth"), GraspClassSource::truth);
  EXPECT_THROW(parseGraspClassSource("oracle"), ParameterError);
}
