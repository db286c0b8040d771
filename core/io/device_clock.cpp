#include "io/device_clock.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string_view>

namespace passo {

void DeviceClock::observe(double deviceTime_s, double hostArrival_s) {
  const double offset = hostArrival_s - deviceTime_s;
  if (!m_started) {
    m_started = true;
    m_windowStart = deviceTime_s;
    m_current = {deviceTime_s, offset};
    m_intercept = offset;
    return;
  }
  if (deviceTime_s - m_windowStart >= m_windowS) {
    m_windows.push_back(m_current);
    m_windowStart = deviceTime_s;
    m_current = {deviceTime_s, offset};
    fit();
    return;
  }
  if (offset < m_current.offset) m_current = {deviceTime_s, offset};
  if (m_windows.empty()) m_intercept = m_current.offset;  // the first window: the best bound so far
}

// Least squares through the closed windows' minima: offset = intercept + slope d. (The open window is
// left out: it starts with a single, arbitrarily delayed sample.)
void DeviceClock::fit() {
  const std::vector<Window>& points = m_windows;
  if (points.size() < 2) {
    m_intercept = points.front().offset;
    m_slope = 0;
    return;
  }
  double sd = 0, so = 0, sdd = 0, sdo = 0;
  for (const Window& w : points) {
    sd += w.device;
    so += w.offset;
    sdd += w.device * w.device;
    sdo += w.device * w.offset;
  }
  const double n = static_cast<double>(points.size());
  const double den = n * sdd - sd * sd;
  m_slope = den > 0 ? (n * sdo - sd * so) / den : 0;
  m_intercept = (so - m_slope * sd) / n;
}

double DeviceClock::hostTime(double deviceTime_s) const {
  if (!m_started) return std::numeric_limits<double>::quiet_NaN();
  return deviceTime_s + m_intercept + m_slope * deviceTime_s;
}

double DeviceClock::driftPpm() const {
  return m_slope * 1e6;
}

void DeviceClock::finish() {
  if (!m_started) return;
  m_windows.push_back(m_current);
  m_windowStart = m_current.device + m_windowS;
  fit();
}

std::string DeviceClock::note() const {
  char text[128];
  std::snprintf(text, sizeof text, "offset_s=%.6f drift_ppm=%.3f", m_intercept, m_slope * 1e6);
  return text;
}

std::optional<DeviceClockFit> deviceClockOf(const Recording& recording) {
  std::optional<DeviceClockFit> fit;
  // Written by RecordingWriter::note as "# note: device_clock: offset_s=... drift_ppm=..."; the last wins.
  constexpr std::string_view kPrefix = "device_clock: ";
  for (const auto& [key, value] : recording.metadata) {
    std::string_view text = value;
    if (key == "note" && text.starts_with(kPrefix)) {
      text.remove_prefix(kPrefix.size());
    } else if (key != "device_clock") {
      continue;
    }
    DeviceClockFit f;
    if (std::sscanf(std::string(text).c_str(), "offset_s=%lf drift_ppm=%lf", &f.offsetS, &f.driftPpm) == 2) fit = f;
  }
  return fit;
}

Result<void> putOnTimeBaseOf(Recording& other, const Recording& reference) {
  const auto from = deviceClockOf(other);
  const auto to = deviceClockOf(reference);
  if (!from && !to) return {};
  if (!from || !to) {
    return fail(std::string("only ") + (from ? "the second" : "the first") +
                " recording has its device clock (a 'device_clock' note): the two cannot be put on one time base");
  }
  // The reference's device time of the host time of t, with the two offsets (seconds since the epoch,
  // ~1.7e9) subtracted first: through the host's seconds a double keeps only tenths of a microsecond.
  const double apart_s = from->offsetS - to->offsetS;
  for (double& t : other.time_s) t = (t * (1 + from->driftPpm * 1e-6) + apart_s) / (1 + to->driftPpm * 1e-6);
  return {};
}

}  // namespace passo
