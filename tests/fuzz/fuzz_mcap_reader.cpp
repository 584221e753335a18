// libFuzzer target: bytes as an MCAP file. Reader must return a Reader or throw ReadError
// (mcap/reader.h: "a damaged file throws ReadError naming the byte offset of the first thing
// wrong; no input makes it crash or loop"), the offset within the file; a file it accepts
// must answer MessagesInRange (which follows its indexes) in log-time order.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "fuzz_support.h"
#include "mcap/reader.h"

using swima::mcap::Reader;
using swima::mcap::ReadError;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  try {
    const Reader r(std::move(bytes));
    const auto all = r.MessagesInRange(0, std::numeric_limits<std::uint64_t>::max());
    for (std::size_t i = 1; i < all.size(); ++i)
      if (all[i - 1]->log_time > all[i]->log_time)
        swima::fuzz::Finding("MessagesInRange is not in log-time order");
  } catch (const ReadError& e) {
    if (e.offset() > size) swima::fuzz::Finding("ReadError names an offset past the end");
  } catch (const std::exception& e) {
    swima::fuzz::UnexpectedException("mcap::Reader", e);
  }
  return 0;
}
