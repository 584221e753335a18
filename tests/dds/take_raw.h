// Shared by the RawReader and RawWriter tests: take serialized samples until `count` came.
#pragma once

#include <chrono>
#include <cstddef>
#include <thread>
#include <vector>

#include "dds/raw_reader.h"

namespace swima::dds::testing {

inline std::vector<RawSample> TakeRaw(RawReader& reader, std::size_t count) {
  using namespace std::chrono_literals;
  std::vector<RawSample> out;
  const auto deadline = std::chrono::steady_clock::now() + 10s;  // a bound, not an assertion
  while (out.size() < count && std::chrono::steady_clock::now() < deadline) {
    reader.Take(out);
    std::this_thread::sleep_for(10ms);
  }
  return out;
}

}  // namespace swima::dds::testing
