#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace passo {

// A walk recorded with a second sensor at once (the GUI's Recording page, `passo-cli record` with two
// ports) is two files side by side, `<time>-<placement>.csv` and `<time>-<second placement>.csv`. For
// `path`, the file that goes with it when it is there: the other foot's for a foot (left / right), the same
// leg's thigh for a shank (the double-segment model). None for a single-sensor recording, a name without
// the placement at its end, or when the other file is missing. The pair is told by the names alone; each
// file's header still says what it holds, and the analyses check it.
struct RecordingPartner {
  std::filesystem::path path;
  std::string placement;  // the other file's, from its name
};
std::optional<RecordingPartner> recordingPartner(const std::filesystem::path& path);

}  // namespace passo
