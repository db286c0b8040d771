#include "estimation/gait_symmetry.h"

#include <algorithm>
#include <cmath>

#include "estimation/stride_parameters.h"

namespace passo {

std::vector<SymmetryItem> gaitSymmetry(const GaitSummary& left, const GaitSummary& right) {
  struct Compared {
    const char* key;
    const char* unit;
    int decimals;  // the summary's (report_values.cpp)
    Statistic GaitSummary::*field;
  };
  // Stance and swing are one figure's two sides (they add up to 100 %): stance alone.
  static constexpr Compared kQuantities[] = {{"stride_length_m", "m", 2, &GaitSummary::strideLength_m},
                                             {"stride_time_s", "s", 2, &GaitSummary::strideTime_s},
                                             {"speed_mps", "m/s", 2, &GaitSummary::speed_mps},
                                             {"stance_pct", "%", 1, &GaitSummary::stancePct}};
  std::vector<SymmetryItem> items;
  for (const Compared& q : kQuantities) {
    const Statistic& l = left.*q.field;
    const Statistic& r = right.*q.field;
    const double mean = (l.mean + r.mean) / 2;
    if (l.n == 0 || r.n == 0 || std::abs(mean) < 1e-12) continue;
    items.push_back({q.key, q.unit, l.mean, r.mean, 100 * (l.mean - r.mean) / mean, q.decimals});
  }
  return items;
}

std::vector<SymmetryItem> leftRightSymmetry(const std::string& placement, const GaitSummary& thisFoot,
                                            const GaitSummary& otherFoot) {
  return placement == "foot_left" ? gaitSymmetry(thisFoot, otherFoot) : gaitSymmetry(otherFoot, thisFoot);
}

std::vector<SymmetryItem> leftRightSymmetry(const std::string& placement, const GaitSummary& thisFoot,
                                            const GaitSummary& otherFoot, const BilateralTiming& thisTiming,
                                            const BilateralTiming& otherTiming) {
  std::vector<SymmetryItem> items = leftRightSymmetry(placement, thisFoot, otherFoot);
  const bool left = placement == "foot_left";
  const BilateralTiming& l = left ? thisTiming : otherTiming;
  const BilateralTiming& r = left ? otherTiming : thisTiming;
  if (l.cycles == 0 || r.cycles == 0) return items;
  auto add = [&](const char* key, const char* unit, double lv, double rv, int decimals) {
    items.push_back({key, unit, lv, rv, 100 * (lv - rv) / ((lv + rv) / 2), decimals});
  };
  add("step_time_s", "s", l.stepTime_s.mean, r.stepTime_s.mean, 2);
  add("double_support_pct", "%", l.doubleSupportPct.mean, r.doubleSupportPct.mean, 1);
  return items;
}

std::vector<SymmetryItem> twoFeetSymmetry(const std::string& placement, const GaitSummary& thisSummary,
                                          const std::vector<StrideResult>& thisStrides, const GaitSummary& otherSummary,
                                          const std::vector<StrideResult>& otherStrides,
                                          std::optional<double> otherOffset_s) {
  if (!otherOffset_s) return leftRightSymmetry(placement, thisSummary, otherSummary);
  return leftRightSymmetry(placement, thisSummary, otherSummary,
                           bilateralTiming(thisStrides, otherStrides, *otherOffset_s),
                           bilateralTiming(otherStrides, thisStrides, -*otherOffset_s));
}

bool timesSteps(const std::vector<SymmetryItem>& items) {
  return std::any_of(items.begin(), items.end(), [](const SymmetryItem& i) { return i.key == "step_time_s"; });
}

std::vector<SymmetryItem> sidedStepSymmetry(const SegmentAnalysis& a) {
  std::vector<double> left, right;
  const std::vector<double>& contacts = a.initialContacts_s;
  for (const SegmentStride& s : a.strides) {
    if (s.flags.any() || s.side == Side::Unknown) continue;
    // The stride's second step: from the contact between its two of the same side to its end.
    const auto end = std::lower_bound(contacts.begin(), contacts.end(), s.end_s);
    if (end == contacts.begin() || end == contacts.end() || *end != s.end_s) continue;
    const double previous = *(end - 1);
    if (previous <= s.start_s) continue;
    (s.side == Side::Left ? left : right).push_back(s.end_s - previous);
  }
  if (left.size() < kMinStepsPerSide || right.size() < kMinStepsPerSide) return {};
  const double l = statistic(left).mean, r = statistic(right).mean;
  return {{"step_time_s", "s", l, r, 100 * (l - r) / ((l + r) / 2), 2}};
}

}  // namespace passo
