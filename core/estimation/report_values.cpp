#include "estimation/report_values.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace passo {

namespace {

std::optional<double> some(double v) {
  return v;
}

// A single value over the walk (no spread): cadence, distance, walking time.
SummaryItem singleItem(const std::string& key, const std::string& unit, int decimals, std::optional<double> value,
                       std::size_t n) {
  SummaryItem item;
  item.key = key;
  item.unit = unit;
  item.decimals = decimals;
  item.value = value;
  item.n = n;
  return item;
}

// The coefficient of variation means something for quantities on a ratio scale (lengths, times, speed),
// not for one that is zero on level ground (incline).
SummaryItem statisticItem(const std::string& key, const std::string& unit, int decimals, const Statistic& s,
                          bool ratioScale = true) {
  SummaryItem item = singleItem(key, unit, decimals, std::nullopt, s.n);
  if (s.n > 0) {
    item.value = s.mean;
    item.sd = s.sd;
    if (ratioScale && s.n >= kMinStridesForVariability) item.cvPct = s.cvPct;
  }
  return item;
}

}  // namespace

const std::vector<StrideColumn>& strideColumns() {
  static const std::vector<StrideColumn> columns{
      {"index", "", 0, [](const StrideResult& s) { return some(static_cast<double>(s.index)); }},
      {"heel_strike_s", "s", 2, [](const StrideResult& s) { return s.heelStrike_s; }},
      {"toe_off_s", "s", 2, [](const StrideResult& s) { return s.toeOff_s; }},
      {"length_m", "m", 2, [](const StrideResult& s) { return some(s.length_m); }},
      {"duration_s", "s", 2, [](const StrideResult& s) { return s.duration_s; }},
      {"speed_mps", "m/s", 2, [](const StrideResult& s) { return s.speed_mps; }},
      {"stance_pct", "%", 1, [](const StrideResult& s) { return s.stancePct; }},
      {"swing_pct", "%", 1, [](const StrideResult& s) { return s.swingPct; }},
      {"max_clearance_m", "m", 3, [](const StrideResult& s) { return some(s.maxClearance_m); }},
      {"foot_strike_angle_deg", "deg", 1, [](const StrideResult& s) { return s.footStrikeAngleDeg; }},
      {"toe_off_angle_deg", "deg", 1, [](const StrideResult& s) { return s.toeOffAngleDeg; }},
      {"incline_pct", "%", 1, [](const StrideResult& s) { return some(s.inclinePct); }},
      {"turn_deg", "deg", 1, [](const StrideResult& s) { return some(s.turnDeg); }},
  };
  return columns;
}

std::vector<SummaryItem> summaryItems(const GaitSummary& g, const std::optional<Demographics>& who) {
  std::vector<SummaryItem> items;
  items.push_back(statisticItem("speed_mps", "m/s", 2, g.speed_mps));
  if (who) items.back().band = normativeWalkingSpeed(*who);
  items.push_back(singleItem("cadence_strides_per_min", "strides/min", 1, g.cadenceStridesPerMin, g.strides));
  items.push_back(statisticItem("stride_length_m", "m", 2, g.strideLength_m));
  items.push_back(statisticItem("stride_time_s", "s", 2, g.strideTime_s));
  items.push_back(statisticItem("stance_pct", "%", 1, g.stancePct));
  items.push_back(statisticItem("swing_pct", "%", 1, g.swingPct));
  items.push_back(statisticItem("incline_pct", "%", 1, g.inclinePct, false));
  items.push_back(singleItem("distance_m", "m", 1, g.distance_m, g.stridesFound));
  return items;
}

const std::vector<SegmentStrideColumn>& segmentStrideColumns() {
  static const std::vector<SegmentStrideColumn> columns{
      {"index", "", 0, [](const SegmentStride& s) { return std::optional<double>(static_cast<double>(s.index + 1)); }},
      {"heel_strike_s", "s", 2, [](const SegmentStride& s) { return std::optional<double>(s.end_s); }},
      {"toe_off_s", "s", 2, [](const SegmentStride& s) { return s.toeOff_s; }},
      {"duration_s", "s", 2, [](const SegmentStride& s) { return std::optional<double>(s.duration_s); }},
      {"length_m", "m", 2, [](const SegmentStride& s) { return s.length_m; }},
      {"speed_mps", "m/s", 2, [](const SegmentStride& s) { return s.speed_mps; }},
      {"stance_pct", "%", 1, [](const SegmentStride& s) { return s.stancePct; }},
  };
  return columns;
}

std::vector<const SegmentStrideColumn*> segmentColumnsWithValues(const std::vector<SegmentStride>& strides) {
  std::vector<const SegmentStrideColumn*> present;
  for (const SegmentStrideColumn& column : segmentStrideColumns()) {
    if (std::any_of(strides.begin(), strides.end(), [&](const SegmentStride& s) { return column.value(s); }))
      present.push_back(&column);
  }
  return present;
}

std::vector<SummaryItem> segmentSummaryItems(const SegmentSummary& g, const std::optional<Demographics>& who) {
  std::vector<SummaryItem> items;
  if (g.speed_mps.n > 0) {
    items.push_back(statisticItem("speed_mps", "m/s", 2, g.speed_mps));
    if (who) items.back().band = normativeWalkingSpeed(*who);
  }
  items.push_back(singleItem("cadence_steps_per_min", "steps/min", 1, g.cadenceStepsPerMin, g.strides));
  if (g.strideLength_m.n > 0) items.push_back(statisticItem("stride_length_m", "m", 2, g.strideLength_m));
  items.push_back(statisticItem("stride_time_s", "s", 2, g.strideTime_s));
  if (g.stancePct.n > 0) {
    items.push_back(statisticItem("stance_pct", "%", 1, g.stancePct));
    items.push_back(statisticItem("swing_pct", "%", 1, g.swingPct));
  }
  items.push_back(singleItem("walking_time_s", "s", 1, g.duration_s, g.stridesFound));
  if (g.distance_m) items.push_back(singleItem("distance_m", "m", 1, g.distance_m, g.stridesFound));
  return items;
}

std::string formatValue(const std::optional<double>& value, int decimals) {
  if (!value || !std::isfinite(*value)) return {};
  // A value that rounds to zero is "0.0", never "-0.0".
  const double scale = std::pow(10.0, decimals);
  const double v = std::round(*value * scale) == 0.0 ? 0.0 : *value;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

}  // namespace passo
