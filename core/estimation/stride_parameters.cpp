#include "estimation/stride_parameters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace passo {

namespace {

constexpr double kDeg = 180 / std::numbers::pi;

Eigen::Vector3d meanPosition(const NavigationSolution& nav, const Stance& s) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t k = s.first; k <= s.last; ++k) sum += nav.position_m[k];
  return sum / static_cast<double>(s.last - s.first + 1);
}

double wrapAngle(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

// Largest height of the swing above, and distance beside, the straight line between the two stances.
void swingShape(const NavigationSolution& nav, std::size_t from, std::size_t to, const Eigen::Vector3d& a,
                const Eigen::Vector3d& b, double& clearance, double& lateral) {
  const Eigen::Vector2d line = (b - a).head<2>();
  const double length = line.norm();
  clearance = 0;
  lateral = 0;
  if (length < 1e-6) return;
  const Eigen::Vector2d along = line / length;
  for (std::size_t k = from; k <= to; ++k) {
    const Eigen::Vector3d d = nav.position_m[k] - a;
    const double progress = std::clamp(d.head<2>().dot(along) / length, 0.0, 1.0);
    clearance = std::max(clearance, d.z() - progress * (b.z() - a.z()));
    lateral = std::max(lateral, std::abs(along.x() * d.y() - along.y() * d.x()));
  }
}

}  // namespace

Statistic statistic(const std::vector<double>& values) {
  Statistic s;
  s.n = values.size();
  if (values.empty()) return s;
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double sq = 0;
  for (double v : values) sq += (v - s.mean) * (v - s.mean);
  s.sd = values.size() > 1 ? std::sqrt(sq / static_cast<double>(values.size() - 1)) : 0.0;
  s.cvPct = s.mean != 0 ? 100 * s.sd / std::abs(s.mean) : 0.0;
  return s;
}

std::vector<StrideResult> strideParameters(const NavigationSolution& nav, const FootFrame& frame,
                                           const std::vector<double>& pitch, const std::vector<StanceEvents>& events,
                                           const std::vector<bool>& clipped, const TimingReport& timing,
                                           const StrideSettings& settings) {
  std::vector<StrideResult> strides;
  const auto& t = nav.time_s;
  for (std::size_t i = 1; i < events.size(); ++i) {
    const StanceEvents& before = events[i - 1];
    const StanceEvents& after = events[i];
    StrideResult s;
    s.index = strides.size();
    s.start_s = before.footFlat_s;
    s.end_s = after.footFlat_s;
    s.footFlat_s = after.footFlat_s;
    s.heelOff_s = before.heelOff_s;
    s.heelStrike_s = after.heelStrike_s;
    s.toeOff_s = before.toeOff_s;
    s.startPosition_m = meanPosition(nav, before.stance);
    s.endPosition_m = meanPosition(nav, after.stance);
    const Eigen::Vector3d d = s.endPosition_m - s.startPosition_m;
    s.length_m = d.head<2>().norm();
    s.heightChange_m = d.z();
    s.inclinePct = s.length_m > 0 ? 100 * d.z() / s.length_m : 0;
    if (after.heelStrike_s && before.heelStrike_s) s.duration_s = *after.heelStrike_s - *before.heelStrike_s;
    // A first stride has no stride time (no heel strike before it), so no speed: its time from the
    // start of a standing still would make one up (0.07 m/s on x-io's short walk).
    if (s.duration_s && *s.duration_s > 0) s.speed_mps = s.length_m / *s.duration_s;
    if (s.duration_s && s.toeOff_s && *s.duration_s > 0) {
      s.stancePct = 100 * (*s.toeOff_s - *before.heelStrike_s) / *s.duration_s;
      s.swingPct = 100 * (*s.heelStrike_s - *s.toeOff_s) / *s.duration_s;
    }
    if (after.heelStrikeSample) s.footStrikeAngleDeg = pitch[*after.heelStrikeSample] * kDeg;
    if (before.toeOffSample) s.toeOffAngleDeg = pitch[*before.toeOffSample] * kDeg;
    s.turnDeg =
        wrapAngle(footHeading(nav, frame, after.stance.first) - footHeading(nav, frame, before.stance.last)) * kDeg;
    swingShape(nav, before.stance.last, after.stance.first, s.startPosition_m, s.endPosition_m, s.maxClearance_m,
               s.lateralDeviation_m);

    // Flags (the summary's exclusion rule, gait_result.h).
    const double beforeS = t[before.stance.last] - t[before.stance.first];
    const double afterS = t[after.stance.last] - t[after.stance.first];
    s.flags.partial = i == 1 || i + 1 == events.size() || beforeS >= settings.standingS ||
                      afterS >= settings.standingS || !s.duration_s;
    s.flags.turn = std::abs(s.turnDeg) > kTurnDeg;
    // Against the foot's heading by more than 120 degrees: the person stepped back.
    const double heading = footHeading(nav, frame, before.stance.last);
    s.flags.backward = s.length_m > settings.minLengthM &&
                       d.head<2>().dot(Eigen::Vector2d(std::cos(heading), std::sin(heading))) < -0.5 * s.length_m;
    s.flags.saturated =
        std::any_of(clipped.begin() + static_cast<std::ptrdiff_t>(before.stance.last),
                    clipped.begin() + static_cast<std::ptrdiff_t>(after.stance.first) + 1, [](bool c) { return c; });
    const bool gap = std::any_of(nav.gapsBefore.begin(), nav.gapsBefore.end(),
                                 [&](std::size_t g) { return g > before.stance.first && g <= after.stance.last; });
    const auto residual = std::find_if(nav.zuptResidualMps.begin(), nav.zuptResidualMps.end(),
                                       [&](const auto& r) { return r.first == after.stance.first; });
    const bool untracked = residual != nav.zuptResidualMps.end() && residual->second > settings.maxZuptResidualMps;
    s.acrossGap = gap;
    s.holeInSwing = !gap && holeBetween(timing, before.stance.last, after.stance.first, settings.maxSwingHoleS,
                                        std::numeric_limits<double>::infinity());
    s.flags.lowQuality = gap || s.holeInSwing || untracked || s.length_m < settings.minLengthM ||
                         s.length_m > settings.maxLengthM ||
                         (s.duration_s && (*s.duration_s <= 0 || *s.duration_s > settings.maxStrideTimeS)) ||
                         !s.heelStrike_s || !s.toeOff_s;
    strides.push_back(s);
  }
  return strides;
}

GaitSummary summarize(const std::vector<StrideResult>& strides) {
  GaitSummary g;
  g.stridesFound = strides.size();
  std::vector<double> length, time, speed, stance, swing, incline;
  for (const StrideResult& s : strides) {
    if (!s.acrossGap) g.distance_m += s.length_m;
    g.altitudeChange_m += s.heightChange_m;
    if (s.flags.any()) continue;
    ++g.strides;
    length.push_back(s.length_m);
    if (s.duration_s) time.push_back(*s.duration_s);
    if (s.speed_mps) speed.push_back(*s.speed_mps);
    if (s.stancePct) stance.push_back(*s.stancePct);
    if (s.swingPct) swing.push_back(*s.swingPct);
    incline.push_back(s.inclinePct);
  }
  if (!strides.empty()) g.duration_s = strides.back().end_s - strides.front().start_s;
  g.strideLength_m = statistic(length);
  g.strideTime_s = statistic(time);
  g.speed_mps = statistic(speed);
  g.stancePct = statistic(stance);
  g.swingPct = statistic(swing);
  g.inclinePct = statistic(incline);
  // A stride across a gap has lost part of its swing: its length is unknown (measured, it is off by the
  // swing's motion in the gap). For the distance walked (a 6-minute walk's result) its time counts at
  // the walk's mean speed; without a measured stride, its length as measured.
  for (const StrideResult& s : strides) {
    if (!s.acrossGap) continue;
    const double d = g.speed_mps.n > 0 ? g.speed_mps.mean * (s.end_s - s.start_s) : s.length_m;
    g.distance_m += d;
    g.distanceAcrossGaps_m += d;
  }
  if (g.strideTime_s.n > 0 && g.strideTime_s.mean > 0) g.cadenceStridesPerMin = 60 / g.strideTime_s.mean;
  return g;
}

}  // namespace passo
