#pragma once
// The QP instance files of tests/data/qp/ (docs/qp-solver.md, "Current figures"), sorted.
#include <algorithm>
#include <filesystem>
#include <vector>

namespace afmpc::test {

inline std::vector<std::filesystem::path> instance_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(AFMPC_SOURCE_DIR) / "tests" /
                                                           "data" / "qp")) {
    if (e.path().extension() == ".qps") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace afmpc::test
