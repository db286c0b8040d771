#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace passo::test {

// ../shared/data (the public recordings, each with its source in its README), or the
// PASSO_SHARED_DATA environment variable when set.
inline std::filesystem::path sharedData() {
  if (const char* env = std::getenv("PASSO_SHARED_DATA")) return env;
  return PASSO_SHARED_DATA_DIR;
}

inline std::filesystem::path resources() {
  return PASSO_RESOURCES_DIR;
}

inline std::filesystem::path testData() {
  return PASSO_TEST_DATA_DIR;
}

}  // namespace passo::test

// Skips the test when a shared recording is not on this machine.
#define PASSO_REQUIRE_FILE(path)                                                 \
  do {                                                                           \
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "not found: " << (path); \
  } while (0)
