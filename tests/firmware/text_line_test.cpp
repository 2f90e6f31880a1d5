// TextLine: numbers without printf, and a line too long for the buffer.
#include "firmware/text_line.hpp"

#include <gtest/gtest.h>

#include <string>

namespace vigil::firmware {
namespace {

TEST(TextLine, FormatsIntegersAndFixedPoint) {
  TextLine line;
  line.str("a=").integer(-42).str(" b=").fixed(3.14159, 3).str(" c=").fixed(-0.5, 1);
  EXPECT_STREQ(line.c_str(), "a=-42 b=3.142 c=-0.5");
}

// The target's result line outgrew the old 200 bytes: its newline was
// dropped and the next console line glued on, which the host comparison
// then misread. What does not fit is cut; the end of line stays.
TEST(TextLine, TooLongALineIsCutButKeepsItsNewline) {
  TextLine line;
  const std::string word(TextLine::kCapacity + 40, 'x');
  line.str(word.c_str()).str("\n");
  const std::string out = line.c_str();
  ASSERT_EQ(int(out.size()), TextLine::kCapacity);
  EXPECT_EQ(out.back(), '\n');
  EXPECT_EQ(out.find('\n'), out.size() - 1);
}

}  // namespace
}  // namespace vigil::firmware
