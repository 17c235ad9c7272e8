#include <pcl_grasp/classifiers/model_bundle.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/signature_estimator.h>

#include "text_format.h"

#include <cstdio>
#include <filesystem>

namespace pcl_grasp
{
namespace
{
constexpr std::size_t kMaxSignatureBytes = 1u << 20;
constexpr std::size_t kMaxMetadataBytes = 16u << 20;

std::string
joinPath(const std::string& folder, const char* file)
{
  return (std::filesystem::path(folder) / file).string();
}

bool
validMetadataKey(const std::string& key)
{
  if (key.empty() || key.size() > 256)
    return false;
  for (const char c : key)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
          c == '_' || c == '.' || c == '-'))
      return false;
  return true;
}

/** A YAML double-quoted scalar: printable ASCII and UTF-8 bytes as they are, the rest escaped. */
std::string
quote(const std::string& value)
{
  std::string text = "\"";
  for (const char c : value) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      text += '\\';
      text += c;
    }
    else if (c == '\n')
      text += "\\n";
    else if (c == '\t')
      text += "\\t";
    else if (byte < 0x20 || byte == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02x", byte);
      text += escaped;
    }
    else
      text += c;
  }
  return text + "\"";
}

int
hexDigit(char c)
{
  if (c >= '0' && c <= '9')
    return c - '0';
  if (c >= 'a' && c <= 'f')
    return c - 'a' + 10;
  if (c >= 'A' && c <= 'F')
    return c - 'A' + 10;
  return -1;
}

/** The inverse of quote; false for anything else. */
bool
unquote(const std::string& text, std::string& value)
{
  if (text.size() < 2 || text.front() != '"' || text.back() != '"')
    return false;
  value.clear();
  for (std::size_t i = 1; i + 1 < text.size(); ++i) {
    const char c = text[i];
    if (c == '"')
      return false;
    if (c != '\\') {
      value += c;
      continue;
    }
    if (i + 2 >= text.size())
      return false;
    const char e = text[++i];
    if (e == '"' || e == '\\')
      value += e;
    else if (e == 'n')
      value += '\n';
    else if (e == 't')
      value += '\t';
    else if (e == 'x' && i + 3 < text.size() && hexDigit(text[i + 1]) >= 0 &&
             hexDigit(text[i + 2]) >= 0) {
      value += static_cast<char>(hexDigit(text[i + 1]) * 16 + hexDigit(text[i + 2]));
      i += 2;
    }
    else
      return false;
  }
  return true;
}

}  // namespace

void
saveBundle(const std::string& folder, const OneVsRestSvm& svm,
           const std::string& signature_configuration, std::size_t signature_size,
           const std::map<std::string, std::string>& metadata)
{
  if (!svm.isTrained())
    throw ParameterError("saveBundle: the classifier is not trained");
  if (signature_configuration.empty() ||
      signature_configuration.find_first_of("\r\n") != std::string::npos)
    throw ParameterError("saveBundle: signature_configuration must be one non-empty line");
  if (signature_size != svm.numFeatures())
    throw ParameterError("saveBundle: signature_size " + std::to_string(signature_size) +
                         " differs from the classifier's " + std::to_string(svm.numFeatures()) +
                         " features");
  std::string metadata_text = "# pcl_grasp model bundle metadata\n";
  for (const auto& [key, value] : metadata) {
    if (!validMetadataKey(key))
      throw ParameterError("saveBundle: metadata key '" + key +
                           "' is not 1-256 letters, digits, '_', '.', '-'");
    metadata_text += key + ": " + quote(value) + "\n";
  }
  svm.save(folder);
  detail::writeModelFile(joinPath(folder, ModelBundle::kSignatureFile), "signature file",
                         "configuration " + signature_configuration + "\nsize " +
                             std::to_string(signature_size) + "\n");
  detail::writeModelFile(joinPath(folder, ModelBundle::kMetadataFile), "metadata file",
                         metadata_text);
}

ModelBundle
loadBundle(const std::string& folder)
{
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw ModelError("model bundle " + folder + ": not a folder");
  ModelBundle bundle;
  bundle.folder = folder;

  const std::string signature_path = joinPath(folder, ModelBundle::kSignatureFile);
  const auto signature_lines = detail::splitLines(
      detail::readModelFile(signature_path, "signature file", kMaxSignatureBytes));
  const std::string prefix = "configuration ";
  long long size = 0;
  std::vector<std::string> size_tokens;
  if (signature_lines.size() >= 2)
    size_tokens = detail::splitWhitespace(signature_lines[1]);
  if (signature_lines.size() < 2 || signature_lines[0].compare(0, prefix.size(), prefix) != 0 ||
      signature_lines[0].size() == prefix.size() || size_tokens.size() != 2 ||
      size_tokens[0] != "size" || !detail::parseLongLong(size_tokens[1], size) || size < 1)
    throw ModelError("signature file " + signature_path +
                     ": not 'configuration <text>' and 'size N' lines");
  for (std::size_t i = 2; i < signature_lines.size(); ++i)
    if (!detail::splitWhitespace(signature_lines[i]).empty())
      throw ModelError("signature file " + signature_path + ": unexpected line " +
                       std::to_string(i + 1));
  bundle.signature_configuration = signature_lines[0].substr(prefix.size());
  if (!bundle.signature_configuration.empty() && bundle.signature_configuration.back() == '\r')
    bundle.signature_configuration.pop_back();
  bundle.signature_size = static_cast<std::size_t>(size);

  const std::string metadata_path = joinPath(folder, ModelBundle::kMetadataFile);
  const auto metadata_lines = detail::splitLines(
      detail::readModelFile(metadata_path, "metadata file", kMaxMetadataBytes));
  for (std::size_t i = 0; i < metadata_lines.size(); ++i) {
    std::string line = metadata_lines[i];
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    if (detail::splitWhitespace(line).empty() || line[0] == '#')
      continue;
    const auto colon = line.find(": ");
    std::string value;
    if (colon == std::string::npos || !validMetadataKey(line.substr(0, colon)) ||
        !unquote(line.substr(colon + 2), value))
      throw ModelError("metadata file " + metadata_path + ": line " + std::to_string(i + 1) +
                       " is not 'key: \"value\"'");
    if (!bundle.metadata.emplace(line.substr(0, colon), value).second)
      throw ModelError("metadata file " + metadata_path + ": key '" + line.substr(0, colon) +
                       "' given twice");
  }

  bundle.svm.load(folder);
  if (bundle.svm.numFeatures() != bundle.signature_size)
    throw ModelError("model bundle " + folder + ": scaling file " +
                     joinPath(folder, OneVsRestSvm::kScalingFile) + " has " +
                     std::to_string(bundle.svm.numFeatures()) + " columns but signature file " +
                     signature_path + " says " + std::to_string(bundle.signature_size));
  return bundle;
}

void
checkSignature(const ModelBundle& bundle, const SignatureEstimator& estimator)
{
  const std::string computed = estimator.configuration();
  if (computed != bundle.signature_configuration)
    throw ModelError("model bundle " + bundle.folder + " was trained on signature '" +
                     bundle.signature_configuration + "' but the pipeline computes '" + computed +
                     "'");
  if (estimator.size() != bundle.signature_size)
    throw ModelError("model bundle " + bundle.folder + " was trained on " +
                     std::to_string(bundle.signature_size) + " signature values but the pipeline's '" +
                     computed + "' computes " + std::to_string(estimator.size()));
}

}  // namespace pcl_grasp
