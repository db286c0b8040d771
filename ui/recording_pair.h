#pragma once

#include <QString>

#include <optional>

namespace passo {

// The file Review joins to `path` (io/recording_pair.h: the other foot's, or a shank's thigh), as Qt
// strings; none for a single-sensor recording or when the other file is missing.
struct PairedRecording {
  QString path;
  QString placement;  // the other file's, from its name
};
std::optional<PairedRecording> pairedRecording(const QString& path);

}  // namespace passo
