#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace passo {

// A stance: a run of zero-velocity samples [first, last].
struct Stance {
  std::size_t first = 0;
  std::size_t last = 0;
};

std::vector<Stance> stancesOf(const std::vector<bool>& stationary);

// The gait events around each stance, from the foot's pitch rate (the seed's state machine, Sabatini et
// al. 2005: heel strike -> foot-flat (|pitch rate| <= TH_FS) -> heel-off (>= TH_HO) -> toe-off -> swing):
//  - foot-flat: the start of the zero-velocity interval; heel-off: its end (the pitch rate leaves the
//    threshold band there);
//  - toe-off: the negative peak of the pitch rate after heel-off, before the mid-swing peak (Sabatini
//    2005 reports it about 35 ms from a foot switch);
//  - heel strike: the negative peak of the pitch rate after the mid-swing peak, before foot-flat
//    (the loading response's plantarflexion; Sabatini 2005 finds it unbiased).
// Peaks are refined between samples by a parabola through the three samples around them.
struct StanceEvents {
  Stance stance;
  double footFlat_s = 0;
  double heelOff_s = 0;
  std::optional<double> heelStrike_s;  // none for the first stance (standing)
  std::optional<double> toeOff_s;      // none for the last stance
  std::optional<std::size_t> heelStrikeSample;
  std::optional<std::size_t> toeOffSample;
  std::optional<std::size_t> midSwingSample;  // of the swing after this stance
};

std::vector<StanceEvents> detectGaitEvents(const std::vector<double>& time_s, const std::vector<double>& pitchRate,
                                           const std::vector<Stance>& stances);

}  // namespace passo
