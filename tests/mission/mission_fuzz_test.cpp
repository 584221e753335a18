// Seeded mutation fuzzing of the shipped missions: random byte and line edits must give
// either a Mission or a MissionError, never another exception or a crash.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <typeinfo>

#include "mission/load_mission.h"
#include "mission/placement.h"

namespace swima::mission {
namespace {

const std::filesystem::path kMissions = SWIMA_MISSIONS_DIR;

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// bytes that matter to YAML and to numbers, plus a few that should not be there at all.
constexpr char kInteresting[] = ":-[]{},'\"#&*!|>%@`?\n\t 0123456789.eE+-_abxyz\\";

char RandomByte(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> pick(0, 9);
  const int kind = pick(rng);
  if (kind < 7) {
    std::uniform_int_distribution<std::size_t> i(0, sizeof(kInteresting) - 2);
    return kInteresting[i(rng)];
  }
  std::uniform_int_distribution<int> any(0, 255);
  return static_cast<char>(any(rng));
}

std::string Mutate(std::string text, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> edits(1, 4);
  std::uniform_int_distribution<int> kind(0, 6);
  const int n = edits(rng);
  for (int e = 0; e < n && !text.empty(); ++e) {
    std::uniform_int_distribution<std::size_t> pos(0, text.size() - 1);
    const std::size_t at = pos(rng);
    switch (kind(rng)) {
      case 0:
      case 1:  // replace a byte
        text[at] = RandomByte(rng);
        break;
      case 2:  // delete a byte
        text.erase(at, 1);
        break;
      case 3:  // insert a byte
        text.insert(at, 1, RandomByte(rng));
        break;
      case 4: {  // change a digit (keeps the YAML valid, moves geometry and counts)
        const std::size_t digit = text.find_first_of("0123456789", at);
        if (digit != std::string::npos) text[digit] = static_cast<char>('0' + (rng() % 10));
        break;
      }
      case 5: {  // delete the line containing `at`
        const std::size_t start = text.rfind('\n', at);
        const std::size_t end = text.find('\n', at);
        const std::size_t from = start == std::string::npos ? 0 : start;
        text.erase(from, (end == std::string::npos ? text.size() : end) - from);
        break;
      }
      case 6: {  // duplicate the line containing `at`
        const std::size_t start = text.rfind('\n', at);
        const std::size_t end = text.find('\n', at);
        const std::size_t from = start == std::string::npos ? 0 : start + 1;
        const std::size_t to = end == std::string::npos ? text.size() : end + 1;
        text.insert(to, text.substr(from, to - from));
        break;
      }
    }
  }
  return text;
}

struct FuzzTally {
  int missions = 0;
  int errors = 0;
};

FuzzTally Fuzz(const std::string& original, const std::string& file_name, int iterations,
               std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  FuzzTally tally;
  for (int i = 0; i < iterations; ++i) {
    const std::string text = Mutate(original, rng);
    try {
      const Mission m = ParseMission(text, file_name);
      // a mission that loads must also expand its own placement.
      (void)StartPoses(m);
      ++tally.missions;
    } catch (const MissionError& e) {
      ++tally.errors;
      const std::string what = e.what();
      if (what.rfind(file_name, 0) != 0 || e.problem().empty()) {
        ADD_FAILURE() << "badly formed message \"" << what << "\" for input:\n" << text;
        return tally;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "iteration " << i << ": " << typeid(e).name() << ": " << e.what()
                    << "\ninput:\n"
                    << text;
      return tally;
    }
  }
  return tally;
}

TEST(MissionFuzz, MutatedPondSurveyGivesMissionOrMissionError) {
  const std::string original = ReadFile(kMissions / "pond_survey.yaml");
  ASSERT_FALSE(original.empty());
  const FuzzTally t = Fuzz(original, "pond_survey.yaml", 3000, 20240601);
  // both outcomes must occur, or the mutations are too weak or too strong to test anything.
  EXPECT_GT(t.missions, 100) << t.errors << " errors";
  EXPECT_GT(t.errors, 100) << t.missions << " missions";
  std::printf("pond_survey.yaml: 3000 mutations -> %d missions, %d MissionErrors\n", t.missions,
              t.errors);
}

TEST(MissionFuzz, MutatedSmallMissionsGiveMissionOrMissionError) {
  for (const char* name : {"fault_drill.yaml", "single_agent.yaml"}) {
    const std::string original = ReadFile(kMissions / name);
    ASSERT_FALSE(original.empty()) << name;
    const FuzzTally t = Fuzz(original, name, 1000, 7);
    EXPECT_GT(t.missions + t.errors, 999) << name;
    std::printf("%s: 1000 mutations -> %d missions, %d MissionErrors\n", name, t.missions,
                t.errors);
  }
}

TEST(MissionFuzz, HostileInputs) {
  const std::string deep(5000, '[');
  const std::string cases[] = {
      deep,
      std::string(5000, '{'),
      "name: t\npond: &a\n  boundary: *a\n",              // alias to itself
      "name: t\n" + std::string(3, '\0') + "pond: {}\n",  // NUL bytes
      "\xef\xbb\xbfname: t\n",                            // a UTF-8 byte order mark
      "\xff\xfe"
      "n\0a\0m\0e\0",  // UTF-16 looking
      "? [complex, key]\n: value\n",
      "name: !!binary aGVsbG8=\npond: {}\n",
      "<<: {name: t}\n",
      "name: t\npond:\n  boundary: {points: [[0, 0], [1e300, 0], [0, 1e300]]}\n",
      "name: t\npond:\n  boundary: [[0, 0], [2, 0], [2, 1], [0, 1]]\nagents:\n  count: "
      "99999999999999999999999\n  placement: {rule: grid}\n",
      "name: t\npond:\n  boundary: [[0, 0], [2, 0], [2, 1], [0, 1]]\nagents:\n  count: 100000\n"
      "  placement: {rule: grid}\n",
      "name: t\npond:\n  boundary: [[0, 0], [2, 0], [2, 1], [0, 1]]\nagents:\n  count: 2\n"
      "  placement: {rule: grid, min_spacing_m: 1e-9, clearance_m: 0}\n",
      "%YAML 1.2\n%TAG ! tag:x,2000:\n---\nname: t\n",
      "name: [unclosed\n",
      "'",
      "- - - - -",
  };
  for (const std::string& text : cases) {
    try {
      (void)ParseMission(text, "hostile.yaml");
    } catch (const MissionError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("hostile.yaml", 0), 0u) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << typeid(e).name() << ": " << e.what() << "\ninput:\n" << text;
    }
  }
}

}  // namespace
}  // namespace swima::mission
