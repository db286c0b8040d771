#include "io/analysis_json.h"

#include <cmath>

#include "estimation/version.h"
#include "io/json_util.h"

namespace passo {

namespace {

using Json = nlohmann::ordered_json;

Json optional(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}

Json statisticJson(const Statistic& s) {
  if (s.n == 0) return {{"mean", nullptr}, {"sd", nullptr}, {"cv_pct", nullptr}, {"n", 0}};
  return {{"mean", s.mean}, {"sd", s.sd}, {"cv_pct", s.cvPct}, {"n", s.n}};
}

}  // namespace

std::vector<std::string> flagNames(const StrideFlags& flags) {
  std::vector<std::string> names;
  if (flags.partial) names.emplace_back("partial");
  if (flags.turn) names.emplace_back("turn");
  if (flags.saturated) names.emplace_back("saturated");
  if (flags.lowQuality) names.emplace_back("low_quality");
  if (flags.backward) names.emplace_back("backward");
  if (flags.excluded) names.emplace_back("excluded");
  return names;
}

Json inputJson(const std::string& inputFile, std::size_t samples, double sampleRateHz, double duration_s,
               const TimingReport& timing) {
  Json gaps = Json::array();
  for (const Gap& g : timing.gaps) gaps.push_back({{"start_s", g.start_s}, {"duration_s", g.duration_s}});
  return {{"file", inputFile},        {"samples", samples}, {"sample_rate_hz", sampleRateHz},
          {"duration_s", duration_s}, {"gaps", gaps},       {"repeated_timestamps", timing.repeatedTimestamps}};
}

Json summaryJson(const GaitSummary& s) {
  return {{"strides", s.strides},
          {"strides_found", s.stridesFound},
          {"distance_m", s.distance_m},
          {"duration_s", s.duration_s},
          {"cadence_strides_per_min", optional(s.cadenceStridesPerMin)},
          {"stride_length_m", statisticJson(s.strideLength_m)},
          {"stride_time_s", statisticJson(s.strideTime_s)},
          {"speed_mps", statisticJson(s.speed_mps)},
          {"stance_pct", statisticJson(s.stancePct)},
          {"swing_pct", statisticJson(s.swingPct)},
          {"incline_pct", statisticJson(s.inclinePct)},
          {"altitude_change_m", s.altitudeChange_m},
          {"summary_rule", "strides with no flag (partial, turn, saturated, low_quality, backward, excluded)"}};
}

Json analysisJson(const FootAnalysis& a, const std::string& inputFile) {
  const Json summary = summaryJson(a.summary);

  Json strides = Json::array();
  for (const StrideResult& r : a.strides) {
    strides.push_back({{"index", r.index},
                       {"start_s", r.start_s},
                       {"end_s", r.end_s},
                       {"heel_strike_s", optional(r.heelStrike_s)},
                       {"foot_flat_s", r.footFlat_s},
                       {"heel_off_s", r.heelOff_s},
                       {"toe_off_s", optional(r.toeOff_s)},
                       {"length_m", r.length_m},
                       {"duration_s", optional(r.duration_s)},
                       {"speed_mps", optional(r.speed_mps)},
                       {"stance_pct", optional(r.stancePct)},
                       {"swing_pct", optional(r.swingPct)},
                       {"incline_pct", r.inclinePct},
                       {"height_change_m", r.heightChange_m},
                       {"max_clearance_m", r.maxClearance_m},
                       {"start_position_m", toJson(r.startPosition_m)},
                       {"end_position_m", toJson(r.endPosition_m)},
                       {"foot_strike_angle_deg", optional(r.footStrikeAngleDeg)},
                       {"toe_off_angle_deg", optional(r.toeOffAngleDeg)},
                       {"turn_deg", r.turnDeg},
                       {"lateral_deviation_m", r.lateralDeviation_m},
                       {"flags", flagNames(r.flags)},
                       {"used_in_summary", !r.flags.any()}});
  }

  // The path at no more than 50 Hz: enough for any plot, small enough for an hour of walking.
  const NavigationSolution& nav = a.navigation;
  const auto every = static_cast<std::size_t>(std::max(1.0, std::ceil(a.sampleRateHz / 50)));
  Json time = Json::array();
  Json position = Json::array();
  for (std::size_t k = 0; k < nav.time_s.size(); k += every) {
    time.push_back(nav.time_s[k]);
    position.push_back(toJson(nav.position_m[k]));
  }

  return {{"format", "passo-analysis"},
          {"version", 1},
          {"algorithm_version", std::string(algorithmVersion())},
          {"input", inputJson(inputFile, a.samples, a.sampleRateHz, a.duration_s, a.timing)},
          {"summary", summary},
          {"strides", strides},
          {"trajectory",
           {{"frame", nav.headingFromMagnetometer ? "ENU (magnetic north)" : "x along the first stride, z up"},
            {"time_s", time},
            {"position_m", position}}},
          {"quality",
           {{"warnings", a.warnings},
            {"magnetometer_heading_updates", nav.magUpdates},
            {"magnetometer_rejected", nav.magRejected},
            {"sagittal_share", a.footFrame.sagittalShare},
            {"accel_bias_mps2", toJson(nav.accBias)},
            {"gyro_bias_radps", toJson(nav.gyrBias)}}}};
}

}  // namespace passo
