#include "mission_server/sample_store.h"

#include <gtest/gtest.h>

#include <tuple>
#include <vector>

namespace swima::server {
namespace {

dds::PollutionSample MakeSample(uint32_t agent, uint32_t seq, double reading) {
  dds::PollutionSample s{};
  s.agent_id = agent;
  s.seq = seq;
  s.time_s = 0.1 * seq;
  s.reading = reading;
  return s;
}

std::vector<std::tuple<uint32_t, uint32_t, double>> All(const SampleStore& store) {
  std::vector<std::tuple<uint32_t, uint32_t, double>> out;
  store.ForEach([&](uint32_t a, uint32_t seq, const SampleStore::Entry& e) {
    out.emplace_back(a, seq, e.reading);
  });
  return out;
}

TEST(SampleStore, IteratesInAgentSeqOrderWhateverTheArrivalOrder) {
  SampleStore store(3);
  for (const auto& [a, seq] : std::vector<std::pair<uint32_t, uint32_t>>{
           {2, 1}, {0, 3}, {0, 1}, {1, 2}, {0, 2}, {2, 2}, {1, 1}}) {
    EXPECT_EQ(store.Add(MakeSample(a, seq, a * 10.0 + seq)), InputVerdict::kApplied);
  }
  const auto all = All(store);
  const std::vector<std::tuple<uint32_t, uint32_t, double>> want = {
      {0, 1, 1.0},  {0, 2, 2.0},  {0, 3, 3.0}, {1, 1, 11.0},
      {1, 2, 12.0}, {2, 1, 21.0}, {2, 2, 22.0}};
  EXPECT_EQ(all, want);
  EXPECT_EQ(store.size(), 7u);
}

TEST(SampleStore, FarSeqsGoSparseAndJoinTheDenseRangeWhenItReachesThem) {
  SampleStore store(1);
  const uint32_t far = SampleStore::kMaxDenseGap + 10;
  EXPECT_EQ(store.Add(MakeSample(0, 4000000000u, 1.0)), InputVerdict::kApplied);  // hostile
  EXPECT_EQ(store.Add(MakeSample(0, far, 2.0)), InputVerdict::kApplied);
  EXPECT_EQ(store.Add(MakeSample(0, far, 2.0)), InputVerdict::kDuplicate);  // found in sparse
  // walk the dense range up to `far`: the sparse entry moves into it, still kept once
  for (uint32_t seq = 1; seq < far; ++seq)
    ASSERT_EQ(store.Add(MakeSample(0, seq, 0.5)), InputVerdict::kApplied);
  EXPECT_EQ(store.Add(MakeSample(0, far, 2.0)), InputVerdict::kDuplicate);
  EXPECT_EQ(store.size(), size_t{far} + 1);
  const auto all = All(store);
  ASSERT_EQ(all.size(), size_t{far} + 1);
  EXPECT_EQ(all[far - 1], std::make_tuple(0u, far, 2.0));
  EXPECT_EQ(all.back(), std::make_tuple(0u, 4000000000u, 1.0));
}

TEST(SampleStore, AHostileSeqStrideCannotInflateTheDenseRange) {
  SampleStore store(1);
  // every seq just inside the gap: each would add 63 empty slots to a plain dense array
  for (uint32_t k = 1; k <= 2000; ++k) {
    ASSERT_EQ(store.Add(MakeSample(0, k * (SampleStore::kMaxDenseGap - 1), 1.0)),
              InputVerdict::kApplied);
  }
  EXPECT_EQ(store.size(), 2000u);
  EXPECT_LE(store.dense_slots(), 2 * 2000u + SampleStore::kMaxDenseGap + 1);
  EXPECT_EQ(All(store).size(), 2000u);  // all kept, in order
  EXPECT_EQ(store.Add(MakeSample(0, 1999 * (SampleStore::kMaxDenseGap - 1), 1.0)),
            InputVerdict::kDuplicate);
  // a well-behaved agent fills its range densely
  SampleStore good(1);
  for (uint32_t seq = 1; seq <= 5000; ++seq) good.Add(MakeSample(0, seq, 0.5));
  EXPECT_EQ(good.dense_slots(), 5001u);
}

TEST(SampleStore, PositionsOnlyForKeptSamples) {
  SampleStore store(2);
  ASSERT_EQ(store.Add(MakeSample(1, 5, 0.3)), InputVerdict::kApplied);
  EXPECT_FALSE(store.Find(1, 5)->located());
  EXPECT_TRUE(store.SetPosition(1, 5, 0.7, 0.8));
  EXPECT_DOUBLE_EQ(store.Find(1, 5)->x_m, 0.7);
  EXPECT_FALSE(store.SetPosition(1, 4, 0, 0));  // a gap in the dense range: no sample
  EXPECT_FALSE(store.SetPosition(0, 5, 0, 0));
  EXPECT_FALSE(store.SetPosition(9, 5, 0, 0));
  EXPECT_EQ(store.Find(1, 4), nullptr);
  EXPECT_EQ(store.Find(9, 5), nullptr);
}

}  // namespace
}  // namespace swima::server
