#include "tests/mcap/mcap_test_files.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "gtest/gtest.h"

namespace swima::mcap::test {

TempFile::TempFile(const std::string& stem) {
  const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
  path_ = testing::TempDir() + "swima_mcap_" + std::to_string(getpid()) + "_" +
          (info ? std::string(info->name()) : "x") + "_" + stem + ".mcap";
}

TempFile::~TempFile() {
  std::remove(path_.c_str());
}

std::vector<uint8_t> ReadBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(f)),
                              std::istreambuf_iterator<char>());
}

std::vector<uint8_t> SamplePayload(int i) {
  std::vector<uint8_t> p = {0x00, 0x01, 0x00, 0x00};  // a CDR header, as the recorder's are
  for (int k = 0; k < 4 + i % 13; ++k) p.push_back(static_cast<uint8_t>(i * 31 + k));
  return p;
}

std::vector<uint8_t> WriteSampleFile(const WriterOptions& options, int messages,
                                     const std::vector<Metadata>& metadata) {
  TempFile file("sample");
  {
    Writer w(file.path(), options);
    const uint16_t pose = w.AddSchema("pkg/msg/Pose", "ros2msg", "float64 x\nfloat64 y\n");
    const uint16_t text = w.AddSchema("pkg/msg/Text", "ros2msg", "string data\n");
    const uint16_t a = w.AddChannel(pose, "/a", "cdr", {{"offered_qos_profiles", "- depth: 1"}});
    const uint16_t b = w.AddChannel(pose, "/b", "cdr", {});
    const uint16_t c = w.AddChannel(text, "/c", "cdr", {{"k", "v"}, {"k2", ""}});
    for (const Metadata& m : metadata) w.AddMetadata(m.name, m.metadata);
    for (int i = 0; i < messages; ++i) {
      if (i == messages / 2)
        for (const Metadata& m : metadata) w.AddMetadata(m.name + ".again", m.metadata);
      const uint16_t ch = i % 5 == 4 ? c : (i % 2 ? b : a);
      const Timestamp t = 1000u * static_cast<Timestamp>(i);
      w.Write(ch, static_cast<uint32_t>(i), t, t + 1, SamplePayload(i));
    }
    w.Close();
  }
  return ReadBytes(file.path());
}

}  // namespace swima::mcap::test
