#include <pcl_grasp/classifiers/one_vs_rest_svm.h>
#include <pcl_grasp/core/errors.h>

#include "libsvm_model_file.h"
#include "text_format.h"

#include <libsvm/svm.h>

#include <algorithm>
#include <clocale>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

namespace pcl_grasp
{
namespace
{
constexpr const char* kParametersHeader = "pcl_grasp_one_vs_rest_svm";
constexpr std::size_t kMaxParametersBytes = 1u << 20;
constexpr std::size_t kMaxModelBytes = 512u << 20;

void
discardLibsvmOutput(const char*)
{
}

/** libsvm's file functions switch the whole process to the "C" locale and back; this makes sure
 * the caller's locale is what it was, whatever libsvm does on its error paths. */
class LocaleGuard
{
public:
  LocaleGuard()
  {
    const char* current = std::setlocale(LC_ALL, nullptr);
    saved_ = current ? current : "C";
  }
  ~LocaleGuard() { std::setlocale(LC_ALL, saved_.c_str()); }
  LocaleGuard(const LocaleGuard&) = delete;
  LocaleGuard&
  operator=(const LocaleGuard&) = delete;

private:
  std::string saved_;
};

/** Class names become file names, so only a safe alphabet. Returns the problem, or "". */
std::string
classNameProblem(const std::string& name)
{
  if (name.empty())
    return "an empty class name";
  if (name.size() > 64)
    return "class name '" + name.substr(0, 64) + "...' longer than 64 characters";
  if (name == kUnknownLabel)
    return "class name '" + name + "' is reserved for rejected objects";
  for (const char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
          c == '_' || c == '-'))
      return "class name '" + name + "' has a character other than letters, digits, '_', '-'";
  return "";
}

std::string
classesProblem(const std::vector<std::string>& classes)
{
  if (classes.size() < 2)
    return "needs at least two classes, got " + std::to_string(classes.size());
  std::set<std::string> unique;
  for (const auto& name : classes) {
    const std::string problem = classNameProblem(name);
    if (!problem.empty())
      return problem;
    if (!unique.insert(name).second)
      return "class '" + name + "' given twice";
  }
  return "";
}

int
libsvmKernel(SvmParameters::Kernel kernel)
{
  switch (kernel) {
  case SvmParameters::Kernel::linear:
    return LINEAR;
  case SvmParameters::Kernel::quadratic:
    return POLY;
  case SvmParameters::Kernel::rbf:
    return RBF;
  }
  return LINEAR;
}

const char*
libsvmKernelName(SvmParameters::Kernel kernel)
{
  switch (kernel) {
  case SvmParameters::Kernel::linear:
    return "linear";
  case SvmParameters::Kernel::quadratic:
    return "polynomial";
  case SvmParameters::Kernel::rbf:
    return "rbf";
  }
  return "linear";
}

/** +1 if libsvm's first label is +1 (its decision value then already means "this class"). */
double
orientation(const svm_model* model)
{
  int labels[2] = {0, 0};
  svm_get_labels(model, labels);
  return labels[0] == 1 ? 1.0 : -1.0;
}

std::filesystem::path
modelPath(const std::string& folder, const std::string& name)
{
  return std::filesystem::path(folder) / (name + OneVsRestSvm::kModelExtension);
}

}  // namespace

struct OneVsRestSvm::Impl
{
  std::vector<std::string> classes;
  SvmParameters parameters;
  FeatureScaling scaling;
  // libsvm's trained models point into the training nodes: they live exactly as long as the models.
  std::vector<svm_node> x_space;
  std::vector<svm_node*> x;
  std::vector<std::vector<double>> y;
  std::vector<svm_problem> problems;
  std::vector<svm_model*> models;
  std::vector<double> signs;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl&
  operator=(const Impl&) = delete;
  ~Impl()
  {
    for (auto& model : models)
      svm_free_and_destroy_model(&model);
  }

  std::vector<svm_node>
  nodes(const std::vector<float>& row) const
  {
    const std::vector<double> scaled = scaling.apply(row);
    std::vector<svm_node> result(scaled.size() + 1);
    for (std::size_t j = 0; j < scaled.size(); ++j)
      result[j] = {static_cast<int>(j + 1), scaled[j]};
    result.back() = {-1, 0.0};
    return result;
  }

  std::vector<double>
  margins(const std::vector<svm_node>& x) const
  {
    std::vector<double> result(models.size(), 0.0);
    for (std::size_t c = 0; c < models.size(); ++c) {
      double value = 0.0;
      svm_predict_values(models[c], x.data(), &value);
      result[c] = signs[c] * value;
    }
    return result;
  }
};

OneVsRestSvm::OneVsRestSvm() = default;
OneVsRestSvm::~OneVsRestSvm() = default;
OneVsRestSvm::OneVsRestSvm(OneVsRestSvm&&) noexcept = default;
OneVsRestSvm&
OneVsRestSvm::operator=(OneVsRestSvm&&) noexcept = default;

void
OneVsRestSvm::train(const std::vector<std::vector<float>>& rows,
                    const std::vector<std::string>& labels,
                    const std::vector<std::string>& classes, const SvmParameters& parameters)
{
  const std::string name = std::string(getClassName()) + "::train";
  parameters.validate();
  const std::string classes_problem = classesProblem(classes);
  if (!classes_problem.empty())
    throw ParameterError(name + ": " + classes_problem);
  if (labels.size() != rows.size())
    throw InputError(name + ": " + std::to_string(rows.size()) + " rows but " +
                     std::to_string(labels.size()) + " labels");

  auto impl = std::make_unique<Impl>();
  impl->classes = classes;
  impl->parameters = parameters;
  impl->scaling.fit(rows);  // InputError for no rows, ragged rows, non-finite values
  const std::size_t columns = impl->scaling.size();
  if (columns > static_cast<std::size_t>(std::numeric_limits<int>::max() - 1) ||
      rows.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw InputError(name + ": too many rows or columns for libsvm");

  impl->x_space.reserve(rows.size() * (columns + 1));
  for (const auto& row : rows) {
    const auto row_nodes = impl->nodes(row);
    impl->x_space.insert(impl->x_space.end(), row_nodes.begin(), row_nodes.end());
  }
  for (std::size_t i = 0; i < rows.size(); ++i)
    impl->x.push_back(&impl->x_space[i * (columns + 1)]);

  svm_set_print_string_function(&discardLibsvmOutput);
  impl->y.resize(classes.size());
  impl->problems.resize(classes.size());
  for (std::size_t c = 0; c < classes.size(); ++c) {
    auto& y = impl->y[c];
    y.resize(rows.size());
    std::size_t positives = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      y[i] = labels[i] == classes[c] ? 1.0 : -1.0;
      positives += y[i] > 0 ? 1 : 0;
    }
    const std::size_t negatives = rows.size() - positives;
    if (positives == 0)
      throw ParameterError(name + ": class '" + classes[c] + "' has no positive (training) row");
    if (negatives == 0)
      throw ParameterError(name + ": class '" + classes[c] + "' has no negative row");

    svm_problem& problem = impl->problems[c];
    problem.l = static_cast<int>(rows.size());
    problem.y = y.data();
    problem.x = impl->x.data();

    int weight_labels[2] = {1, -1};
    double weights[2] = {static_cast<double>(negatives) / static_cast<double>(positives), 1.0};
    svm_parameter param{};
    param.svm_type = C_SVC;
    param.kernel_type = libsvmKernel(parameters.kernel);
    param.degree = parameters.degree;
    param.gamma = parameters.gamma > 0.0 ? parameters.gamma : 1.0 / static_cast<double>(columns);
    param.coef0 = parameters.coef0;
    param.cache_size = 100.0;
    param.eps = 1e-3;
    param.C = parameters.C;
    param.nr_weight = parameters.class_weights ? 2 : 0;
    param.weight_label = parameters.class_weights ? weight_labels : nullptr;
    param.weight = parameters.class_weights ? weights : nullptr;
    param.nu = 0.5;
    param.p = 0.1;
    param.shrinking = 1;
    param.probability = parameters.probability ? 1 : 0;
    if (const char* problem_text = svm_check_parameter(&problem, &param))
      throw ParameterError(name + ": libsvm rejects the parameters for class '" + classes[c] +
                           "': " + problem_text);
    // libsvm draws the probability CV folds with rand(): seeding per SVM makes each reproducible.
    std::srand(parameters.seed);
    svm_model* model = svm_train(&problem, &param);
    if (!model)
      throw ParameterError(name + ": libsvm failed to train class '" + classes[c] + "'");
    // The model copied param, whose weight arrays are about to go out of scope.
    model->param.nr_weight = 0;
    model->param.weight_label = nullptr;
    model->param.weight = nullptr;
    impl->models.push_back(model);
    impl->signs.push_back(orientation(model));
  }
  impl_ = std::move(impl);
}

bool
OneVsRestSvm::isTrained() const
{
  return impl_ != nullptr;
}

std::vector<double>
OneVsRestSvm::decisionValues(const std::vector<float>& row) const
{
  if (!impl_)
    throw ModelError(std::string(getClassName()) + ": predict before train or load");
  return impl_->margins(impl_->nodes(row));
}

Prediction
OneVsRestSvm::predict(const std::vector<float>& row) const
{
  if (!impl_)
    throw ModelError(std::string(getClassName()) + ": predict before train or load");
  const auto x = impl_->nodes(row);
  Prediction prediction =
      decideClass(impl_->margins(x), impl_->classes, impl_->parameters.rejection_margin);
  if (impl_->parameters.probability) {
    for (std::size_t c = 0; c < impl_->models.size(); ++c) {
      // Estimates come in the model's label order, like the decision value.
      double estimates[2] = {0.0, 0.0};
      svm_predict_probability(impl_->models[c], x.data(), estimates);
      prediction.probabilities.push_back(impl_->signs[c] > 0 ? estimates[0] : estimates[1]);
    }
  }
  return prediction;
}

const std::vector<std::string>&
OneVsRestSvm::classes() const
{
  static const std::vector<std::string> none;
  return impl_ ? impl_->classes : none;
}

const SvmParameters&
OneVsRestSvm::parameters() const
{
  static const SvmParameters defaults;
  return impl_ ? impl_->parameters : defaults;
}

void
OneVsRestSvm::setRejectionMargin(double rejection_margin)
{
  if (!impl_)
    throw ModelError(std::string(getClassName()) + "::setRejectionMargin: before train or load");
  SvmParameters changed = impl_->parameters;
  changed.rejection_margin = rejection_margin;
  changed.validate();
  impl_->parameters = changed;
}

const FeatureScaling&
OneVsRestSvm::scaling() const
{
  static const FeatureScaling none;
  return impl_ ? impl_->scaling : none;
}

std::size_t
OneVsRestSvm::numFeatures() const
{
  return impl_ ? impl_->scaling.size() : 0;
}

void
OneVsRestSvm::save(const std::string& folder) const
{
  const std::string name = std::string(getClassName()) + "::save";
  if (!impl_)
    throw ModelError(name + ": nothing trained or loaded");
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder))
    throw ModelError(name + ": cannot create folder " + folder +
                     (error ? ": " + error.message() : std::string()));
  for (std::size_t c = 0; c < impl_->models.size(); ++c) {
    const std::string path = modelPath(folder, impl_->classes[c]).string();
    int status = 0;
    {
      LocaleGuard guard;
      status = svm_save_model(path.c_str(), impl_->models[c]);
    }
    if (status != 0)
      throw ModelError(name + ": cannot write model file " + path);
  }
  impl_->scaling.save((std::filesystem::path(folder) / kScalingFile).string());
  std::string text = std::string(kParametersHeader) + " 1\nclasses";
  for (const auto& class_name : impl_->classes)
    text += " " + class_name;
  text += "\nparameters " + impl_->parameters.toString() + "\n";
  detail::writeModelFile((std::filesystem::path(folder) / kParametersFile).string(),
                         "parameters file", text);
}

void
OneVsRestSvm::load(const std::string& folder)
{
  const std::string parameters_path = (std::filesystem::path(folder) / kParametersFile).string();
  const auto lines = detail::splitLines(
      detail::readModelFile(parameters_path, "parameters file", kMaxParametersBytes));
  const std::string where = "parameters file " + parameters_path;
  std::vector<std::vector<std::string>> content;
  for (const auto& line : lines) {
    auto tokens = detail::splitWhitespace(line);
    if (!tokens.empty())
      content.push_back(std::move(tokens));
  }
  if (content.size() != 3 || content[0].size() != 2 || content[0][0] != kParametersHeader ||
      content[0][1] != "1" || content[1][0] != "classes" || content[2][0] != "parameters")
    throw ModelError(where + ": not '" + kParametersHeader +
                     " 1', 'classes ...', 'parameters ...' lines");
  auto impl = std::make_unique<Impl>();
  impl->classes.assign(content[1].begin() + 1, content[1].end());
  const std::string classes_problem = classesProblem(impl->classes);
  if (!classes_problem.empty())
    throw ModelError(where + ": " + classes_problem);
  std::string parameters_text;
  for (std::size_t t = 1; t < content[2].size(); ++t)
    parameters_text += content[2][t] + " ";
  try {
    impl->parameters = SvmParameters::fromString(parameters_text);
  }
  catch (const ParameterError& e) {
    throw ModelError(where + ": " + e.what());
  }
  impl->scaling.load((std::filesystem::path(folder) / kScalingFile).string());

  for (const auto& class_name : impl->classes) {
    const std::string path = modelPath(folder, class_name).string();
    const auto header = detail::validateLibsvmModel(
        detail::readModelFile(path, "model file", kMaxModelBytes), path, impl->scaling.size());
    if (header.kernel_type != libsvmKernelName(impl->parameters.kernel) ||
        (impl->parameters.kernel == SvmParameters::Kernel::quadratic &&
         header.degree != impl->parameters.degree))
      throw ModelError("model file " + path + ": kernel '" + header.kernel_type +
                       "' differs from the parameters' " +
                       kernelName(impl->parameters.kernel));
    if (header.probability != impl->parameters.probability)
      throw ModelError("model file " + path + ": probA/probB " +
                       (header.probability ? "present" : "missing") +
                       " but the parameters say probability=" +
                       (impl->parameters.probability ? "true" : "false"));
    svm_model* model = nullptr;
    {
      LocaleGuard guard;
      model = svm_load_model(path.c_str());
    }
    if (!model)
      throw ModelError("model file " + path + ": libsvm cannot read it");
    impl->models.push_back(model);
    if (svm_get_nr_class(model) != 2 || svm_get_svm_type(model) != C_SVC)
      throw ModelError("model file " + path + ": not a binary C-SVC");
    impl->signs.push_back(orientation(model));
  }
  impl_ = std::move(impl);
}

}  // namespace pcl_grasp
