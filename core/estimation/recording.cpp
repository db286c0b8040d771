#include "estimation/recording.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <numbers>
#include <sstream>

namespace passo {

double Recording::sampleRateHz() const {
  if (headerSampleRateHz && *headerSampleRateHz > 0) return *headerSampleRateHz;
  const double median = analyzeTiming(time_s).medianIntervalS;
  return median > 0 ? 1.0 / median : 0.0;
}

std::string lostSamplesWarning(std::size_t strides, double over_s) {
  std::ostringstream why;
  why << strides << " stride(s) lost samples for over " << over_s
      << " s: left out of the summary (their lengths are off by centimetres)";
  return why.str();
}

bool holeBetween(const TimingReport& timing, std::size_t first, std::size_t last, double over_s, double upTo_s) {
  return std::any_of(timing.gaps.begin(), timing.gaps.end(), [&](const Gap& g) {
    return g.beforeIndex >= first && g.beforeIndex < last && g.duration_s > over_s && g.duration_s <= upTo_s;
  });
}

TimingReport analyzeTiming(const std::vector<double>& time_s) {
  TimingReport report;
  if (time_s.size() < 2) return report;
  std::vector<double> intervals;
  intervals.reserve(time_s.size() - 1);
  for (std::size_t i = 1; i < time_s.size(); ++i) {
    const double dt = time_s[i] - time_s[i - 1];
    if (dt == 0.0) {
      ++report.repeatedTimestamps;
    } else {
      intervals.push_back(dt);
    }
  }
  if (intervals.empty()) return report;
  std::vector<double> sorted = intervals;
  auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), middle, sorted.end());
  report.medianIntervalS = *middle;
  // A long interval beside a repeated timestamp is clock jitter, not lost data: the repeated sample
  // fills it (x-io's NGIMU writes 0.0075 s then 0 s). Each adjacent zero interval allows one more period.
  const std::size_t last = time_s.size() - 1;
  auto isZero = [&](std::size_t i) { return i >= 1 && i <= last && time_s[i] == time_s[i - 1]; };
  for (std::size_t i = 1; i <= last; ++i) {
    const double dt = time_s[i] - time_s[i - 1];
    const double allowance = 1.0 + (isZero(i - 1) ? 1.0 : 0.0) + (isZero(i + 1) ? 1.0 : 0.0);
    if (dt > kGapFactor * allowance * report.medianIntervalS) {
      report.gaps.push_back(Gap{i - 1, time_s[i - 1] - time_s.front(), dt});  // from the first sample
    }
  }
  return report;
}

std::size_t gapsLongerThan(const TimingReport& timing, double limit_s) {
  return static_cast<std::size_t>(
      std::count_if(timing.gaps.begin(), timing.gaps.end(), [&](const Gap& g) { return g.duration_s > limit_s; }));
}

namespace {
std::string metadataValue(const Recording& recording, const std::string& key) {
  for (const auto& [k, value] : recording.metadata) {
    if (k == key) return value;
  }
  return {};
}
}  // namespace

std::string recordingDevice(const Recording& recording) {
  return metadataValue(recording, "device");
}

std::string recordingStarted(const Recording& recording) {
  return metadataValue(recording, "started");
}

std::vector<double> waypointTimes(const Recording& recording) {
  std::vector<double> times;
  for (const auto& [key, value] : recording.metadata) {
    int number = 0;
    double t = 0;
    if (std::sscanf(value.c_str(), "waypoint %d at device time %lf s", &number, &t) == 2) times.push_back(t);
  }
  std::sort(times.begin(), times.end());
  return times;
}

std::string oppositeFoot(const std::string& footPlacement) {
  return footPlacement == "foot_left" ? "foot_right" : "foot_left";
}

const std::vector<std::string>& knownPlacements() {
  static const std::vector<std::string> known{"foot_right",  "foot_left",  "shank_right", "shank_left",
                                              "thigh_right", "thigh_left", "waist"};
  return known;
}

bool isKnownPlacement(const std::string& placement) {
  const auto& known = knownPlacements();
  return std::find(known.begin(), known.end(), placement) != known.end();
}

double angularRatePercentile(const Recording& si, double fraction) {
  if (si.gyr.empty()) return 0;
  std::vector<double> rates;
  rates.reserve(si.gyr.size());
  for (const Eigen::Vector3d& w : si.gyr) rates.push_back(w.norm());
  const auto index = std::min(rates.size() - 1, static_cast<std::size_t>(static_cast<double>(rates.size()) * fraction));
  const auto at = rates.begin() + static_cast<std::ptrdiff_t>(index);
  std::nth_element(rates.begin(), at, rates.end());
  return *at;
}

Result<void> checkAngularRateRange(const Recording& si) {
  constexpr double kMaxGyroRadps = 4000 * std::numbers::pi / 180;
  const double fastest = angularRatePercentile(si, 0.999);
  if (fastest <= kMaxGyroRadps) return {};
  return fail("the gyroscope reads up to " + std::to_string(std::lround(fastest * 180 / std::numbers::pi)) +
              " deg/s, beyond what any gyroscope measures (4000 deg/s): are its units right (deg/s written as "
              "rad/s)?");
}

Result<void> checkSampleTiming(const Recording& recording, const TimingReport& timing) {
  constexpr double kMinGaitRateHz = 10, kRateTolerance = 1.5;
  const double median = timing.medianIntervalS;
  if (median <= 0) return {};  // fewer than two distinct times: the analyses say it is too short
  const double measured = 1.0 / median;
  std::ostringstream why;
  why << std::setprecision(6);
  const bool tooSlow = measured < kMinGaitRateHz;
  if (const auto declared = recording.headerSampleRateHz;
      declared && *declared > 0 && (measured > kRateTolerance * *declared || *declared > kRateTolerance * measured)) {
    why << "the header declares " << *declared << " Hz but the timestamps are " << median << " s apart (" << measured
        << " Hz): " << (tooSlow ? "is time_s in milliseconds or microseconds?" : "is the header's sample rate right?");
    return fail(why.str());
  }
  if (tooSlow) {
    why << "the samples are " << median << " s apart (" << measured
        << " Hz): gait analysis needs 10 Hz at least (is time_s in milliseconds or microseconds?)";
    return fail(why.str());
  }
  return {};
}

namespace {

// The SI value of one unit of a channel as written, when known (raw counts through their nominal gain).
std::optional<double> siPerUnit(Unit unit, std::optional<double> nominalCounts) {
  if (unit != Unit::Raw) return siFactor(unit);
  if (!nominalCounts || *nominalCounts == 0.0) return std::nullopt;
  return 1.0 / *nominalCounts;
}

// Scales one channel to SI in place, or says why it cannot be.
Result<Unit> scaleChannel(std::vector<Eigen::Vector3d>& values, Unit unit, std::optional<double> nominalCounts,
                          Quantity quantity, const char* name) {
  // A normalised magnetometer keeps its units: heading needs only the field's direction.
  if (unit == Unit::ArbitraryMagnetic) return unit;
  const std::optional<double> factor = siPerUnit(unit, nominalCounts);
  if (!factor && unit == Unit::Raw) {
    return fail(std::string(name) +
                " is in raw counts and the recording has no nominal_gain for it: "
                "apply a calibration file");
  }
  if (!factor) {
    return fail(std::string(name) + " is in '" + std::string(unitName(unit)) +
                "', which needs a calibration to become physical units");
  }
  if (*factor != 1.0) {
    for (Eigen::Vector3d& v : values) v *= *factor;
  }
  return siUnit(quantity);
}

// The smallest values a sensor's range ends at: no accelerometer has a full scale under +-2 g, no gyro one
// under +-125 deg/s. A repeated extreme below these is a quiet axis's quantised value (a slow walk's lateral
// gyro axis sits at its 49 counts, 0.05 rad/s, for a few samples), not a clip.
constexpr double kMinClipAccMps2 = 1.5 * kStandardGravity;
constexpr double kMinClipGyrRadps = 100 * std::numbers::pi / 180;

// Whether the signal climbs past `limit` into the run [first, end) that sits at it: lines through the two
// samples before the run and the two after, carried to its middle, meet beyond the limit by more than 1 % of
// it. A clipped sensor's signal runs on past its limit; a smooth peak whose top the quantisation repeats (a
// slow swing's, sampled fast) flattens out into it and its lines meet at the limit. At the recording's ends it
// cannot be told, and the run counts as a clip.
bool climbsPast(const std::vector<Eigen::Vector3d>& x, int axis, std::size_t first, std::size_t end, double limit) {
  if (first < 2 || end + 2 > x.size()) return true;
  const double sign = limit > 0 ? 1 : -1;  // a minimum is the negated signal's maximum
  const auto at = [&](std::size_t k) { return sign * x[k][axis]; };
  const double middle = 0.5 * static_cast<double>(first + end - 1);
  const double left = at(first - 1) + (at(first - 1) - at(first - 2)) * (middle - static_cast<double>(first - 1));
  const double right = at(end) + (at(end) - at(end + 1)) * (static_cast<double>(end) - middle);
  return std::min(left, right) - sign * limit > 0.01 * std::abs(limit);
}

}  // namespace

std::vector<bool> clippedSamples(const Recording& rec) {
  std::vector<bool> clipped(rec.size(), false);
  const struct {
    const std::vector<Eigen::Vector3d>* values;
    std::optional<double> siPerUnit;
    double minClip;
  } channels[] = {{&rec.acc, siPerUnit(rec.accUnit, rec.nominalGain.acc), kMinClipAccMps2},
                  {&rec.gyr, siPerUnit(rec.gyrUnit, rec.nominalGain.gyr), kMinClipGyrRadps}};
  for (const auto& c : channels) {
    const std::vector<Eigen::Vector3d>& channel = *c.values;
    for (int axis = 0; axis < 3; ++axis) {
      double lo = 0;
      double hi = 0;
      for (const Eigen::Vector3d& v : channel) {
        lo = std::min(lo, v[axis]);
        hi = std::max(hi, v[axis]);
      }
      for (const double limit : {lo, hi}) {
        if (limit == 0) continue;
        if (c.siPerUnit && std::abs(limit * *c.siPerUnit) < c.minClip) continue;  // within any sensor's range
        std::size_t k = 0;
        while (k < channel.size()) {
          std::size_t end = k;
          while (end < channel.size() && channel[end][axis] == limit) ++end;
          if (end - k >= 3 && climbsPast(channel, axis, k, end, limit))
            std::fill(clipped.begin() + static_cast<std::ptrdiff_t>(k),
                      clipped.begin() + static_cast<std::ptrdiff_t>(end), true);
          k = std::max(end, k + 1);
        }
      }
    }
  }
  return clipped;
}

Result<Recording> toSi(const Recording& recording) {
  Recording out = recording;
  if (out.clipped.size() != out.size()) out.clipped = clippedSamples(recording);
  auto acc = scaleChannel(out.acc, out.accUnit, out.nominalGain.acc, Quantity::Acceleration, "acc");
  if (!acc) return tl::unexpected(acc.error());
  auto gyr = scaleChannel(out.gyr, out.gyrUnit, out.nominalGain.gyr, Quantity::AngularRate, "gyr");
  if (!gyr) return tl::unexpected(gyr.error());
  out.accUnit = *acc;
  out.gyrUnit = *gyr;
  if (out.hasMag()) {
    if (out.magUnit == Unit::Raw) out.magNominalOnly = true;
    auto mag = scaleChannel(out.mag, out.magUnit, out.nominalGain.mag, Quantity::MagneticField, "mag");
    if (!mag) return tl::unexpected(mag.error());
    out.magUnit = *mag;
  }
  return out;
}

}  // namespace passo
