#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "estimation/error.h"
#include "estimation/recording.h"

namespace passo {

// Maps a device's own clock onto the host's (wall-clock seconds since the epoch), so that two devices
// recorded at once (left and right foot) share one time base. Every sample gives a bound: it arrived at
// host time h after being stamped at device time d, so offset = h - d is at most the true offset plus the
// link's delay, and the least-delayed samples tell the true offset best. The offset is the minimum of
// h - d in each window of `windowS` device seconds; across windows, a straight line through those minima
// follows the crystals' drift (tens of ppm: a tenth of a second an hour). The "minimum filter" of
// network clock synchronisation (Mills, NTP; Paxson 1998), applied causally as samples arrive.
class DeviceClock {
 public:
  explicit DeviceClock(double windowS = 5.0) : m_windowS(windowS) {}

  void observe(double deviceTime_s, double hostArrival_s);
  // The host time of a device time, by the estimate so far; NaN before the first observation.
  [[nodiscard]] double hostTime(double deviceTime_s) const;
  [[nodiscard]] double driftPpm() const;
  // Closes the open window into the fit (at the end of a recording: the final, best estimate).
  void finish();
  // offset = host - device at device time 0 of the current fit.
  [[nodiscard]] double offsetS() const { return m_intercept; }
  // The note a recorder writes at the end: "offset_s=<s> drift_ppm=<ppm>", read by deviceClockOf().
  [[nodiscard]] std::string note() const;

 private:
  struct Window {
    double device = 0;  // device time of the window's least-delayed sample
    double offset = 0;  // its host - device
  };
  void fit();

  double m_windowS;
  double m_windowStart = 0;
  bool m_started = false;
  Window m_current;
  std::vector<Window> m_windows;  // closed windows
  double m_intercept = 0;         // offset = intercept + slope * device
  double m_slope = 0;
};

// A recording's final clock mapping, from its "device_clock" note: host = device + offset + drift * device.
struct DeviceClockFit {
  double offsetS = 0;
  double driftPpm = 0;
  [[nodiscard]] double hostTime(double deviceTime_s) const {
    return deviceTime_s + offsetS + driftPpm * 1e-6 * deviceTime_s;
  }
};
std::optional<DeviceClockFit> deviceClockOf(const Recording& recording);

// Puts `other` (a second device recorded at the same time: the thigh of a shank, the other foot) on the
// time base of `reference`: each sample's device time mapped to the host's and back to the reference
// device's clock. Two recordings without a device clock are taken to share one already (one device's two
// sensors, files made on one time base); one with and one without cannot be aligned: an error.
Result<void> putOnTimeBaseOf(Recording& other, const Recording& reference);

}  // namespace passo
