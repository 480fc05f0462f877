#pragma once
// Shared by the tests of output/ (output_set_test, output_cli_test,
// interrupt_test).

#include <sys/types.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace vic::testing {

/// Every entry under `root` whose name says it is staging or a temporary.
inline std::vector<std::string> Leftovers(const std::string& root) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    const std::string n = e.path().filename().string();
    if (n.find(".vic-staging.") != std::string::npos || n.find(".tmp.") != std::string::npos) {
      out.push_back(e.path().string());
    }
  }
  return out;
}

/// Has process `pid` ended (gone, or a zombie nobody reaps)?
inline bool Ended(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  if (!in || !std::getline(in, stat)) return true;
  const std::size_t close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] == 'Z';
}

}  // namespace vic::testing
