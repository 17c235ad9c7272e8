// Trains a model bundle (one-vs-rest SVMs + scaling + signature configuration) from a dataset
// manifest, choosing C, gamma and degree by k-fold cross-validation over dup groups.
#include "app_main.h"
#include "progress_bar.h"
#include "rejection_option.h"
#include "view_options.h"

#include <pcl_grasp/classifiers/dataset_split.h>
#include <pcl_grasp/classifiers/dataset_views.h>
#include <pcl_grasp/classifiers/evaluation_protocol.h>
#include <pcl_grasp/classifiers/handle_visibility.h>
#include <pcl_grasp/classifiers/model_bundle.h>
#include <pcl_grasp/classifiers/real_data_protocol.h>
#include <pcl_grasp/classifiers/rejection_calibration.h>
#include <pcl_grasp/classifiers/synthetic_training_set.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/signature_estimator.h>

#include <boost/algorithm/string.hpp>
#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace po = boost::program_options;
using namespace pcl_grasp;

int
main(int argc, char** argv)
{
  return pcl_grasp_apps::runApp("pcl_grasp_train", [&]() {
    std::string manifest_path, output, signature_name, kernel_name, views_text;
    std::vector<std::string> real_paths;
    ViewProtocolParameters view_parameters;
    ViewPreprocessing preprocessing;
    SvmParameters parameters;
    std::size_t folds = 4, synthetic_other_per_kind = 0;
    std::string rejection_text = "-inf";
    unsigned seed = 1;
    bool no_grid = false, with_other = false, quiet = false;
    view_parameters.partial_views = 8;
    po::options_description options(
        "Usage: pcl_grasp_train [--manifest PATH] -o FOLDER [options]\n"
        "Trains the one-vs-rest SVM classifier (bottle, plate, mug) on the objects of a dataset "
        "manifest and writes a model bundle");
    options.add_options()("help,h", "show this help")(
        "manifest", po::value(&manifest_path)->default_value("../shared/datasets/manifest.tsv"),
        "dataset manifest.tsv (paths relative to its folder)")(
        "output,o", po::value(&output)->required(), "bundle folder to write")(
        "signature", po::value(&signature_name)->default_value("ours"),
        "signature registry name (ours, esf, vfh, ours+esf, ...)")(
        "kernel", po::value(&kernel_name)->default_value("quadratic"), "linear, quadratic or rbf")(
        "views", po::value(&views_text)->default_value("full,partial"),
        "training views: full, partial or both")(
        "folds", po::value(&folds)->default_value(folds), "k of the cross-validation")(
        "seed", po::value(&seed)->default_value(seed), "seed of the folds")(
        "no-grid", po::bool_switch(&no_grid), "train with --C, --gamma, --degree as given")(
        "C", po::value(&parameters.C)->default_value(parameters.C), "SVM C without grid")(
        "gamma", po::value(&parameters.gamma)->default_value(parameters.gamma),
        "kernel gamma without grid (0: 1 / number of features)")(
        "degree", po::value(&parameters.degree)->default_value(parameters.degree),
        "quadratic kernel degree without grid")(
        "probability", po::bool_switch(&parameters.probability), "also fit Platt probabilities")(
        "other", po::bool_switch(&with_other),
        "add the manifest's 'other' objects as negatives of every SVM")(
        "rejection-margin", po::value(&rejection_text)->default_value(rejection_text),
        "predict 'unknown' when every margin is below this (-inf: never; auto: the margin of the "
        "best balanced accuracy of known and other views in the cross-validation, with --other)")(
        "synthetic-other", po::value(&synthetic_other_per_kind)->default_value(0),
        "with --other: also train on this many generated balls, ellipsoids, boxes and bars of "
        "each kind as 'other'")(
        "real", po::value(&real_paths)->composing(),
        "also train on the scorable views of this real-data manifest (real_segments/ or "
        "real_views/ manifest.tsv; repeatable): not ambiguous, no hidden-handle mug, 'other' only "
        "with --other; each physical instance is one group of the cross-validation")(
        "quiet,q", po::bool_switch(&quiet), "no progress bar");
    pcl_grasp_apps::addViewOptions(options, view_parameters, preprocessing);
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help")) {
      std::cout << options << std::endl;
      return 0;
    }
    po::notify(vm);
    const pcl_grasp_apps::RejectionOption rejection =
        pcl_grasp_apps::parseRejectionOption(rejection_text);
    if (rejection.calibrate && !with_other)
      throw ParameterError("--rejection-margin auto needs --other (it is chosen on other objects)");
    parameters.rejection_margin = rejection.margin;
    parameters.kernel = kernelFromName(kernel_name);
    parameters.seed = seed;
    parameters.validate();
    const auto signature = makeSignatureEstimator(signature_name);
    std::vector<std::string> view_names;
    boost::split(view_names, views_text, boost::is_any_of(","));
    std::vector<ViewProtocol> view_kinds;
    for (const auto& name : view_names)
      view_kinds.push_back(parseViewProtocol(name));

    const std::vector<std::string> classes = {"bottle", "plate", "mug"};
    std::vector<std::string> labels_used = classes;
    if (with_other)
      labels_used.push_back("other");
    const auto objects = scorableForClasses(readManifest(manifest_path), labels_used);
    if (objects.empty())
      throw InputError(manifest_path + ": no scorable objects of the classes bottle, plate, mug");

    const auto started = std::chrono::steady_clock::now();
    pcl_grasp_apps::ProgressBar bar(!quiet);
    FeatureTable table;
    std::size_t skipped_views = 0, hidden_handle_views = 0;
    for (const auto kind : view_kinds) {
      const std::string label = std::string(toString(kind)) + " views";
      DatasetViews views = makeDatasetViews(
          objects, kind, view_parameters,
          [&](std::size_t d, std::size_t t) { bar.update(label, d, t); });
      // A mug view that does not show the handle is no example of a mug.
      for (std::size_t i = 0; i < objects.size() && kind == ViewProtocol::partial; ++i) {
        if (objects[i].label != "mug" || views.views[i].empty())
          continue;
        const auto visible =
            handleVisibleInViews(loadUprightMesh(objects[i]), views.views[i], views.poses[i]);
        std::vector<pcl::PointCloud<pcl::PointXYZ>> shown;
        for (std::size_t v = 0; v < visible.size(); ++v)
          if (visible[v])
            shown.push_back(std::move(views.views[i][v]));
          else
            ++hidden_handle_views;
        views.views[i] = std::move(shown);
      }
      for (const auto& failure : views.failures)
        std::cerr << "pcl_grasp_train: warning: " << failure << '\n';
      skipped_views += views.skipped_views;
      FeatureTable part =
          computeFeatureTable(views.views, manifestLabels(objects), manifestNames(objects),
                              *signature, preprocessing);
      for (const auto& failure : part.failures)
        std::cerr << "pcl_grasp_train: warning: " << failure << '\n';
      table.append(part);
    }
    // Generated "other" objects always train: their object indices follow the manifest's, so no
    // cross-validation fold tests them.
    const auto generated =
        with_other ? makeSyntheticOtherObjects(synthetic_other_per_kind, view_parameters.seed)
                   : std::vector<LabelledMesh>{};
    std::vector<std::string> generated_names, generated_labels;
    for (const auto& object : generated) {
      generated_names.push_back(object.name);
      generated_labels.push_back(object.label);
    }
    for (const auto kind : view_kinds) {
      FeatureTable part =
          computeFeatureTable(makeSyntheticViews(generated, kind, view_parameters).views,
                              generated_labels, generated_names, *signature, preprocessing);
      for (auto& o : part.object)
        o += objects.size();
      table.append(part);
    }

    std::vector<RealSegmentEntry> real_entries;
    for (const auto& path : real_paths) {
      const auto entries = readRealSegmentManifest(path);
      real_entries.insert(real_entries.end(), entries.begin(), entries.end());
    }
    const RealViewRows real = computeRealViewRows(
        real_entries, *signature, preprocessing, {},
        [&](std::size_t d, std::size_t t) { bar.update("real views", d, t); });
    for (const auto& failure : real.failures)
      std::cerr << "pcl_grasp_train: warning: " << failure << '\n';
    ExperimentData meshes;
    meshes.entries = objects;
    meshes.full = table;
    RealDataSpec real_spec;
    real_spec.classes = classes;
    real_spec.with_other = with_other;
    table = realTrainingTable(meshes, real, real_spec, "");
    const std::size_t real_rows = table.rows.size() - meshes.full.rows.size();

    std::vector<std::size_t> every = table.object;
    std::sort(every.begin(), every.end());
    every.erase(std::unique(every.begin(), every.end()), every.end());
    const auto cv_folds = objectAndInstanceFolds(meshes, real, table, folds, seed);
    double cv_accuracy = 0.0;
    if (!no_grid)
      parameters = gridSearch(table, every, cv_folds, classes, parameters, ParameterGrid{},
                              &cv_accuracy, [&](std::size_t d, std::size_t t) {
                                bar.update("grid search", d, t);
                              });
    RejectionCalibration calibration;
    if (rejection.calibrate) {
      calibration = calibrateRejectionMargin(table, table, every, cv_folds, classes, parameters);
      parameters.rejection_margin = calibration.margin;
    }
    const EvaluationResult cv =
        evaluateFolds(table, table, every, cv_folds, classes, parameters);
    cv_accuracy = cv.accuracy;

    OneVsRestSvm svm;
    svm.train(table.rows, table.labels, classes, parameters);

    std::map<std::string, std::size_t> counts;
    for (const auto& e : objects)
      ++counts[e.label];
    std::ostringstream count_text, per_class;
    for (const auto& [label, n] : counts)
      count_text << (count_text.tellp() > 0 ? ", " : "") << label << ' ' << n;
    for (std::size_t c = 0; c < classes.size(); ++c)
      per_class << (c ? ", " : "") << classes[c] << " F1 " << std::fixed << std::setprecision(3)
                << cv.per_class[c].f1;
    const std::time_t now = std::time(nullptr);
    char date[32];
    std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    std::ostringstream command;
    for (int i = 0; i < argc; ++i)
      command << (i ? " " : "") << argv[i];
    std::map<std::string, std::string> metadata = {
        {"signature", signature_name},
        {"classes", "bottle,plate,mug"},
        {"manifest", manifest_path},
        {"objects", count_text.str()},
        {"views", views_text},
        {"rows", std::to_string(table.rows.size())},
        {"real_rows", std::to_string(real_rows)},
        {"full_points", std::to_string(view_parameters.full_points)},
        {"partial_views", std::to_string(view_parameters.partial_views)},
        {"view_seed", std::to_string(view_parameters.seed)},
        {"renderers", toString(view_parameters.renderers)},
        {"noise_scale", std::to_string(view_parameters.min_noise_scale) + "," +
                            std::to_string(view_parameters.max_noise_scale)},
        {"elevation_deg", std::to_string(view_parameters.min_elevation_deg) + "," +
                              std::to_string(view_parameters.max_elevation_deg)},
        {"max_incidence_deg", std::to_string(view_parameters.max_incidence_deg)},
        {"edge_shadow", std::to_string(view_parameters.edge_shadow_px) + " px, " +
                            std::to_string(view_parameters.edge_jump_m) + " m"},
        {"min_height_m", std::to_string(view_parameters.min_height_m)},
        {"artefact_fraction", std::to_string(view_parameters.artefact_fraction)},
        {"skipped_views", std::to_string(skipped_views)},
        {"hidden_handle_views_left_out", std::to_string(hidden_handle_views)},
        {"preprocessing", preprocessing.toString()},
        {"cv", std::to_string(folds) + "-fold stratified over dup groups, seed " +
                   std::to_string(seed)},
        {"cv_accuracy", std::to_string(cv_accuracy)},
        {"cv_per_class", per_class.str()},
        {"parameters", parameters.toString()},
        {"generated_other", std::to_string(generated.size())},
        {"trained", date},
        {"command", command.str()}};
    if (!real_paths.empty())
      metadata["real"] = boost::algorithm::join(real_paths, ",");
    if (rejection.calibrate) {
      std::ostringstream text;
      text << std::setprecision(4) << "margin " << calibration.margin
           << " chosen on the cross-validation's " << calibration.known_views << " known and "
           << calibration.other_views << " other views: known right " << calibration.known_accuracy
           << ", other rejected " << calibration.other_rejection << ", balanced "
           << calibration.balanced_accuracy;
      metadata["rejection_calibration"] = text.str();
    }
    saveBundle(output, svm, signature->configuration(), signature->size(), metadata);

    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::cout << "pcl_grasp_train: " << output << ": signature " << signature_name << ", "
              << objects.size() << " objects (" << count_text.str() << "), " << table.rows.size()
              << " views (" << real_rows << " real), " << parameters.toString() << "\n"
              << "  " << folds << "-fold CV accuracy " << std::fixed << std::setprecision(1)
              << 100.0 * cv_accuracy << "% (" << per_class.str() << "), " << std::setprecision(0)
              << seconds << " s\n";
    return 0;
  });
}
