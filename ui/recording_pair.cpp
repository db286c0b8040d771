#include "recording_pair.h"

#include "io/recording_pair.h"

namespace passo {

std::optional<PairedRecording> pairedRecording(const QString& path) {
  const auto partner = recordingPartner(std::filesystem::path(path.toStdString()));
  if (!partner) return std::nullopt;
  return PairedRecording{QString::fromStdString(partner->path.string()), QString::fromStdString(partner->placement)};
}

}  // namespace passo
