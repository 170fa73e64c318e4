// The number formats every page and figure prints through.
#include "poecal/reports/format.hpp"

#include <gtest/gtest.h>

namespace poecal::reports {
namespace {

TEST(Format, MillimetresAndMilliradiansWithFourDecimals) {
  EXPECT_EQ(format_mm(0.0044611), "4.4611");
  EXPECT_EQ(format_mrad(5.678e-4), "0.5678");
  EXPECT_EQ(format_mm(-1e-9), "0.0000");
  EXPECT_EQ(format_deg(3.14159265358979 / 2), "90.0000");
}

}  // namespace
}  // namespace poecal::reports
