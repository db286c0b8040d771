#pragma once

#include <cstddef>
#include <vector>

namespace passo {

// Min/max decimation for plots: each of `buckets` equal stretches of the signal is replaced by its
// minimum and maximum, in time order, so spikes survive and an hour of data draws as a few thousand
// points (PlotJuggler's approach; style.md). Returns indices into the input.
std::vector<std::size_t> minMaxDecimate(const std::vector<double>& values, std::size_t buckets);

}  // namespace passo
