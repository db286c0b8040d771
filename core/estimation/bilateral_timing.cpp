#include "estimation/bilateral_timing.h"

#include <algorithm>
#include <cmath>

#include "estimation/stride_parameters.h"

namespace passo {

namespace {

// The other foot's strides that have a heel strike, in time order, with it on this foot's clock.
struct Landing {
  double time_s;
  const StrideResult* stride;
};

std::vector<Landing> landings(const std::vector<StrideResult>& other, double offset_s) {
  std::vector<Landing> out;
  for (const StrideResult& s : other) {
    if (s.heelStrike_s) out.push_back({*s.heelStrike_s + offset_s, &s});
  }
  std::sort(out.begin(), out.end(), [](const Landing& a, const Landing& b) { return a.time_s < b.time_s; });
  return out;
}

// The other foot's stride whose heel strike falls strictly inside (from, to); null when none or several
// (two heel strikes of the other foot in one cycle: not one walk's rhythm).
const StrideResult* landingInside(const std::vector<Landing>& other, double from, double to) {
  const auto first =
      std::upper_bound(other.begin(), other.end(), from, [](double t, const Landing& l) { return t < l.time_s; });
  if (first == other.end() || first->time_s >= to) return nullptr;
  if (first + 1 != other.end() && (first + 1)->time_s < to) return nullptr;
  return first->stride;
}

}  // namespace

BilateralTiming bilateralTiming(const std::vector<StrideResult>& thisFoot, const std::vector<StrideResult>& otherFoot,
                                double otherOffset_s) {
  std::vector<double> step, total, initial, terminal;
  const std::vector<Landing> other = landings(otherFoot, otherOffset_s);
  for (const StrideResult& s : thisFoot) {
    if (s.flags.any() || !s.heelStrike_s || !s.duration_s || !s.toeOff_s) continue;
    const double end = *s.heelStrike_s;
    const double cycle = *s.duration_s;
    const double begin = end - cycle;
    const StrideResult* o = landingInside(other, begin, end);
    if (!o || o->flags.any() || !o->toeOff_s || !o->duration_s) continue;
    if (std::abs(*o->duration_s - cycle) > kBilateralStrideTimeTolerance * cycle) continue;
    const double otherToeOff = *o->toeOff_s + otherOffset_s;
    const double otherHeelStrike = *o->heelStrike_s + otherOffset_s;
    const double toeOff = *s.toeOff_s;
    if (!(begin < otherToeOff && otherToeOff < otherHeelStrike && otherHeelStrike < toeOff && toeOff < end)) continue;
    step.push_back(end - otherHeelStrike);
    initial.push_back(100 * (otherToeOff - begin) / cycle);
    terminal.push_back(100 * (toeOff - otherHeelStrike) / cycle);
    total.push_back(initial.back() + terminal.back());
  }
  BilateralTiming out;
  out.stepTime_s = statistic(step);
  out.doubleSupportPct = statistic(total);
  out.initialDoubleSupportPct = statistic(initial);
  out.terminalDoubleSupportPct = statistic(terminal);
  out.cycles = step.size();
  return out;
}

}  // namespace passo
