// What core/ defines once for every library (numeric.hpp, text.hpp), held to the exact
// conventions of the per-file copies they replaced, so that moving a call site
// onto them changes no metric and no message.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/numeric.hpp"
#include "core/text.hpp"

namespace {

TEST(CoreNumeric, PiIsTheStandardDouble) { EXPECT_EQ(oac::kPi, std::numbers::pi); }

TEST(CoreNumeric, MedianOfAnOddCountIsTheMiddleValue) { EXPECT_EQ(oac::median({3.0, -1.0, 2.0}), 2.0); }

TEST(CoreNumeric, MedianOfAnEvenCountIsTheMeanOfTheTwoMiddleValues) {
  EXPECT_EQ(oac::median({4.0, 1.0, 3.0, 2.0}), 2.5);
  // Bit for bit what 0.5 * (a + b) gives, as every copy computed it.
  EXPECT_EQ(oac::median({0.1, 0.7}), 0.5 * (0.1 + 0.7));
}

TEST(CoreNumeric, MedianOfNothingIsNaN) { EXPECT_TRUE(std::isnan(oac::median({}))); }

TEST(CoreText, NumTextIsTheShortestRoundTrip) {
  EXPECT_EQ(oac::num_text(2.5), "2.5");
  EXPECT_EQ(oac::num_text(0.1), "0.1");
  EXPECT_EQ(oac::num_text(100000), "1e+05");
  EXPECT_EQ(oac::num_text(-3), "-3");
}

TEST(CoreText, JoinPutsTheSeparatorBetweenItems) {
  EXPECT_EQ(oac::join({}), "");
  EXPECT_EQ(oac::join({"a"}), "a");
  EXPECT_EQ(oac::join({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(oac::join({"a", "b"}, " | "), "a | b");
}

TEST(CoreText, JoinWritesNoSeparatorBeforeTheFirstNonEmptyItem) {
  // The validation messages' copies wrote a separator only once something had
  // been written; an empty first choice therefore reads "a, b", not ", a, b".
  EXPECT_EQ(oac::join({"", "a", "b"}), "a, b");
  EXPECT_EQ(oac::join({"a", "", "b"}), "a, , b");
}

}  // namespace
