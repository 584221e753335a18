// Helpers of the mcap tests: a small file written by the real Writer, as bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mcap/writer.h"

namespace swima::mcap::test {

// A temporary path in the test's temp dir, removed by the destructor.
class TempFile {
 public:
  explicit TempFile(const std::string& stem);
  ~TempFile();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::vector<uint8_t> ReadBytes(const std::string& path);

// Three channels on two schemas, `messages` messages with log times 1000 ns apart (the third
// channel gets one message in five), written with `options`; returns the file's bytes. Each of
// `metadata` is added before the first message, then again (named "<name>.again") halfway.
std::vector<uint8_t> WriteSampleFile(const WriterOptions& options, int messages,
                                     const std::vector<Metadata>& metadata = {});

// The payload WriteSampleFile gives message i.
std::vector<uint8_t> SamplePayload(int i);

}  // namespace swima::mcap::test
