#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "estimation/error.h"
#include "estimation/units.h"

namespace passo {

// A column of the recording that Passo keeps but does not interpret (seq, device_time_s, vendor extras).
struct ExtraColumn {
  std::string name;
  std::vector<double> values;
};

// Counts per physical unit for raw recordings, from the header's `nominal_gain` (datasheet values).
struct NominalGain {
  std::optional<double> acc;  // counts per m/s^2
  std::optional<double> gyr;  // counts per rad/s
  std::optional<double> mag;  // counts per uT
};

// One IMU's samples in the sensor frame, as the device reported them (interfaces.md, "Recording CSV").
// Time is in seconds from the first sample; values are in `accUnit`, `gyrUnit`, `magUnit`.
struct Recording {
  std::vector<double> time_s;
  std::vector<Eigen::Vector3d> acc;  // specific force f = a - g: +9.81 on z lying still z up
  std::vector<Eigen::Vector3d> gyr;
  std::vector<Eigen::Vector3d> mag;  // empty when the recording has no magnetometer

  Unit accUnit = Unit::MetresPerSecond2;
  Unit gyrUnit = Unit::RadiansPerSecond;
  Unit magUnit = Unit::Microtesla;
  NominalGain nominalGain;

  std::optional<double> headerSampleRateHz;  // as declared; see sampleRateHz()
  std::string placement;                     // foot_left, foot_right, shank_*, thigh_*, waist; may be empty
  std::vector<std::pair<std::string, std::string>> metadata;  // other header keys, in file order
  std::vector<ExtraColumn> extraColumns;
  std::vector<std::string> warnings;  // what reading it accepted but the user should know (a cut-off last line)
  // Samples where a channel was at its limit, found in the values as the device wrote them (toSi and
  // applyCalibration set it: a calibration mixes the axes, after which a clipped axis no longer shows).
  std::vector<bool> clipped;
  // The magnetometer's values are its counts through the nominal gain alone (toSi): no hard- and soft-iron
  // correction, so the field it shows carries the sensor's own offset, which turns with the sensor and
  // tilts the heading by tens of degrees as the walker turns. Not a heading reference.
  bool magNominalOnly = false;

  [[nodiscard]] std::size_t size() const { return time_s.size(); }
  [[nodiscard]] bool hasMag() const { return !mag.empty(); }
  [[nodiscard]] double durationS() const { return time_s.empty() ? 0.0 : time_s.back() - time_s.front(); }
  // The declared rate, or the rate derived from the median sample interval.
  [[nodiscard]] double sampleRateHz() const;
};

// A stretch where samples are missing: the interval between two samples exceeds kGapFactor times the
// median interval (more beside a repeated timestamp, which is jitter). Gaps are reported and never
// integrated across.
struct Gap {
  std::size_t beforeIndex = 0;  // the last sample before the gap
  double start_s = 0;           // seconds from the first sample (interfaces.md)
  double duration_s = 0;
};

struct TimingReport {
  double medianIntervalS = 0;
  std::size_t repeatedTimestamps = 0;  // intervals of exactly zero (e.g. x-io's short walk has 205)
  std::vector<Gap> gaps;
};

inline constexpr double kGapFactor = 3.0;
// Samples lost inside a stride for longer than this (between two samples, and over kGapFactor of the usual
// interval) leave its length centimetres off, though integrated or bridged across: the stride is low
// quality. At 200 Hz, 20 ms lost cost a foot's stride 1-2 mm, 50 ms 1.4-2.7 cm, 80 ms 5-13 cm (a shank's or
// thigh's 1-2 and 2-4 cm); x-io's NGIMU at 400 Hz skips up to 17.6 ms.
inline constexpr double kMaxStrideHoleS = 0.03;

TimingReport analyzeTiming(const std::vector<double>& time_s);

// The warning for `strides` strides left out for their holes over `over_s` (one sentence for every placement,
// which the GUI translates).
std::string lostSamplesWarning(std::size_t strides, double over_s);

// Whether the timing report has a hole longer than `over_s` and at most `upTo_s` between samples `first`
// and `last` (a stride's lost samples: over kMaxStrideHoleS, short of a gap).
bool holeBetween(const TimingReport& timing, std::size_t first, std::size_t last, double over_s, double upTo_s);

// The gaps longer than `limit_s`; the others are short holes (a few lost samples) that the analyses
// integrate or bridge across.
std::size_t gapsLongerThan(const TimingReport& timing, double limit_s);

// The sensor unit that made the recording (its `# device:` header) and when it started (`# started:`,
// ISO-8601 UTC, as Passo's recorder writes it); empty when the file does not say.
std::string recordingDevice(const Recording& recording);
std::string recordingStarted(const Recording& recording);
// The clinician's way-points, in order: the Recording page writes "waypoint N at device time T s" as a
// note when W is pressed. Times on the recording's clock (its time_s).
std::vector<double> waypointTimes(const Recording& recording);

// The other foot of a foot placement: foot_right for foot_left, foot_left otherwise (an unnamed foot is the
// right one, the command line's default).
std::string oppositeFoot(const std::string& footPlacement);

// The placements interfaces.md names; placement is metadata, never guessed from a file name.
bool isKnownPlacement(const std::string& placement);
const std::vector<std::string>& knownPlacements();  // the foot first, as a session's choice offers them

// Samples where any axis of acc or gyro sits at the recording's extreme value for 3 or more samples
// in a row, the signal climbing into it: the signature of a clipped (saturated) sensor. Meaningful on the
// values as written. A smooth peak's top repeated by the quantisation is none, nor is an extreme under 1.5 g
// or 100 deg/s (when the units or the nominal gain tell): no sensor's range ends there.
std::vector<bool> clippedSamples(const Recording& recording);

// The `fraction` quantile (0.99: the 99th percentile) of the angular rate's magnitude; 0 without samples.
double angularRatePercentile(const Recording& si, double fraction);

// The fastest a body segment turns is about 2000 deg/s, and MEMS gyroscopes measure up to 4000 deg/s:
// an angular rate beyond that (the 99.9th percentile, so that a corrupted sample does not count) is not
// in the units the file declares (deg/s written as rad/s, counts as SI). Fails naming the reading.
// Expects SI units.
Result<void> checkAngularRateRange(const Recording& si);

// Gait needs 10 samples a second at least (a step's events are a few hundredths of a second apart), and a
// declared sample rate must be the timestamps' (within a factor 1.5: a clock's drift is far less). Times in
// milliseconds or microseconds written as seconds fail one or the other, naming both rates. `timing` is
// analyzeTiming(recording.time_s).
Result<void> checkSampleTiming(const Recording& recording, const TimingReport& timing);

// Converts every channel to SI units (m/s^2, rad/s, uT). Raw channels use the nominal gain; a raw
// channel without one is an error naming the channel. A magnetometer in `au` stays in `au`.
Result<Recording> toSi(const Recording& recording);

}  // namespace passo
