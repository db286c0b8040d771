#pragma once

#include <string_view>

namespace passo {

// The program's release version.
std::string_view programVersion();

// The version of the estimation algorithms; stored with every analysis result so that a result can be
// recomputed and compared when the algorithms change.
std::string_view algorithmVersion();

}  // namespace passo
