// WriterLivelinessLog over real DDS: two writers of one keyless topic lapse together, and the
// log names each (Cyclone's status alone names only the last).
#include "dds/liveliness_log.h"

#include <gtest/gtest.h>

#include <chrono>
#include <set>
#include <thread>
#include <vector>

#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/writer.h"
#include "tests/dds/test_domain.h"

namespace swima::dds {
namespace {

using namespace std::chrono_literals;
using testing::TestDomain;

constexpr auto kTimeout = 10s;  // a bound on discovery and lease expiry, not a timing assertion

Qos ShortLease() {
  return qos::Telemetry().ManualLiveliness(300ms);
}

// Takes events until `done` holds for what was taken so far, or the timeout passes.
template <typename Done>
std::vector<LivelinessEvent> TakeUntil(WriterLivelinessLog& log, Done done) {
  std::vector<LivelinessEvent> all;
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  while (!done(all) && std::chrono::steady_clock::now() < deadline) {
    for (const auto& e : log.Take()) all.push_back(e);
    std::this_thread::sleep_for(20ms);
  }
  return all;
}

std::set<PublicationHandle> Writers(const std::vector<LivelinessEvent>& events, bool alive) {
  std::set<PublicationHandle> out;
  for (const auto& e : events)
    if (e.alive == alive) out.insert(e.writer);
  return out;
}

TEST(WriterLivelinessLog, NamesEachWriterThatLapses) {
  TestDomain domain;
  Participant agent_a(domain.id(), "agent-a");
  Participant agent_b(domain.id(), "agent-b");
  Participant server(domain.id(), "server");
  Reader<AgentTelemetry> reader(server, ShortLease());
  WriterLivelinessLog log(reader.handle());
  Writer<AgentTelemetry> a(agent_a, ShortLease());
  Writer<AgentTelemetry> b(agent_b, ShortLease());
  ASSERT_TRUE(reader.WaitForPublications(2, kTimeout));
  AgentTelemetry t{};
  a.Write(t);
  t.agent_id = 1;
  b.Write(t);
  // who wrote what, by the handles the reader knows the writers by
  std::set<PublicationHandle> handles;
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  while (handles.size() < 2 && std::chrono::steady_clock::now() < deadline) {
    reader.WaitForData(100ms);
    for (const auto& s : reader.Take())
      if (s.valid()) handles.insert(s.info().publication_handle);
  }
  ASSERT_EQ(handles.size(), 2u);

  // both fall silent: each lapses, and each is named
  const auto lapsed = TakeUntil(log, [](const auto& ev) { return Writers(ev, false).size() >= 2; });
  EXPECT_EQ(Writers(lapsed, true), handles);   // both were alive first
  EXPECT_EQ(Writers(lapsed, false), handles);  // then both lapsed

  // one writes again: it alone is alive again
  a.Write(AgentTelemetry{});
  const auto back = TakeUntil(log, [](const auto& ev) { return !Writers(ev, true).empty(); });
  ASSERT_EQ(Writers(back, true).size(), 1u);
  EXPECT_TRUE(handles.count(*Writers(back, true).begin()));
  EXPECT_TRUE(Writers(back, false).empty());
}

}  // namespace
}  // namespace swima::dds
