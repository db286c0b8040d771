#include "estimation/static_segments.h"

#include <algorithm>
#include <cmath>

namespace passo {

namespace {

// Windowed mean and spread (root of the summed per-axis variances) of a channel, from prefix sums.
struct WindowStats {
  std::vector<Eigen::Vector3d> mean;
  std::vector<double> spread;
};

WindowStats windowStats(const std::vector<Eigen::Vector3d>& v, std::size_t half) {
  const std::size_t n = v.size();
  std::vector<Eigen::Vector3d> sum(n + 1, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> sumSq(n + 1, Eigen::Vector3d::Zero());
  // Subtract the first sample so the sums stay small (raw counts near 2000 lose digits otherwise).
  const Eigen::Vector3d offset = n > 0 ? v[0] : Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d x = v[i] - offset;
    sum[i + 1] = sum[i] + x;
    sumSq[i + 1] = sumSq[i] + x.cwiseProduct(x);
  }
  WindowStats out{std::vector<Eigen::Vector3d>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i > half ? i - half : 0;
    const std::size_t b = std::min(n, i + half + 1);
    const double count = static_cast<double>(b - a);
    const Eigen::Vector3d m = (sum[b] - sum[a]) / count;
    const Eigen::Vector3d var = ((sumSq[b] - sumSq[a]) / count - m.cwiseProduct(m)).cwiseMax(0.0);
    out.mean[i] = m + offset;
    out.spread[i] = std::sqrt(var.sum());
  }
  return out;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  auto at = values.begin() + static_cast<std::ptrdiff_t>(p * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

}  // namespace

Eigen::Vector3d segmentMean(const std::vector<Eigen::Vector3d>& values, const Segment& segment) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = segment.begin; i < segment.end; ++i) sum += values[i];
  return sum / static_cast<double>(std::max<std::size_t>(1, segment.size()));
}

std::vector<Segment> findStaticSegments(const Recording& session, const StaticSegmentSettings& settings) {
  const std::size_t n = session.size();
  std::vector<Segment> segments;
  if (n < 3) return segments;
  const double rate = session.sampleRateHz();
  const auto half = static_cast<std::size_t>(std::max(1.0, std::round(0.5 * settings.windowS * rate)));
  const WindowStats acc = windowStats(session.acc, half);
  const WindowStats gyr = windowStats(session.gyr, half);

  // Noise floors: the quietest windows of the session, never zero (noise-free simulated data).
  const double accFloor = std::max(percentile(acc.spread, 0.05), 1e-6 * acc.mean[n / 2].norm() + 1e-12);
  const double gyrFloor = std::max(percentile(gyr.spread, 0.05), 1e-4 * percentile(gyr.spread, 0.95) + 1e-12);
  std::vector<bool> still(n);
  for (std::size_t i = 0; i < n; ++i) {
    still[i] = acc.spread[i] <= settings.noiseFactor * accFloor && gyr.spread[i] <= settings.noiseFactor * gyrFloor;
  }
  // A steady turn about the vertical is quiet too: the gyro must also read its rest level.
  std::vector<double> restX;
  std::vector<double> restY;
  std::vector<double> restZ;
  for (std::size_t i = 0; i < n; ++i) {
    if (!still[i]) continue;
    restX.push_back(gyr.mean[i].x());
    restY.push_back(gyr.mean[i].y());
    restZ.push_back(gyr.mean[i].z());
  }
  if (restX.empty()) return segments;
  const Eigen::Vector3d rest(percentile(restX, 0.5), percentile(restY, 0.5), percentile(restZ, 0.5));
  const double restTolerance = 8 * settings.noiseFactor * gyrFloor;
  for (std::size_t i = 0; i < n; ++i) {
    if (still[i] && (gyr.mean[i] - rest).norm() > restTolerance) still[i] = false;
  }

  const auto trim = static_cast<std::size_t>(std::round(settings.trimS * rate));
  const auto minRun = static_cast<std::size_t>(std::round(settings.minDurationS * rate));
  std::size_t i = 0;
  while (i < n) {
    if (!still[i]) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < n && still[end]) ++end;
    if (end - i >= minRun + 2 * trim) segments.push_back(Segment{i + trim, end - trim});
    i = end;
  }
  return segments;
}

}  // namespace passo
