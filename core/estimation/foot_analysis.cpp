#include "estimation/foot_analysis.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <optional>
#include <sstream>

#include "estimation/gyro_axes_check.h"

namespace passo {

namespace {

// Without a magnetometer heading is arbitrary: turn the solution about z so that the first stride goes
// along +x (interfaces.md), and move the start to the origin.
void alignToFirstStride(NavigationSolution& nav, const std::vector<Stance>& stances) {
  const Eigen::Vector3d origin = nav.position_m.front();
  for (Eigen::Vector3d& p : nav.position_m) p -= origin;
  if (nav.headingFromMagnetometer) return;
  for (std::size_t i = 1; i < stances.size(); ++i) {
    const Eigen::Vector3d d = nav.position_m[stances[i].first] - nav.position_m[stances[i - 1].last];
    if (d.head<2>().norm() < 0.2) continue;
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(-std::atan2(d.y(), d.x()), Eigen::Vector3d::UnitZ()));
    for (std::size_t k = 0; k < nav.position_m.size(); ++k) {
      nav.position_m[k] = turn * nav.position_m[k];
      nav.velocity_mps[k] = turn * nav.velocity_mps[k];
      nav.sensorToNav[k] = turn * nav.sensorToNav[k];
    }
    return;
  }
}

// The specific force while the gyroscope shows the sensor at rest (under 0.2 rad/s for 0.1 s or more):
// the median |f| over those samples, or nothing when they add up to under 0.3 s. A sensor at rest reads
// 1 g whatever its orientation, so another value is an accelerometer in the wrong units or badly
// calibrated, not a foot that never stands still.
std::optional<double> accelerationAtGyroRest(const Recording& si) {
  constexpr double kQuietRadps = 0.2, kMinRunS = 0.1, kMinTotalS = 0.3;
  std::vector<double> magnitudes;
  double total = 0;
  std::size_t begin = 0;
  for (std::size_t k = 0; k <= si.size(); ++k) {
    if (k < si.size() && si.gyr[k].norm() < kQuietRadps) continue;
    if (k > begin + 1 && si.time_s[k - 1] - si.time_s[begin] >= kMinRunS) {
      for (std::size_t i = begin; i < k; ++i) magnitudes.push_back(si.acc[i].norm());
      total += si.time_s[k - 1] - si.time_s[begin];
    }
    begin = k + 1;
  }
  if (total < kMinTotalS) return std::nullopt;
  auto middle = magnitudes.begin() + static_cast<std::ptrdiff_t>(magnitudes.size() / 2);
  std::nth_element(magnitudes.begin(), middle, magnitudes.end());
  return *middle;
}

// A foot's swing turns it at 200-1000 deg/s. When the accelerometer shows movement (|f| spread over more
// than 1 m/s^2) but the gyroscope never exceeds 30 deg/s, its values are likely rad/s written as deg/s:
// the clause that says so, after the reason an analysis found no stride. Empty otherwise.
std::string slowGyroHint(const Recording& si) {
  constexpr double kSlowRadps = 30 * std::numbers::pi / 180, kMovingSpreadMps2 = 1.0;
  double fastest = 0, sum = 0, sumSq = 0;
  for (std::size_t k = 0; k < si.size(); ++k) {
    fastest = std::max(fastest, si.gyr[k].norm());
    const double f = si.acc[k].norm();
    sum += f;
    sumSq += f * f;
  }
  const double n = static_cast<double>(si.size());
  const double spread = n > 1 ? std::sqrt(std::max(0.0, sumSq / n - (sum / n) * (sum / n))) : 0.0;
  if (fastest >= kSlowRadps || spread <= kMovingSpreadMps2) return {};
  std::ostringstream hint;
  hint << std::fixed << std::setprecision(1) << ", and the gyroscope never turns faster than "
       << fastest * 180 / std::numbers::pi
       << " deg/s while the accelerometer shows movement: are its units right (rad/s written as deg/s)?";
  return hint.str();
}

// When the gyroscope's axes are not the accelerometer's (gyro_axes_check.h): the clause that says which
// reading of them brings the foot to rest, after the reason an analysis found no stride. Empty otherwise.
std::string gyroAxesHint(const Recording& si, const std::vector<Stance>& stances) {
  const auto mismatch = gyroAxesMismatch(si, stances);
  if (!mismatch) return {};
  std::ostringstream hint;
  hint << std::fixed << std::setprecision(2) << ": the gyroscope's axes do not seem to be the accelerometer's: read as "
       << describeAxes(mismatch->axes) << ", the movements come to rest at the next stance (" << mismatch->remappedMps
       << " m/s left, " << mismatch->asRecordedMps
       << " m/s as recorded): check how the device or its export maps the gyroscope's axes";
  return hint.str();
}

// An accelerometer this far off 1 g at rest is worth a calibration (a gain error is a stride length
// error); this far off, it is in the wrong units or not calibrated at all, and no stance can be found.
constexpr double kRestReadingTolerance = 0.03;
constexpr double kWrongReadingTolerance = 0.1;

// Under this medianStillShare (zero_velocity.h: a foot 20-27 %, a thigh 3-8 %) the sensor is not on a foot:
// integrated between a thigh's still instants, its "strides" are a few centimetres long.
constexpr double kMinFootFlatShare = 0.12;

// A gyroscope at rest reads about 0 (its bias: a fraction of a degree a second). One that never reads under
// 30 deg/s, not even for the 1 % of the recording when it turns slowest, is not one on a walking foot, which
// stands still at every stride: most likely the columns are swapped (the accelerometer's 9.8 m/s^2 read as
// 560 deg/s) or its bias is far off.
constexpr double kNeverStillRadps = 30 * std::numbers::pi / 180;

// Why no stance was found: the accelerometer's reading at rest when the gyroscope shows rest moments, a
// gyroscope that never rests, else the sensor's motion.
Error noStanceError(const Recording& si, double gravityMps2) {
  if (const auto rest = accelerationAtGyroRest(si);
      rest && std::abs(*rest / gravityMps2 - 1) > kWrongReadingTolerance) {
    std::ostringstream why;
    why << std::fixed << std::setprecision(2) << "the accelerometer reads " << *rest / gravityMps2 << " g ("
        << std::setprecision(1) << *rest
        << " m/s^2) while the gyroscope shows the sensor at rest, where it must read 1 g: are the recording's units "
           "or its calibration right?";
    return Error{why.str(), {}, 0, 0};
  }
  if (const double slowest = angularRatePercentile(si, 0.01); slowest > kNeverStillRadps) {
    return Error{"the foot never stands still: the gyroscope never reads under " +
                     std::to_string(std::lround(slowest * 180 / std::numbers::pi)) +
                     " deg/s, where a sensor at rest reads about 0: are the columns right (the accelerometer's in "
                     "the gyroscope's?), or its bias?",
                 {},
                 0,
                 0};
  }
  return Error{"the foot never stands still: no zero-velocity period (is the sensor on a foot?)", {}, 0, 0};
}

}  // namespace

Result<FootAnalysis> analyzeFoot(const Recording& si, const FootAnalysisSettings& settings) {
  FootAnalysis out;
  out.samples = si.size();
  out.sampleRateHz = si.sampleRateHz();
  out.start_s = si.time_s.empty() ? 0 : si.time_s.front();
  out.waypoints_s = waypointTimes(si);
  out.duration_s = si.durationS();
  out.timing = analyzeTiming(si.time_s);
  if (auto ok = checkSampleTiming(si, out.timing); !ok) return tl::unexpected(ok.error());
  if (out.duration_s < settings.minDurationS) {
    std::ostringstream why;
    why << std::fixed << std::setprecision(2) << "the recording is too short to analyse: " << out.duration_s
        << " s (at least " << std::defaultfloat << settings.minDurationS << " s)";
    return fail(why.str());
  }
  if (auto ok = checkAngularRateRange(si); !ok) return tl::unexpected(ok.error());
  out.stationary = detectZeroVelocity(si, settings.zeroVelocity);
  const std::vector<Stance> stances = stancesOf(out.stationary);
  if (stances.empty()) {
    return tl::unexpected(noStanceError(si, settings.zeroVelocity.gravityMps2));
  }
  if (stances.size() < 2) {
    const std::string hint = slowGyroHint(si);
    return fail("no walking found: the foot never left the ground" + (hint.empty() ? " (only standing?)" : hint));
  }

  if (const auto share = medianStillShare(si, stances); share && *share < kMinFootFlatShare) {
    return fail("the sensor stands still for only " + std::to_string(std::lround(100 * *share)) +
                " % of each gait cycle, where a foot stands still through its foot-flat (20-30 %): is the "
                "sensor on the thigh or the shank (analyse it with that placement), or has this gait no foot-flat "
                "to measure strides from?");
  }

  // The magnetometer steers the heading only when it is the site's field: calibrated, and passing the
  // strength and dip checks at most stances. A field that fails them at most stances is not the site's,
  // and the few stances it passes at are chance: their headings would steer the walk (an uncalibrated
  // unit's loop at 200 Hz came out 13 % long, 1.6 % short on the gyro alone), so the walk is navigated
  // again on the gyro alone.
  NavigationSettings navigation = settings.navigation;
  if (si.magNominalOnly) navigation.useMagnetometer = false;
  auto nav = navigate(si, out.stationary, navigation);
  if (!nav) return tl::unexpected(nav.error());
  const bool fieldDisturbed = navigation.useMagnetometer && si.hasMag() && nav->magRejected > nav->magUpdates;
  if (fieldDisturbed) {
    navigation.useMagnetometer = false;
    nav = navigate(si, out.stationary, navigation);
    if (!nav) return tl::unexpected(nav.error());
  }
  out.navigation = std::move(*nav);
  alignToFirstStride(out.navigation, stances);

  out.footFrame = estimateFootFrame(si, out.stationary, out.navigation);
  out.pitchRate_radps = pitchRate(si, out.footFrame);
  out.pitchAngle_rad = pitchAngle(out.navigation, out.footFrame);
  out.events = detectGaitEvents(out.navigation.time_s, out.pitchRate_radps, stances);
  out.clipped = si.clipped.size() == si.size() ? si.clipped : clippedSamples(si);
  out.strideSettings = settings.strides;
  out.strides = strideParameters(out.navigation, out.footFrame, out.pitchAngle_rad, out.events, out.clipped, out.timing,
                                 settings.strides);
  out.summary = summarize(out.strides);

  const auto valid =
      std::count_if(out.strides.begin(), out.strides.end(), [](const StrideResult& s) { return !s.flags.lowQuality; });
  const auto clippedStrides =
      std::count_if(out.strides.begin(), out.strides.end(), [](const StrideResult& s) { return s.flags.saturated; });
  if (valid == 0 && clippedStrides > 0) {
    return fail("no valid stride: a sensor axis was at its limit (saturated) in " + std::to_string(clippedStrides) +
                " of " + std::to_string(out.strides.size()) +
                " swings, so they cannot be tracked: this walk needs a sensor with a wider range");
  }
  if (valid == 0) {
    std::string hint = slowGyroHint(si);
    if (hint.empty()) hint = gyroAxesHint(si, stances);
    return fail("no valid stride found in " + std::to_string(out.strides.size()) + " stance-to-stance movements" +
                (hint.empty() ? ": is the sensor on a foot, and did the patient walk?" : hint));
  }
  // A walking foot turns mostly about its lateral axis (x-io's foot: 84 % of the swing rotation); a
  // sensor waved in the hand or lying loose does not.
  if (out.footFrame.sagittalShare < 0.5) {
    return fail("the movements between the still moments do not rotate about one axis as a foot's swings do (" +
                std::to_string(static_cast<int>(100 * out.footFrame.sagittalShare)) +
                " % about the main axis): is the sensor on a foot?");
  }
  out.warnings.insert(out.warnings.end(), si.warnings.begin(), si.warnings.end());
  if (out.footFrame.sagittalShare < 0.7) {
    out.warnings.push_back("the swings do not rotate mostly about one axis: is the sensor firmly on the foot?");
  }
  // A short hole (a few lost samples) is integrated across; a gap is not, and its stride is flagged.
  const std::size_t gaps = out.navigation.gapsBefore.size();
  if (gaps > 0) {
    std::ostringstream why;
    why << gaps << " gap(s) over " << settings.navigation.maxIntegrationGapS
        << " s in the recording: no stride is measured across a gap";
    if (out.summary.distanceAcrossGaps_m > 0) {
      why << "; " << std::fixed << std::setprecision(1) << out.summary.distanceAcrossGaps_m
          << " m of the distance walked is their time at the walk's mean speed";
    }
    out.warnings.push_back(why.str());
  }
  if (out.timing.gaps.size() > gaps) {
    std::ostringstream why;
    why << out.timing.gaps.size() - gaps << " short hole(s) in the recording (under "
        << settings.navigation.maxIntegrationGapS << " s: lost samples) integrated across";
    out.warnings.push_back(why.str());
  }
  if (const auto holed =
          std::count_if(out.strides.begin(), out.strides.end(), [](const StrideResult& s) { return s.holeInSwing; });
      holed > 0) {
    out.warnings.push_back(lostSamplesWarning(static_cast<std::size_t>(holed), settings.strides.maxSwingHoleS));
  }
  if (const auto rest = accelerationAtGyroRest(si);
      rest && std::abs(*rest / settings.zeroVelocity.gravityMps2 - 1) > kRestReadingTolerance) {
    std::ostringstream why;
    why << std::fixed << std::setprecision(3) << "the accelerometer reads " << *rest / settings.zeroVelocity.gravityMps2
        << " g at rest, not 1 g: its calibration is off (stride lengths may be off by as much): calibrate the unit";
    out.warnings.push_back(why.str());
  }
  if (clippedStrides > 0) {
    out.warnings.push_back(std::to_string(clippedStrides) +
                           " strides with a sensor axis at its limit (saturated): left out of the summary; this walk "
                           "needs a sensor with a wider range");
  }
  if (out.summary.strides == 0) {
    out.warnings.push_back("no stride qualifies for the summary (all are partial, turns or low quality)");
  }
  if (si.hasMag() && si.magNominalOnly && settings.navigation.useMagnetometer) {
    out.warnings.push_back(
        "the magnetometer has no calibration (its nominal gain only, no hard- and soft-iron correction): heading "
        "from the gyro only; calibrate it (the magnetometer rotation) to have the heading from it");
  } else if (fieldDisturbed) {
    out.warnings.push_back("the magnetic field was disturbed at most stances: heading from the gyro only");
  }
  return out;
}

}  // namespace passo
