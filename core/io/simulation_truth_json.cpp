#include "io/simulation_truth_json.h"

#include <cmath>

#include "io/calibration_json.h"
#include "io/json_util.h"

namespace passo {

nlohmann::ordered_json simulationTruthJson(const SimulatedSession& s) {
  const ImuModel& m = s.model;
  // The ideal calibration: exactly the unit's model.
  Calibration ideal = truthCalibration(m, s.site.fieldUt);
  ideal.device = "passo-sim-unit-" + std::to_string(s.seed);
  ideal.created = "simulated";

  nlohmann::ordered_json orientation = nlohmann::ordered_json::array();
  const auto every = static_cast<std::size_t>(std::max(1.0, std::round(s.sampleRateHz / 10)));
  for (std::size_t i = 0; i < s.truth.size(); i += every) {
    const auto& q = s.truth[i].sensorToNav;
    orientation.push_back({s.truth[i].time_s, q.w(), q.x(), q.y(), q.z()});
  }
  nlohmann::ordered_json strides = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < s.strides.size(); ++i) {
    const StrideTruth& t = s.strides[i];
    auto time = [](double v) { return v >= 0 ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); };
    strides.push_back(
        {{"index", i},
         {"heel_strike_s", t.heelStrike_s},
         {"foot_flat_s", t.footFlat_s},
         {"heel_off_s", time(t.heelOff_s)},
         {"toe_off_s", time(t.toeOff_s)},
         {"length_m", t.length_m},
         {"duration_s", t.duration_s > 0 ? nlohmann::ordered_json(t.duration_s) : nlohmann::ordered_json(nullptr)},
         {"height_change_m", t.heightChange_m},
         {"turn_deg", t.turnDeg},
         {"start_position_m", toJson(t.startPosition_m)},
         {"end_position_m", toJson(t.endPosition_m)}});
  }
  nlohmann::ordered_json path = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < s.truth.size(); i += every) path.push_back(toJson(s.truth[i].position_m));
  return {
      {"format", "passo-truth"},
      {"version", 1},
      {"scenario", s.scenario},
      {"seed", s.seed},
      {"sample_rate_hz", s.sampleRateHz},
      {"site", {{"gravity_mps2", s.site.gravityMps2}, {"field_uT", s.site.fieldUt}, {"dip_deg", s.site.dipDeg}}},
      {"calibration", calibrationJson(ideal)},
      {"model",
       {{"accel", {{"noise_mps2", m.accel.noiseMps2}, {"lsb_counts", m.accel.lsbCounts}}},
        {"gyro",
         {{"noise_radps", m.gyro.noiseRadps},
          {"bias_instability_radps", m.gyro.biasInstability.sigma},
          {"bias_correlation_s", m.gyro.biasInstability.tauS},
          {"warmup_drift_radps", m.gyro.warmupDriftRadps}}},
        {"mag", {{"noise_uT", m.mag.noiseUt}}}}},
      {"orientation_wxyz", {{"columns", {"time_s", "w", "x", "y", "z"}}, {"rows", orientation}}},
      {"position_m_10hz", path},
      {"distance_m", s.distance_m},
      {"strides", strides},
  };
}

}  // namespace passo
