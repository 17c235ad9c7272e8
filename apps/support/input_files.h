#pragma once

#include <pcl_grasp/core/errors.h>

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

namespace pcl_grasp_apps
{
/** A file the object loader reads, by its extension (any case). */
inline bool
isObjectFile(const std::filesystem::path& path)
{
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".pcd" || extension == ".ply" || extension == ".obj" ||
         extension == ".stl" || extension == ".off";
}

/** Folders become their object files (recursively, sorted); globs are expanded; anything else is
 * kept as given, so that a missing file is reported as that file's error. */
inline std::vector<std::string>
expandInputs(const std::vector<std::string>& inputs)
{
  std::vector<std::string> files;
  for (const auto& input : inputs) {
    std::error_code error;
    if (std::filesystem::is_directory(input, error)) {
      std::vector<std::string> found;
      for (std::filesystem::recursive_directory_iterator it(input, error), end; !error && it != end;
           it.increment(error))
        if (it->is_regular_file(error) && isObjectFile(it->path()))
          found.push_back(it->path().string());
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    }
    else if (input.find_first_of("*?[") != std::string::npos && !std::filesystem::exists(input, error)) {
      glob_t matches{};
      if (glob(input.c_str(), 0, nullptr, &matches) == 0)
        for (std::size_t i = 0; i < matches.gl_pathc; ++i)
          files.push_back(matches.gl_pathv[i]);
      else
        files.push_back(input);
      globfree(&matches);
    }
    else
      files.push_back(input);
  }
  return files;
}

/** The error for inputs (and a manifest) that gave no object file: "<what was given>: no object
 * files (.pcd .ply .obj .stl .off) found". */
inline pcl_grasp::InputError
noObjectFilesError(const std::string& manifest, const std::vector<std::string>& inputs)
{
  std::string given = manifest;
  for (const auto& input : inputs)
    given += (given.empty() ? "" : ", ") + input;
  return pcl_grasp::InputError(given + ": no object files (.pcd .ply .obj .stl .off) found");
}

}  // namespace pcl_grasp_apps
