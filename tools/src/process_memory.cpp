#include "process_memory.hpp"

#include <fstream>
#include <string>

namespace inundate::tools {

double peak_rss_bytes() {
  std::ifstream f("/proc/self/status");
  std::string key;
  while (f >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      f >> kb;
      return kb * 1024.0;
    }
    std::getline(f, key);
  }
  return 0.0;
}

}  // namespace inundate::tools
