// check_recording RECORDED.csv SOURCE.csv PROTOCOL RATE: every sample `passo-cli record` wrote must be
// the one passo-imu-sim sent (its source, written by --dump-source); none may be made up. Values are
// compared as they travel: exactly for imuline (shortest round-trip decimals), as float32 for xbus, to
// 1e-12 relative for ximu3 (deg/s, g and gauss on the wire). The sample's index is its seq, or for ximu3
// (no packet counter) its device time times the rate.
// Prints "samples N, first A, last B, missing M" and exits 1 on the first mismatch.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "io/recording_csv.h"

namespace {

// Through a volatile: GCC 12 at -O2 can fold a vectorised double -> float -> double away.
double float32(double x) {
  volatile float f = static_cast<float>(x);
  return f;
}

bool sameValue(double recorded, double sent, const std::string& protocol) {
  if (protocol == "imuline") return recorded == sent;
  if (protocol == "xbus") return recorded == float32(sent);
  return std::abs(recorded - sent) <= 1e-12 * std::max(1.0, std::abs(sent));
}

bool sameVector(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const std::string& protocol) {
  return sameValue(a.x(), b.x(), protocol) && sameValue(a.y(), b.y(), protocol) && sameValue(a.z(), b.z(), protocol);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::cerr << "usage: check_recording RECORDED.csv SOURCE.csv PROTOCOL RATE\n";
    return 2;
  }
  const std::string protocol = argv[3];
  const double rate = std::stod(argv[4]);
  auto recorded = passo::readRecordingCsv(argv[1]);
  auto source = passo::readRecordingCsv(argv[2]);
  if (!recorded || !source) {
    std::cerr << (recorded ? source.error() : recorded.error()).describe() << '\n';
    return 1;
  }
  // The recording names its unit and when it started (which of the unit's calibrations applies).
  const std::string started = passo::recordingStarted(*recorded);
  if (passo::recordingDevice(*recorded).empty() || started.size() != 20 || started[10] != 'T' || started[19] != 'Z') {
    std::cerr << argv[1] << ": no '# device:' or no ISO-8601 '# started:' (" << started << ")\n";
    return 1;
  }
  const passo::ExtraColumn* seq = nullptr;
  for (const auto& c : recorded->extraColumns) {
    if (c.name == "seq") seq = &c;
  }
  if (seq == nullptr || recorded->size() == 0) {
    std::cerr << "no seq column or no samples in " << argv[1] << '\n';
    return 1;
  }
  const std::size_t n = source->size();
  double previous = -1;
  for (std::size_t i = 0; i < recorded->size(); ++i) {
    const double s = protocol == "ximu3" ? std::round(recorded->time_s[i] * rate) : seq->values[i];
    if (s <= previous) {
      std::cerr << "line " << i + 1 << ": seq " << s << " after " << previous << '\n';
      return 1;
    }
    previous = s;
    const auto k = static_cast<std::size_t>(s) % n;
    const bool same = sameVector(recorded->acc[i], source->acc[k], protocol) &&
                      sameVector(recorded->gyr[i], source->gyr[k], protocol) &&
                      (!recorded->hasMag() || sameVector(recorded->mag[i], source->mag[k], protocol));
    if (!same) {
      std::cerr << "sample " << i << " (seq " << s << ") differs from what the device sent\n";
      return 1;
    }
  }
  const double first = protocol == "ximu3" ? std::round(recorded->time_s.front() * rate) : seq->values.front();
  const double last = protocol == "ximu3" ? std::round(recorded->time_s.back() * rate) : seq->values.back();
  std::printf("samples %zu, first seq %.0f, last seq %.0f, missing %.0f, last device time %.3f s\n", recorded->size(),
              first, last, last - first + 1 - static_cast<double>(recorded->size()), recorded->time_s.back());
  return 0;
}
