#include <pcl_grasp/io/json_reader.h>

#include <pcl_grasp/core/errors.h>

#include <boost/property_tree/json_parser.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace pcl_grasp
{
namespace io
{
void
checkJsonNesting(std::string_view text, const std::string& source)
{
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;  // the escaped character cannot end the string
      else if (c == '"')
        in_string = false;
    }
    else if (c == '"') {
      in_string = true;
    }
    else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw InputError(source + ": JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                         " levels");
    }
    else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

boost::property_tree::ptree
readJson(const std::string& text, const std::string& source)
{
  checkJsonNesting(text, source);
  boost::property_tree::ptree tree;
  try {
    std::istringstream in(text);
    boost::property_tree::read_json(in, tree);
  }
  catch (const boost::property_tree::json_parser_error& e) {
    throw InputError(source + ": malformed JSON (" + e.message() + ")");
  }
  return tree;
}

std::string
readJsonFile(const std::string& path)
{
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in || std::filesystem::is_directory(path))
    throw InputError(path + ": cannot open the file");
  if (size > kMaxJsonFileBytes)
    throw InputError(path + ": file is " + std::to_string(size) + " bytes, over the " +
                     std::to_string(kMaxJsonFileBytes >> 20) + " MiB a JSON result may have");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace io
}  // namespace pcl_grasp
