#include "mcap/crc32.h"

#include <string>

#include "gtest/gtest.h"

namespace swima::mcap {
namespace {

// The CRC-32 check value of "123456789" (the zlib/PNG CRC MCAP names).
TEST(Crc32, CheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(ComputeCrc32(s.data(), s.size()), 0xCBF43926u);
  EXPECT_EQ(ComputeCrc32(nullptr, 0), 0u);
}

TEST(Crc32, IncrementalEqualsOneShotAtEverySplit) {
  std::string s;
  for (int i = 0; i < 61; ++i) s.push_back(static_cast<char>(i * 37 + 11));
  const uint32_t whole = ComputeCrc32(s.data(), s.size());
  for (std::size_t split = 0; split <= s.size(); ++split) {
    Crc32 c;
    c.Update(s.data(), split);
    c.Update(s.data() + split, s.size() - split);
    EXPECT_EQ(c.Value(), whole) << "split at " << split;
  }
}

TEST(Crc32, OneFlippedBitChangesIt) {
  std::string s(1000, 'a');
  const uint32_t before = ComputeCrc32(s.data(), s.size());
  s[517] ^= 0x10;
  EXPECT_NE(ComputeCrc32(s.data(), s.size()), before);
}

}  // namespace
}  // namespace swima::mcap
