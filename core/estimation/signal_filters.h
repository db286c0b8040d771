#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace passo {

// Small, zero-phase building blocks for the placements that find gait events in a body segment's signal
// (shank, thigh, lower back). All work on uniformly sampled signals; the caller reports gaps.

// Convolution with a Gaussian of `sigmaSamples` (truncated at 4 sigma, edges by renormalising the kernel):
// a low-pass with no phase shift and no ringing, so event times are not moved.
std::vector<double> gaussianSmooth(const std::vector<double>& x, double sigmaSamples);

// The centred moving average of a signal over `halfWidth` samples either side (shorter at the ends).
std::vector<Eigen::Vector3d> movingAverage(const std::vector<Eigen::Vector3d>& x, std::size_t halfWidth);
std::vector<double> movingAverage(const std::vector<double>& x, std::size_t halfWidth);

// Nearly gaussianSmooth in O(n) whatever sigma: three passes of a moving average (Wells 1986, "Efficient
// synthesis of Gaussian filters by cascaded uniform filters", IEEE PAMI 8(2)). For wide kernels, where
// the exact Gaussian's cost grows with sigma.
std::vector<double> boxGaussianSmooth(const std::vector<double>& x, double sigmaSamples);

// Indices of local maxima at least `minValue` high that are the largest value within `minDistance`
// samples either side (the highest of peaks closer than that wins).
std::vector<std::size_t> dominantPeaks(const std::vector<double>& x, std::size_t minDistance, double minValue);

// The index of the smallest value in [from, to] (inclusive); `from` when the range is empty.
std::size_t argMin(const std::vector<double>& x, std::size_t from, std::size_t to);
std::size_t argMax(const std::vector<double>& x, std::size_t from, std::size_t to);

}  // namespace passo
