#include "estimation/version.h"

namespace passo {

std::string_view programVersion() {
  return PASSO_VERSION;
}

std::string_view algorithmVersion() {
  return PASSO_ALGORITHM_VERSION;
}

}  // namespace passo
