// A main() for the fuzz targets where libFuzzer is not linked (gcc builds, the plain test suite):
// runs LLVMFuzzerTestOneInput once on every file named, or in a folder named, on the command line,
// so that the seed corpora and the kept regression inputs replay in every build. Exits 1 if no
// file was found (a replay of nothing proves nothing). -v prints each refusal's message.
#include "fuzz_support.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

int
main(int argc, char** argv)
{
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int a = 1; a < argc; ++a) {
    if (std::string(argv[a]) == "-v") {
      pcl_grasp::fuzz::outcomes().print_refusals = true;
      continue;
    }
    const fs::path path(argv[a]);
    if (fs::is_directory(path)) {
      for (const auto& entry : fs::recursive_directory_iterator(path))
        if (entry.is_regular_file() && entry.path().filename().string().front() != '.')
          files.push_back(entry.path());
    }
    else if (fs::is_regular_file(path)) {
      files.push_back(path);
    }
    else {
      std::cerr << argv[0] << ": " << path.string() << ": no such file or folder\n";
      return 1;
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::cerr << argv[0] << ": no input files\n";
    return 1;
  }
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  const auto& outcomes = pcl_grasp::fuzz::outcomes();
  std::cout << fs::path(argv[0]).filename().string() << ": " << files.size()
            << " inputs replayed; calls accepted " << outcomes.accepted << ", refused "
            << outcomes.refused << "\n";
  return 0;
}
