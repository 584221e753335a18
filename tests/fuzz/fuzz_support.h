// Shared by the libFuzzer targets of tests/fuzz/: how a harness reports a finding.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

namespace swima::fuzz {

// A broken contract: print what and abort, so libFuzzer saves the input as a crash.
[[noreturn]] inline void Finding(const std::string& what) {
  std::fprintf(stderr, "FUZZ FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// An exception the API under test does not document.
[[noreturn]] inline void UnexpectedException(const char* where, const std::exception& e) {
  Finding(std::string(where) + ": undocumented exception " + typeid(e).name() + ": " + e.what());
}

}  // namespace swima::fuzz

#include <fuzzer/FuzzedDataProvider.h>

#include <bit>
#include <cstdint>
#include <limits>

namespace swima::fuzz {

// A double a hostile or broken peer could send: the special values first (NaN with either
// sign, infinities, zeros of both signs, denormals, the extremes, the edges of the limits the
// code uses), else any bit pattern.
inline double HostileDouble(FuzzedDataProvider& in) {
  using L = std::numeric_limits<double>;
  static constexpr double kSpecial[] = {L::quiet_NaN(),
                                        -L::quiet_NaN(),
                                        L::infinity(),
                                        -L::infinity(),
                                        0.0,
                                        -0.0,
                                        L::denorm_min(),
                                        L::min(),
                                        L::max(),
                                        L::lowest(),
                                        1e6,
                                        -1e6,
                                        1e6 + 1.0,
                                        1e300,
                                        -1e300,
                                        3.14159265358979,
                                        -3.14159265358979,
                                        1.0,
                                        -1.0,
                                        0.5,
                                        2.0,
                                        1e-300};
  constexpr std::size_t kCount = sizeof kSpecial / sizeof kSpecial[0];
  const std::uint8_t pick = in.ConsumeIntegral<std::uint8_t>();
  if (pick < kCount * 4) return kSpecial[pick % kCount];
  return std::bit_cast<double>(in.ConsumeIntegral<std::uint64_t>());
}

// An id: small ones (real agents), the edges of uint32, or anything.
inline std::uint32_t HostileId(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
      return in.ConsumeIntegralInRange<std::uint32_t>(0, 40);
    case 1:
      return std::numeric_limits<std::uint32_t>::max() -
             in.ConsumeIntegralInRange<std::uint32_t>(0, 2);
    default:
      return in.ConsumeIntegral<std::uint32_t>();
  }
}

}  // namespace swima::fuzz
