#pragma once

#include <QString>

#include <optional>

namespace passo {

// A walk recorded with a second sensor at once (RecordingPage) is two files side by side,
// `<time>-<placement>.csv` and `<time>-<second placement>.csv`. For `path`, the file Review joins to it
// when it is there: the other foot's for a foot, the same leg's thigh for a shank (the double-segment
// model). None for a single-sensor recording, or when the other file is missing.
struct PairedRecording {
  QString path;
  QString placement;  // the other file's, from its name
};
std::optional<PairedRecording> pairedRecording(const QString& path);

}  // namespace passo
