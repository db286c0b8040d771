#pragma once

#include <string>
#include <string_view>

#include "estimation/error.h"

namespace passo {

// Reads a whole file; the error names the file and what the operating system said.
Result<std::string> readTextFile(const std::string& path);

// Writes a file so that it is either complete or absent: the text goes to a temporary file beside it,
// which is renamed over `path` only once every byte is on disk. A failed write leaves no partial file.
Result<void> writeFileAtomically(const std::string& path, std::string_view contents);

}  // namespace passo
