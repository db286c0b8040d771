#include "estimation/placement_analysis.h"

#include <sstream>

#include "estimation/leg_segment_analysis.h"
#include "estimation/waist_analysis.h"

namespace passo {

namespace {

Side sideOf(const std::string& placement) {
  if (placement.ends_with("_left")) return Side::Left;
  if (placement.ends_with("_right")) return Side::Right;
  return Side::Unknown;
}

Result<WaistSettings> waistSettingsOf(const SegmentModelInputs& m) {
  WaistSettings s;
  s.pendulumLength_m = waistPendulumLength(m.body);
  s.k = m.k;
  if (m.lengthModel == "peak-to-peak") {
    s.model = WaistLengthModel::PeakToPeak;
  } else if (!m.lengthModel.empty() && m.lengthModel != "pendulum") {
    return fail("unknown length model '" + m.lengthModel + "' (pendulum or peak-to-peak)");
  }
  return s;
}

LegSegmentSettings legSettingsOf(const SegmentModelInputs& m) {
  LegSegmentSettings s;
  s.legLength_m = legLength(m.body);
  s.thighLength_m = thighLength(m.body);
  s.shankLength_m = shankLength(m.body);
  s.k = m.k;
  return s;
}

// Stride lengths from stride times through the person's speed regression, in place of the placement's
// own model; the summary again.
void applySpeedRegression(SegmentAnalysis& a, const SpeedRegression& r) {
  for (SegmentStride& s : a.strides) {
    s.length_m = r.strideLengthFromTime(s.duration_s);
    s.speed_mps = s.length_m ? std::optional<double>(*s.length_m / s.duration_s) : std::nullopt;
    if (!s.length_m || *s.length_m < 0.1 || *s.length_m > 2.8) s.flags.lowQuality = true;
  }
  // The lengths are the regression's now: what was said of the model's lengths no longer holds.
  std::erase_if(a.warnings, [](const std::string& w) {
    return w.starts_with("no stride length") || w.starts_with("stride length from the general constant");
  });
  std::ostringstream model;
  model << "personal speed regression L = " << r.slope << " V + " << r.intercept
        << " m (the seed's walking-speed calibration), from each stride's time";
  a.lengthModel = model.str();
  a.summary = summarizeSegment(a.strides, a.bouts, a.placement == "waist" ? 1.0 : 2.0);
}

}  // namespace

std::string lengthModelName(const std::string& placement, const SegmentModelInputs& m) {
  if (m.speedRegression) return "speed-regression";
  if (placement == "waist") return m.lengthModel.empty() ? "pendulum" : m.lengthModel;
  return m.thigh ? "double-segment" : "pendulum";
}

bool constantApplies(const std::string& placement, const SegmentModelInputs& inputs, const std::string& model) {
  return placement == "waist" || model == lengthModelName(placement, inputs);
}

bool applyPersonalModel(const std::string& placement, const std::string& lengthModel, double k,
                        const std::optional<SpeedRegression>& speedRegression, SegmentModelInputs& inputs) {
  if (speedRegression) {
    inputs.speedRegression = speedRegression;
    return true;
  }
  if (!constantApplies(placement, inputs, lengthModel)) return false;
  inputs.k = k;
  if (placement == "waist") inputs.lengthModel = lengthModel;
  return true;
}

Result<std::vector<double>> calibrationWalkLengths(const Recording& si, const std::string& placement,
                                                   const SegmentModelInputs& m) {
  if (placement == "waist") {
    auto s = waistSettingsOf(m);
    if (!s) return tl::unexpected(s.error());
    return waistUnitSteps(si, *s);
  }
  if (!m.thigh) return legUnitStrides(si, placement, legSettingsOf(m));
  SegmentModelInputs unit = m;
  unit.k = 1.0;
  auto a = analyzeSegmentPlacement(si, placement, unit);
  if (!a) return tl::unexpected(a.error());
  std::vector<double> lengths;
  for (const SegmentStride& stride : a->strides) {
    if (stride.length_m) lengths.push_back(*stride.length_m);
  }
  return lengths;
}

Result<SegmentAnalysis> analyzeSegmentPlacement(const Recording& si, const std::string& placement,
                                                const SegmentModelInputs& m) {
  if (m.speedRegression) {
    SegmentModelInputs events = m;
    events.speedRegression.reset();
    auto a = analyzeSegmentPlacement(si, placement, events);
    if (a) applySpeedRegression(*a, *m.speedRegression);
    return a;
  }
  if (placement == "waist") {
    auto s = waistSettingsOf(m);
    if (!s) return tl::unexpected(s.error());
    return analyzeWaist(si, *s);
  }
  if (!placement.starts_with("shank_") && !placement.starts_with("thigh_")) {
    return fail("placement '" + placement + "' is not a shank, thigh or lower-back placement");
  }
  const LegSegmentSettings s = legSettingsOf(m);
  if (m.thigh) {
    if (!placement.starts_with("shank")) return fail("--thigh goes with a shank recording");
    return analyzeShankWithThigh(si, *m.thigh, sideOf(placement), s);
  }
  return placement.starts_with("shank") ? analyzeShank(si, sideOf(placement), s)
                                        : analyzeThigh(si, sideOf(placement), s);
}

Result<CalibrationWalkPoint> calibrationWalkPoint(const Recording& si, const std::string& placement,
                                                  const SegmentModelInputs& inputs, double distance_m) {
  if (!(distance_m > 0)) return fail("the calibration walk's distance must be positive");
  // The walk is timed by its contacts alone: no length model, so no thigh (it was worn on one walk at most,
  // and the shank's contacts are the same with it or without).
  SegmentModelInputs events = inputs;
  events.speedRegression.reset();
  events.thigh.reset();
  auto a = analyzeSegmentPlacement(si, placement, events);
  if (!a) return tl::unexpected(a.error());
  if (a->bouts.size() != 1) {
    return fail("a calibration walk is one walking bout through the distance; this one has " +
                std::to_string(a->bouts.size()));
  }
  const std::vector<double>& ic = a->initialContacts_s;
  const double stepsPerInterval = placement == "waist" ? 1.0 : 2.0;
  const double intervals = static_cast<double>(ic.size()) - 1;
  if (intervals * stepsPerInterval < 4) return fail("too few steps in the calibration walk to time it");
  CalibrationWalkPoint p;
  p.speed_mps = distance_m / (ic.back() - ic.front());
  p.strideLength_m = distance_m / (intervals * stepsPerInterval / 2);
  return p;
}

}  // namespace passo
