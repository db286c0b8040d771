#include <gtest/gtest.h>

#include "estimation/error.h"
#include "estimation/version.h"

namespace passo {

TEST(Error, DescribeNamesFileLineAndColumn) {
  EXPECT_EQ(Error({"not a number: 'abc'", "walk.csv", 12, 4}).describe(), "walk.csv:12:4: not a number: 'abc'");
  EXPECT_EQ(Error({"empty file", "walk.csv", 0, 0}).describe(), "walk.csv: empty file");
  EXPECT_EQ(Error({"too few poses", "", 0, 0}).describe(), "too few poses");
}

TEST(Version, VersionsAreSemantic) {
  EXPECT_EQ(programVersion(), PASSO_VERSION);
  EXPECT_EQ(algorithmVersion(), PASSO_ALGORITHM_VERSION);
  EXPECT_EQ(std::count(algorithmVersion().begin(), algorithmVersion().end(), '.'), 2);
}

}  // namespace passo
