// Tests of util/base64.h: the test vectors of RFC 4648 section 10, and bytes above 0x7f.
#include "util/base64.h"

#include <gtest/gtest.h>

namespace swima::util {
namespace {

TEST(Base64, Rfc4648Vectors) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
}

TEST(Base64, HighBytesAreUnsigned) {
  EXPECT_EQ(Base64(std::string("\xff\xd8\xff", 3)), "/9j/");  // a JPEG's first bytes
}

}  // namespace
}  // namespace swima::util
