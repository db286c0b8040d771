#include "estimation/analysis_corrections.h"

#include <algorithm>
#include <iterator>
#include <sstream>

namespace passo {

std::size_t nearestSample(const std::vector<double>& time_s, double t) {
  if (time_s.empty()) return 0;
  const auto it = std::lower_bound(time_s.begin(), time_s.end(), t);
  if (it == time_s.begin()) return 0;
  if (it == time_s.end()) return time_s.size() - 1;
  const auto before = std::prev(it);
  return static_cast<std::size_t>((t - *before <= *it - t ? before : it) - time_s.begin());
}

namespace {

// Stride k runs from stance k to stance k+1: its toe-off is the one after stance k, its heel strike the
// one before stance k+1 (stride_parameters.cpp), so a move edits one of those two stances' events.
Result<void> applyMove(std::vector<StanceEvents>& events, const std::vector<double>& time_s, const EventMove& move) {
  if (move.stride + 1 >= events.size()) {
    return fail("stride " + std::to_string(move.stride + 1) + " does not exist");
  }
  StanceEvents& before = events[move.stride];
  StanceEvents& after = events[move.stride + 1];
  const double midSwing = before.midSwingSample ? time_s[*before.midSwingSample] : before.heelOff_s;
  const bool heelStrike = move.event == GaitEvent::HeelStrike;
  const double lo = heelStrike ? midSwing : before.heelOff_s;
  const double hi = heelStrike ? after.footFlat_s : (before.midSwingSample ? midSwing : after.footFlat_s);
  if (!(move.time_s > lo && move.time_s < hi)) {
    std::ostringstream why;
    why << (heelStrike ? "a heel strike" : "a toe-off") << " of stride " << move.stride + 1 << " must lie between "
        << lo << " s and " << hi << " s (" << (heelStrike ? "mid-swing and foot-flat" : "heel-off and mid-swing")
        << "), not at " << move.time_s << " s";
    return fail(why.str());
  }
  const std::size_t sample = nearestSample(time_s, move.time_s);
  if (heelStrike) {
    after.heelStrike_s = move.time_s;
    after.heelStrikeSample = sample;
  } else {
    before.toeOff_s = move.time_s;
    before.toeOffSample = sample;
  }
  return {};
}

}  // namespace

Result<FootAnalysis> applyCorrections(const FootAnalysis& automatic, const AnalysisCorrections& corrections) {
  FootAnalysis out = automatic;
  for (const EventMove& move : corrections.moves) {
    auto ok = applyMove(out.events, out.navigation.time_s, move);
    if (!ok) return tl::unexpected(ok.error());
  }
  for (std::size_t k : corrections.excludedStrides) {
    if (k >= out.strides.size()) return fail("stride " + std::to_string(k + 1) + " does not exist");
  }
  if (!corrections.moves.empty()) {
    out.strides = strideParameters(out.navigation, out.footFrame, out.pitchAngle_rad, out.events, out.clipped,
                                   out.timing, out.strideSettings);
  }
  for (std::size_t k : corrections.excludedStrides) out.strides[k].flags.excluded = true;
  out.summary = summarize(out.strides);
  return out;
}

}  // namespace passo
