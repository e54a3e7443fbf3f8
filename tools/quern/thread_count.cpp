#include "tools/quern/thread_count.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <string>
#include <thread>

namespace quern::cli {

int freeCores() {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  double load[1] = {0};
  if (getloadavg(load, 1) != 1) return cores;
  return std::clamp(cores - static_cast<int>(std::lround(load[0])), 1, cores);
}

std::string checkThreadCount(const std::string& text) {
  std::size_t used = 0;
  long n = -1;
  try {
    n = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || n < 0)
    return "expected a whole number of threads (0: the free cores), got '" + text + "'";
  if (n > kMaxThreads) return "at most " + std::to_string(kMaxThreads) + " threads, got " + text;
  return "";
}

}  // namespace quern::cli
