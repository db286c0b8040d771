#include "estimation/zero_velocity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "estimation/signal_filters.h"

namespace passo {

std::optional<double> medianStillShare(const Recording& si, const std::vector<Stance>& stances) {
  constexpr double kMaxCycleS = 3.0;
  constexpr std::size_t kMinCycles = 5;
  std::vector<double> shares;
  for (std::size_t i = 1; i + 1 < stances.size(); ++i) {
    const double still = si.time_s[stances[i].last] - si.time_s[stances[i].first];
    const double cycle = si.time_s[stances[i + 1].first] - si.time_s[stances[i].first];
    if (cycle > 0 && cycle <= kMaxCycleS) shares.push_back(still / cycle);
  }
  if (shares.size() < kMinCycles) return std::nullopt;
  auto middle = shares.begin() + static_cast<std::ptrdiff_t>(shares.size() / 2);
  std::nth_element(shares.begin(), middle, shares.end());
  return *middle;
}

namespace {

// A short break between two stances in which the foot never turned like a swing is the foot settling
// or rolling within its foot-flat, not a step: bridge it, so that it does not make a stride of zero
// length.
void bridgePauses(const Recording& si, const ZeroVelocitySettings& settings, std::vector<bool>& still) {
  const std::size_t n = still.size();
  std::size_t k = 0;
  while (k < n && !still[k]) ++k;  // motion before the first stance is not a pause
  while (k < n) {
    if (still[k]) {
      ++k;
      continue;
    }
    std::size_t end = k;
    double peak = 0;
    while (end < n && !still[end]) peak = std::max(peak, si.gyr[end++].norm());
    if (end < n && si.time_s[end] - si.time_s[k] <= settings.maxPauseS && peak < settings.swingRateRadps) {
      std::fill(still.begin() + static_cast<std::ptrdiff_t>(k), still.begin() + static_cast<std::ptrdiff_t>(end), true);
    }
    k = end;
  }
}

// The SHOE statistic of every sample, over a window of 2 half + 1 samples (shorter at the ends).
std::vector<double> shoeStatistic(const Recording& si, const ZeroVelocitySettings& settings, std::size_t half) {
  const std::size_t n = si.size();
  std::vector<double> statistic(n, std::numeric_limits<double>::infinity());
  const double inv_a2 = 1.0 / (settings.accNoiseMps2 * settings.accNoiseMps2);
  const double inv_w2 = 1.0 / (settings.gyrNoiseRadps * settings.gyrNoiseRadps);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t begin = k > half ? k - half : 0;
    const std::size_t end = std::min(n, k + half + 1);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t j = begin; j < end; ++j) mean += si.acc[j];
    mean /= static_cast<double>(end - begin);
    const double norm = mean.norm();
    if (norm == 0.0) continue;
    const Eigen::Vector3d gravity = settings.gravityMps2 * mean / norm;
    double sum = 0;
    for (std::size_t j = begin; j < end; ++j) {
      sum += (si.acc[j] - gravity).squaredNorm() * inv_a2 + si.gyr[j].squaredNorm() * inv_w2;
    }
    statistic[k] = sum / static_cast<double>(end - begin);
  }
  return statistic;
}

// The gamma of a gait cycle whose swings peak at `peak` rad/s: raised for a fast walk, lowered for a slow one.
double gammaOfSwing(double peak, const ZeroVelocitySettings& settings) {
  if (settings.adaptiveAboveRadps > 0 && peak > settings.adaptiveAboveRadps) {
    const double faster = peak / settings.adaptiveAboveRadps;
    return std::min(settings.threshold * faster * faster, settings.maxThreshold);
  }
  if (settings.adaptiveBelowRadps > 0 && peak < settings.adaptiveBelowRadps) {
    const double slower = peak / settings.adaptiveBelowRadps;
    return settings.threshold * slower * slower;
  }
  return settings.threshold;
}

// The angular rate of every sample and the swings' peaks in it (at least swingRateRadps and 0.4 s apart),
// found once for the thresholds and the shortest foot-flats.
struct Swings {
  std::vector<double> rate;
  std::vector<std::size_t> peaks;
};

Swings swingsOf(const Recording& si, const ZeroVelocitySettings& settings) {
  Swings w;
  w.rate.resize(si.size());
  for (std::size_t k = 0; k < si.size(); ++k) w.rate[k] = si.gyr[k].norm();
  w.peaks = dominantPeaks(w.rate, static_cast<std::size_t>(0.4 * si.sampleRateHz()), settings.swingRateRadps);
  return w;
}

// The threshold of every sample: each gait cycle's (between the peak angular rates of two swings, at least
// swingRateRadps and 0.4 s apart) by the speed its swings show; before the first swing and after the last,
// that swing's.
std::vector<double> thresholds(const Recording& si, const ZeroVelocitySettings& settings, const Swings& w) {
  std::vector<double> gamma(si.size(), settings.threshold);
  if (settings.adaptiveAboveRadps <= 0 && settings.adaptiveBelowRadps <= 0) return gamma;
  const std::vector<double>& rate = w.rate;
  const std::vector<std::size_t>& swings = w.peaks;
  if (swings.empty()) return gamma;
  const auto at = [&](std::size_t k) { return gamma.begin() + static_cast<std::ptrdiff_t>(k); };
  std::fill(gamma.begin(), at(swings.front()), gammaOfSwing(rate[swings.front()], settings));
  for (std::size_t p = 0; p + 1 < swings.size(); ++p) {
    std::fill(at(swings[p]), at(swings[p + 1]), gammaOfSwing(0.5 * (rate[swings[p]] + rate[swings[p + 1]]), settings));
  }
  std::fill(at(swings.back()), gamma.end(), gammaOfSwing(rate[swings.back()], settings));
  return gamma;
}

// The shortest foot-flat of every sample's gait cycle (from one swing's peak to the next; before the first
// and after the last, the nearest cycle's): minStanceShare of the cycle, at least minStanceS. A slow swing
// can peak twice, at its push-off and as the foot dorsiflexes (0.4 s apart in walk-frail), so a cycle is the
// longest of its own interval and its neighbours'.
std::vector<double> shortestStances(const Recording& si, const ZeroVelocitySettings& settings,
                                    const std::vector<std::size_t>& swings) {
  std::vector<double> shortest(si.size(), settings.minStanceS);
  if (swings.size() < 2 || settings.minStanceShare <= 0) return shortest;
  const auto at = [&](std::size_t k) { return shortest.begin() + static_cast<std::ptrdiff_t>(k); };
  const auto interval = [&](std::size_t p) { return si.time_s[swings[p + 1]] - si.time_s[swings[p]]; };
  const auto of = [&](std::size_t p) {
    double cycle = interval(p);
    if (p > 0) cycle = std::max(cycle, interval(p - 1));
    if (p + 2 < swings.size()) cycle = std::max(cycle, interval(p + 1));
    return std::max(settings.minStanceS, settings.minStanceShare * std::min(cycle, settings.maxCycleS));
  };
  std::fill(shortest.begin(), at(swings.front()), of(0));
  for (std::size_t p = 0; p + 1 < swings.size(); ++p) std::fill(at(swings[p]), at(swings[p + 1]), of(p));
  std::fill(at(swings.back()), shortest.end(), of(swings.size() - 2));
  return shortest;
}

// Stances at the fixed threshold (or a fast walk's higher one), then each held to its own cycle's lower
// threshold where a slow walk's is, but never under noiseFloorFactor times its quietest fifth.
std::vector<bool> shoeStill(const Recording& si, const ZeroVelocitySettings& settings, std::size_t half,
                            const Swings& swings) {
  const std::vector<double> statistic = shoeStatistic(si, settings, half);
  const std::vector<double> gamma = thresholds(si, settings, swings);
  const std::size_t n = si.size();
  std::vector<bool> still(n, false);
  for (std::size_t k = 0; k < n; ++k) still[k] = statistic[k] < std::max(gamma[k], settings.threshold);
  std::vector<double> values;
  for (const Stance& run : stancesOf(still)) {
    values.assign(statistic.begin() + static_cast<std::ptrdiff_t>(run.first),
                  statistic.begin() + static_cast<std::ptrdiff_t>(run.last) + 1);
    const auto fifth = values.begin() + static_cast<std::ptrdiff_t>((values.size() - 1) / 5);
    std::nth_element(values.begin(), fifth, values.end());
    const double floor = std::min(settings.noiseFloorFactor * *fifth, settings.threshold);
    for (std::size_t j = run.first; j <= run.last; ++j) still[j] = statistic[j] < std::max(gamma[j], floor);
  }
  return still;
}

// The seed's gait-phase state machine on the angular rate averaged over 2 half + 1 samples.
std::vector<bool> gyroThresholdStill(const Recording& si, const ZeroVelocitySettings& settings, std::size_t half) {
  const std::size_t n = si.size();
  std::vector<double> sum(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) sum[k + 1] = sum[k] + si.gyr[k].norm();
  std::vector<bool> still(n, false);
  bool flat = false;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t begin = k > half ? k - half : 0, end = std::min(n, k + half + 1);
    const double rate = (sum[end] - sum[begin]) / static_cast<double>(end - begin);
    flat = flat ? rate < settings.heelOffRadps : rate <= settings.footFlatRadps;
    still[k] = flat;
  }
  return still;
}

}  // namespace

std::vector<bool> detectZeroVelocity(const Recording& si, const ZeroVelocitySettings& settings) {
  const std::size_t n = si.size();
  std::vector<bool> still(n, false);
  if (n == 0) return still;
  const double rate = si.sampleRateHz();
  const auto half = static_cast<std::size_t>(std::max(1.0, std::round(0.5 * settings.windowS * rate)));
  const Swings swings = swingsOf(si, settings);
  if (settings.detector == StanceDetector::GyroThreshold) {
    still = gyroThresholdStill(si, settings, half);
  } else {
    still = shoeStill(si, settings, half, swings);
  }

  // The window smears each stance by up to half a window at both ends, into the slow start and end of
  // the swing: erode each run by that much. Then drop runs too short to be a foot-flat (mid-swing
  // coincidences).
  const std::vector<double> shortest = shortestStances(si, settings, swings.peaks);
  std::size_t k = 0;
  while (k < n) {
    if (!still[k]) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < n && still[end]) ++end;
    const auto startMargin = static_cast<std::size_t>(std::round(settings.startMarginS * rate));
    const auto endMargin = static_cast<std::size_t>(std::round(settings.endMarginS * rate));
    const std::size_t first = k == 0 ? 0 : k + half + startMargin;  // a recording's own ends are not edges
    const std::size_t last = end == n ? n : (end > half + endMargin ? end - half - endMargin : 0);
    const auto fillFalse = [&](std::size_t a, std::size_t b) {
      if (a < b)
        std::fill(still.begin() + static_cast<std::ptrdiff_t>(a), still.begin() + static_cast<std::ptrdiff_t>(b),
                  false);
    };
    const auto minRun = static_cast<std::size_t>(std::ceil(shortest[k] * rate));
    if (last <= first || last - first < minRun) {
      fillFalse(k, end);
    } else {
      fillFalse(k, first);
      fillFalse(last, end);
    }
    k = end;
  }
  bridgePauses(si, settings, still);
  return still;
}

}  // namespace passo
