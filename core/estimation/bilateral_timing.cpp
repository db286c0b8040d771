#include "estimation/bilateral_timing.h"

#include <cmath>

#include "estimation/stride_parameters.h"

namespace passo {

namespace {

// The other foot's stride whose heel strike falls strictly inside (from, to); null when none or several.
const StrideResult* landingInside(const std::vector<StrideResult>& other, double offset_s, double from, double to) {
  const StrideResult* found = nullptr;
  for (const StrideResult& s : other) {
    if (!s.heelStrike_s) continue;
    const double t = *s.heelStrike_s + offset_s;
    if (t <= from || t >= to) continue;
    if (found) return nullptr;  // two heel strikes of the other foot in one cycle: not one walk's rhythm
    found = &s;
  }
  return found;
}

}  // namespace

BilateralTiming bilateralTiming(const std::vector<StrideResult>& thisFoot, const std::vector<StrideResult>& otherFoot,
                                double otherOffset_s) {
  std::vector<double> step, total, initial, terminal;
  for (const StrideResult& s : thisFoot) {
    if (s.flags.any() || !s.heelStrike_s || !s.duration_s || !s.toeOff_s) continue;
    const double end = *s.heelStrike_s;
    const double cycle = *s.duration_s;
    const double begin = end - cycle;
    const StrideResult* o = landingInside(otherFoot, otherOffset_s, begin, end);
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
