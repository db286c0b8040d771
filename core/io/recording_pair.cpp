#include "io/recording_pair.h"

#include <array>
#include <string_view>

#include "estimation/recording.h"

namespace passo {

namespace {
// The sensor that goes with `placement`: the other foot, or a shank's thigh.
std::string partnerOf(const std::string& placement) {
  if (placement.starts_with("foot_")) return oppositeFoot(placement);
  if (placement.starts_with("shank_")) return "thigh_" + placement.substr(6);
  return {};
}
}  // namespace

std::optional<RecordingPartner> recordingPartner(const std::filesystem::path& path) {
  if (path.extension() != ".csv") return std::nullopt;
  const std::string base = path.stem().string();
  constexpr std::array<std::string_view, 4> kPaired{"foot_left", "foot_right", "shank_left", "shank_right"};
  for (std::string_view placement : kPaired) {
    std::string suffix = "-";
    suffix += placement;
    if (!base.ends_with(suffix)) continue;
    const std::string partner = partnerOf(std::string(placement));
    std::string name = base.substr(0, base.size() - suffix.size());
    name += '-';
    name += partner;
    name += ".csv";
    const std::filesystem::path other = path.parent_path() / name;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(other, ec)) return std::nullopt;
    return RecordingPartner{other, partner};
  }
  return std::nullopt;
}

}  // namespace passo
