#include "estimation/signal_filters.h"

#include <algorithm>
#include <cmath>

namespace passo {

std::vector<double> gaussianSmooth(const std::vector<double>& x, double sigmaSamples) {
  if (sigmaSamples <= 0 || x.empty()) return x;
  const auto half = static_cast<std::ptrdiff_t>(std::ceil(4 * sigmaSamples));
  std::vector<double> kernel(static_cast<std::size_t>(2 * half + 1));
  for (std::ptrdiff_t i = -half; i <= half; ++i) {
    kernel[static_cast<std::size_t>(i + half)] =
        std::exp(-0.5 * static_cast<double>(i * i) / (sigmaSamples * sigmaSamples));
  }
  const auto n = static_cast<std::ptrdiff_t>(x.size());
  std::vector<double> y(x.size());
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    double sum = 0, weight = 0;
    for (std::ptrdiff_t i = std::max(-half, -k); i <= std::min(half, n - 1 - k); ++i) {
      const double w = kernel[static_cast<std::size_t>(i + half)];
      sum += w * x[static_cast<std::size_t>(k + i)];
      weight += w;
    }
    y[static_cast<std::size_t>(k)] = sum / weight;
  }
  return y;
}

namespace {

// Running sums: O(n) whatever the width.
template <typename T>
std::vector<T> centredMean(const std::vector<T>& x, std::size_t halfWidth, const T& zero) {
  std::vector<T> prefix(x.size() + 1, zero);
  for (std::size_t k = 0; k < x.size(); ++k) prefix[k + 1] = prefix[k] + x[k];
  std::vector<T> y(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    const std::size_t from = k > halfWidth ? k - halfWidth : 0;
    const std::size_t to = std::min(x.size() - 1, k + halfWidth);
    y[k] = (prefix[to + 1] - prefix[from]) / static_cast<double>(to - from + 1);
  }
  return y;
}

}  // namespace

std::vector<Eigen::Vector3d> movingAverage(const std::vector<Eigen::Vector3d>& x, std::size_t halfWidth) {
  return centredMean(x, halfWidth, Eigen::Vector3d::Zero().eval());
}

std::vector<double> movingAverage(const std::vector<double>& x, std::size_t halfWidth) {
  return centredMean(x, halfWidth, 0.0);
}

std::vector<double> boxGaussianSmooth(const std::vector<double>& x, double sigmaSamples) {
  // Three passes of a box of width w have the variance 3 (w^2 - 1) / 12 = sigma^2.
  const auto half = static_cast<std::size_t>(std::lround((std::sqrt(4 * sigmaSamples * sigmaSamples + 1) - 1) / 2));
  return movingAverage(movingAverage(movingAverage(x, half), half), half);
}

std::vector<std::size_t> dominantPeaks(const std::vector<double>& x, std::size_t minDistance, double minValue) {
  std::vector<std::size_t> peaks;
  for (std::size_t k = 1; k + 1 < x.size(); ++k) {
    if (x[k] < minValue || x[k] <= x[k - 1] || x[k] < x[k + 1]) continue;  // a plateau's first sample
    const std::size_t from = k > minDistance ? k - minDistance : 0;
    const std::size_t to = std::min(x.size() - 1, k + minDistance);
    if (argMax(x, from, to) == k) peaks.push_back(k);
  }
  return peaks;
}

std::size_t argMin(const std::vector<double>& x, std::size_t from, std::size_t to) {
  if (x.empty() || from > to) return from;
  to = std::min(to, x.size() - 1);
  return static_cast<std::size_t>(
      std::min_element(x.begin() + static_cast<std::ptrdiff_t>(from), x.begin() + static_cast<std::ptrdiff_t>(to) + 1) -
      x.begin());
}

std::size_t argMax(const std::vector<double>& x, std::size_t from, std::size_t to) {
  if (x.empty() || from > to) return from;
  to = std::min(to, x.size() - 1);
  return static_cast<std::size_t>(
      std::max_element(x.begin() + static_cast<std::ptrdiff_t>(from), x.begin() + static_cast<std::ptrdiff_t>(to) + 1) -
      x.begin());
}

}  // namespace passo
