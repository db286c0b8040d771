#include "estimation/live_segment_strides.h"

#include <algorithm>
#include <iterator>
#include <vector>

#include "estimation/placement_analysis.h"

namespace passo {

LiveSegmentStrideCounter::LiveSegmentStrideCounter(std::string placement, Settings settings)
    : m_placement(std::move(placement)), m_settings(settings) {
  if (m_settings.settleS <= 0) m_settings.settleS = m_placement == "waist" ? 5.5 : 2.5;
}

void LiveSegmentStrideCounter::add(double time_s, const Eigen::Vector3d& acc, const Eigen::Vector3d& gyr) {
  if (m_window.time_s.empty()) m_lastRun_s = time_s;
  m_window.time_s.push_back(time_s);
  m_window.acc.push_back(acc);
  m_window.gyr.push_back(gyr);
  if (time_s - m_lastRun_s < m_settings.everyS) return;
  m_lastRun_s = time_s;
  // Trimmed once it holds twice the window: the vectors' front is erased every windowS, not every sample.
  if (time_s - m_window.time_s.front() > 2 * m_settings.windowS) {
    const auto keep = std::lower_bound(m_window.time_s.begin(), m_window.time_s.end(), time_s - m_settings.windowS);
    const auto drop = std::distance(m_window.time_s.begin(), keep);
    m_window.time_s.erase(m_window.time_s.begin(), keep);
    m_window.acc.erase(m_window.acc.begin(), m_window.acc.begin() + drop);
    m_window.gyr.erase(m_window.gyr.begin(), m_window.gyr.begin() + drop);
  }
  count(time_s - m_settings.settleS);
}

void LiveSegmentStrideCounter::finish() {
  if (!m_window.time_s.empty()) count(m_window.time_s.back() + 1);
}

void LiveSegmentStrideCounter::count(double settledBefore_s) {
  if (m_window.time_s.empty()) return;
  // The window's last windowS only: what was trimmed lies before every stride still to count.
  const double from = m_window.time_s.back() - m_settings.windowS;
  const auto first = std::lower_bound(m_window.time_s.begin(), m_window.time_s.end(), from);
  const auto offset = std::distance(m_window.time_s.begin(), first);
  Recording recent;
  recent.time_s.assign(first, m_window.time_s.end());
  recent.acc.assign(m_window.acc.begin() + offset, m_window.acc.end());
  recent.gyr.assign(m_window.gyr.begin() + offset, m_window.gyr.end());
  auto analysis = analyzeSegmentPlacement(recent, m_placement);
  if (!analysis) return;  // no walking in the window (yet): nothing to count
  // In time order of their ends (the lower back's two legs' strides interleave), on the device's clock (the
  // analysis's times are from its first sample).
  std::vector<double> ends;
  for (const SegmentStride& s : analysis->strides) ends.push_back(s.end_s + recent.time_s.front());
  std::sort(ends.begin(), ends.end());
  for (const double end : ends) {
    if ((m_anyCounted && end <= m_countedUntil_s) || end >= settledBefore_s) continue;
    ++m_strides;
    m_countedUntil_s = end;
    m_anyCounted = true;
  }
}

}  // namespace passo
