#pragma once

#include <malloc.h>
#include <sys/resource.h>

#include <fstream>
#include <string>

namespace passo::bench {

// The process's peak resident memory can be reset on Linux (VmHWM, through /proc/self/clear_refs): so a
// benchmark measures its own peak, not the set-up's. The simulated hour of walking a benchmark builds
// holds the simulator's whole truth for a moment (about 170 MB), which the process-lifetime peak (ru_maxrss)
// counted as the analysis's: 133-226 MB from run to run for the same analysis.
inline void resetPeakMemory() {
  malloc_trim(0);  // what the set-up freed goes back to the system, not into the peak
  std::ofstream("/proc/self/clear_refs") << "5";
}

// MB since resetPeakMemory(); the process-lifetime peak where the kernel does not keep VmHWM.
inline double peakMemoryMb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace passo::bench
