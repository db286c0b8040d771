#include "estimation/live_gait.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace passo {

namespace {
constexpr double kPi = std::numbers::pi;
}

double LiveStrideCounter::stillRateRadps() const {
  if (m_settings.adaptiveAboveRadps <= 0) return m_settings.stillRateRadps;
  const double faster = std::clamp(m_swingPeakRadps / m_settings.adaptiveAboveRadps, 1.0, m_settings.maxStillFactor);
  return m_settings.stillRateRadps * faster;
}

// A peak is confirmed once 0.4 s have passed without a faster rate (the offline detector's swing peaks).
void LiveStrideCounter::trackSwingPeaks(double time_s, double rate) {
  constexpr double kPeakSpacingS = 0.4;
  if (m_peakCandidate && time_s - m_peakCandidate->first > kPeakSpacingS) {
    m_peaks_s.push_back(m_peakCandidate->first);
    if (m_peaks_s.size() > 3) m_peaks_s.pop_front();
    m_peakCandidate.reset();
  }
  if (rate > m_settings.swingRateRadps && (!m_peakCandidate || rate > m_peakCandidate->second)) {
    m_peakCandidate = std::make_pair(time_s, rate);
  }
}

double LiveStrideCounter::shortestStillS() const {
  double cycle = m_settings.typicalCycleS;  // until two intervals are known (one may be within a swing)
  if (m_peaks_s.size() == 3) cycle = std::max(m_peaks_s[1] - m_peaks_s[0], m_peaks_s[2] - m_peaks_s[1]);
  return std::max(m_settings.minStillS, m_settings.minStillShare * std::min(cycle, m_settings.maxCycleS));
}

std::optional<double> LiveStrideCounter::add(double time_s, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr) {
  const double rate = gyr.norm();
  trackSwingPeaks(time_s, rate);
  if (rate > m_settings.swingRateRadps) {
    if (!m_swingSeen) m_swingPeakRadps = 0;  // a new swing: the last one's peak no longer applies
    m_swingSeen = true;
    m_swingPeakRadps = std::max(m_swingPeakRadps, rate);
  }
  const bool still =
      rate < stillRateRadps() && std::abs(acc.norm() - m_settings.gravityMps2) < m_settings.stillForceMps2;
  if (!still) {
    m_stillSince.reset();
    m_inStance = false;
    return std::nullopt;
  }
  if (!m_stillSince) m_stillSince = time_s;
  if (m_inStance || time_s - *m_stillSince < shortestStillS()) return std::nullopt;
  m_inStance = true;
  if (!m_swingSeen) return std::nullopt;  // standing still again without a swing: no stride
  m_swingSeen = false;
  ++m_strides;
  return *m_stillSince;
}

double LiveStillness::add(double time_s, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr) {
  m_recent.emplace_back(time_s, acc);
  while (m_recent.back().first - m_recent.front().first > m_settings.windowS) m_recent.pop_front();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& r : m_recent) mean += r.second;
  mean /= static_cast<double>(m_recent.size());
  double spread = 0;
  for (const auto& r : m_recent) spread = std::max(spread, (r.second - mean).norm());
  if (gyr.norm() >= m_settings.stillRateRadps || spread >= m_settings.stillSpreadMps2) {
    m_since.reset();
    return 0;
  }
  if (!m_since) m_since = time_s;
  m_mean = mean;
  return time_s - *m_since;
}

FaceUp faceUp(const Eigen::Vector3d& force) {
  Eigen::Index axis = 0;
  force.cwiseAbs().maxCoeff(&axis);
  FaceUp out;
  out.face = static_cast<int>(2 * axis + (force[axis] < 0 ? 1 : 0));
  out.offAxisDeg = std::acos(std::min(1.0, std::abs(force[axis]) / std::max(1e-9, force.norm()))) * 180 / kPi;
  return out;
}

}  // namespace passo
