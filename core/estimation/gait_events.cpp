#include "estimation/gait_events.h"

#include <algorithm>

namespace passo {

std::vector<Stance> stancesOf(const std::vector<bool>& stationary) {
  std::vector<Stance> out;
  std::size_t k = 0;
  while (k < stationary.size()) {
    if (!stationary[k]) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end + 1 < stationary.size() && stationary[end + 1]) ++end;
    out.push_back(Stance{k, end});
    k = end + 1;
  }
  return out;
}

namespace {

// The time of an extremum at sample i, refined by the vertex of the parabola through i-1, i, i+1.
double refinedTime(const std::vector<double>& t, const std::vector<double>& v, std::size_t i) {
  if (i == 0 || i + 1 >= v.size()) return t[i];
  const double a = v[i - 1];
  const double b = v[i];
  const double c = v[i + 1];
  const double denominator = a - 2 * b + c;
  if (denominator == 0) return t[i];
  const double offset = std::clamp(0.5 * (a - c) / denominator, -0.5, 0.5);
  const double step = offset < 0 ? t[i] - t[i - 1] : t[i + 1] - t[i];
  return t[i] + offset * step;
}

std::size_t argExtreme(const std::vector<double>& v, std::size_t first, std::size_t last, bool maximum) {
  std::size_t best = first;
  for (std::size_t i = first; i <= last; ++i) {
    if (maximum ? v[i] > v[best] : v[i] < v[best]) best = i;
  }
  return best;
}

}  // namespace

std::vector<StanceEvents> detectGaitEvents(const std::vector<double>& time_s, const std::vector<double>& rate,
                                           const std::vector<Stance>& stances) {
  std::vector<StanceEvents> events(stances.size());
  for (std::size_t i = 0; i < stances.size(); ++i) {
    events[i].stance = stances[i];
    events[i].footFlat_s = time_s[stances[i].first];
    events[i].heelOff_s = time_s[stances[i].last];
  }
  for (std::size_t i = 0; i + 1 < stances.size(); ++i) {
    // The swing between stance i and i+1: mid-swing is its largest toes-up pitch rate.
    const std::size_t a = stances[i].last + 1;
    const std::size_t b = stances[i + 1].first - 1;
    if (b <= a + 2) continue;  // no real swing: a pause in the stillness, not a step
    const std::size_t mid = argExtreme(rate, a, b, true);
    events[i].midSwingSample = mid;
    const std::size_t toeOff = argExtreme(rate, a, mid, false);
    const std::size_t heelStrike = argExtreme(rate, mid, b, false);
    events[i].toeOffSample = toeOff;
    events[i].toeOff_s = refinedTime(time_s, rate, toeOff);
    events[i + 1].heelStrikeSample = heelStrike;
    events[i + 1].heelStrike_s = refinedTime(time_s, rate, heelStrike);
  }
  return events;
}

}  // namespace passo
