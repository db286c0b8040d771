#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace passo {

// Why a stride is left out of the summary (the documented rule: a stride counts only when none is set).
struct StrideFlags {
  bool partial = false;     // gait initiation or termination: next to standing (first, last, pauses)
  bool turn = false;        // the foot turned by more than kTurnDeg during the stride
  bool saturated = false;   // a sensor axis clipped during the stride
  bool lowQuality = false;  // implausible length or time, a gap or a hole in its swing, a large ZUPT correction
  bool backward = false;    // the foot moved against its heading: a step back, not a stride of walking
  bool excluded = false;    // excluded by the clinician in Review (analysis_corrections.h)
  // Left out by the documented rule, whatever the clinician decided.
  [[nodiscard]] bool byRule() const { return partial || turn || saturated || lowQuality || backward; }
  [[nodiscard]] bool any() const { return byRule() || excluded; }
};

inline constexpr double kTurnDeg = 20;

// A turn of the walker: from its start to its end, `deg` the heading change (left positive).
struct WalkTurn {
  double start_s = 0;
  double end_s = 0;
  double deg = 0;
};

// One stride: from one foot-flat (zero-velocity) period to the next (interfaces.md).
struct StrideResult {
  std::size_t index = 0;
  double start_s = 0;  // start of the previous foot-flat
  double end_s = 0;    // start of this stride's foot-flat
  std::optional<double> heelStrike_s;
  double footFlat_s = 0;
  double heelOff_s = 0;  // of the stance the stride leaves
  std::optional<double> toeOff_s;
  double length_m = 0;               // horizontal, between the two foot-flat positions
  std::optional<double> duration_s;  // heel strike to heel strike; none for a first stride
  std::optional<double> speed_mps;   // length / duration; none without a duration
  std::optional<double> stancePct;
  std::optional<double> swingPct;
  double inclinePct = 0;
  double heightChange_m = 0;
  double maxClearance_m = 0;  // highest point of the swing above the line between the stances
  Eigen::Vector3d startPosition_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d endPosition_m = Eigen::Vector3d::Zero();
  std::optional<double> footStrikeAngleDeg;  // foot pitch at heel strike (toes up positive)
  std::optional<double> toeOffAngleDeg;      // foot pitch at toe-off
  double turnDeg = 0;                        // heading change of the foot (left positive)
  double lateralDeviation_m = 0;             // largest distance of the swing path from the straight line
  bool acrossGap = false;    // a gap in the recording inside it (never integrated across): its length is unknown
  bool holeInSwing = false;  // samples lost in its swing for over StrideSettings::maxSwingHoleS (low quality)
  StrideFlags flags;
};

// Mean, standard deviation and coefficient of variation over the strides used.
struct Statistic {
  double mean = 0;
  double sd = 0;
  double cvPct = 0;
  std::size_t n = 0;
};

struct GaitSummary {
  std::size_t strides = 0;          // strides used (no flag set)
  std::size_t stridesFound = 0;     // all strides
  double distance_m = 0;            // along all strides (those across a gap at the walk's mean speed)
  double distanceAcrossGaps_m = 0;  // the part of distance_m walked across gaps: estimated, not measured
  double duration_s = 0;            // first to last foot-flat
  std::optional<double> cadenceStridesPerMin;
  Statistic strideLength_m;
  Statistic strideTime_s;
  Statistic speed_mps;
  Statistic stancePct;
  Statistic swingPct;
  Statistic inclinePct;
  double altitudeChange_m = 0;
};

}  // namespace passo
