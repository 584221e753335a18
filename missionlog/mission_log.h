// The mission log: a durable, append-only record of what the mission server received and
// decided, step by step, in the run's output directory (OUT/mission.log). `swarm run --resume
// OUT` rebuilds the server (replay of its inputs) and the pond (replay of its commands) from it.
//
// File: 8-byte magic "SWIMALOG", u32 format version, u32 zero; then records
//   [u32 payload bytes][u8 type][payload][u32 CRC-32 of type and payload]
// The first record is the header (JSON: mission file, seed, overrides, agents). Each control
// step is a group of input records (poses, telemetry, samples as they were taken from DDS)
// closed by a step record (step, time, end_run, the command sent to each agent). A group
// without its step record, a short record or a bad CRC is a torn tail: readers drop it.
// Payloads are the DDS message structs as bytes (this machine's layout: the header records
// their sizes and a reader refuses a log with other ones).
//
// Compaction (LogWriter::Compact): at a checkpoint of step K the server's state after step K
// goes to OUT/mission.ckpt, and the log is rewritten with the groups of steps 1..K reduced to
// their step records (the commands the pond replays) and one tracker pose per agent every
// kCompactedPoseEverySteps steps (report.html's tracks); the header then says
// "compacted_through_step": K. A resumed server restores the checkpoint and replays the
// groups after it only, so the log holds full inputs for at most one checkpoint interval.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/topic_traits.h"

namespace swima::missionlog {

inline constexpr uint32_t kFormatVersion = 1;
inline constexpr const char* kFileName = "mission.log";
inline constexpr const char* kCheckpointFileName = "mission.ckpt";
// A compacted group keeps the poses of every 10th step: 1 s tracks at the 0.1 s pond step,
// finer than report.html draws (a 0.5 mm dead band on a swimmer doing 28 mm/s).
inline constexpr uint64_t kCompactedPoseEverySteps = 10;

// A StepAck with this participant_id is not an ack but a resumed server's request to the pond:
// "I have steps 1..ack.step; publish your current step's poses, telemetry and clock again".
inline constexpr uint32_t kRepublishRequestId = 0x7e5e11d;

// A killed server's DDS readers stay matched with the pond's writers until its lease runs out
// (Cyclone's default Discovery/LeaseDuration is 10 s); meanwhile they acknowledge nothing, and
// the agents' keep-all sample writers block once their unacknowledged data passes Cyclone's
// watermark. A server_crash restart therefore waits at least this long (wall time).
inline constexpr double kDeadServerLeaseS = 11.0;

// The bad log: missing, not a mission log, another format version, a corrupt header.
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string LogPath(const std::string& out_dir);
std::string CheckpointPath(const std::string& out_dir);

struct LoggedCommand {
  double heading_rad = 0;
  uint8_t enable = 0;
};

struct LoggedStep {
  uint64_t step = 0;
  double time_s = 0;
  bool end_run = false;
  std::vector<dds::TrackerPose> poses;  // in the order the server took them
  std::vector<dds::AgentTelemetry> telemetry;
  std::vector<dds::PollutionSample> samples;
  std::vector<LoggedCommand> commands;  // one per agent, agent id = index
};

struct MissionLog {
  nlohmann::json header;
  std::vector<LoggedStep> steps;  // complete steps, in order
  uint64_t valid_bytes = 0;       // end of the last complete step (or of the header)
  uint64_t dropped_bytes = 0;     // torn or unfinished tail after it
};

// The step the log's header says it is compacted through (0: not compacted).
uint64_t CompactedThroughStep(const MissionLog& log);

// OUT/mission.ckpt: the state a resumed server restores, after step `step` (opaque bytes
// here; mission_server/server_checkpoint.h makes them).
struct Checkpoint {
  uint64_t step = 0;
  double time_s = 0;
  std::vector<uint8_t> state;
};
// Writes `path` whole or not at all (a temporary file, synced, renamed over it).
void WriteCheckpoint(const std::string& path, const Checkpoint& checkpoint);
// Throws LogError naming the file and the problem: missing, not a checkpoint, bad CRC.
Checkpoint ReadCheckpoint(const std::string& path);

// Reads a whole log. Throws LogError naming the file and the problem when the file is missing
// or unreadable, is not a mission log, has another version, or its header is corrupt.
MissionLog ReadMissionLog(const std::string& path);

struct LogWriterOptions {
  double sync_every_s = 0.5;  // fdatasync at most this often (wall time); 0: every step
};

// Appends records. Each EndStep() hands the step's records to the kernel in one write(), so a
// killed server (kill -9) loses nothing it acknowledged; fdatasync runs at most every
// sync_every_s and in Close(), bounding what a machine crash can take. Move-only.
class LogWriter {
 public:
  // Creates (truncates) `path` and writes the header.
  static LogWriter Create(const std::string& path, const nlohmann::json& header,
                          LogWriterOptions options = {});
  // Opens `path` for appending after its first `valid_bytes` (a torn tail is cut off).
  static LogWriter Append(const std::string& path, uint64_t valid_bytes,
                          LogWriterOptions options = {});
  LogWriter(LogWriter&& other) noexcept;
  LogWriter& operator=(LogWriter&& other) noexcept;
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;
  ~LogWriter();

  void AddPose(const dds::TrackerPose& p);
  void AddTelemetry(const dds::AgentTelemetry& t);
  void AddSample(const dds::PollutionSample& s);
  // Closes the step's group and writes it out. Throws std::runtime_error on a failed write.
  void EndStep(uint64_t step, double time_s, bool end_run,
               const std::vector<LoggedCommand>& commands);
  // Writes what is buffered (inputs of an unfinished step) and syncs to disk.
  void Close();
  // After EndStep(through_step) and a checkpoint of it (WriteCheckpoint): rewrites the log with
  // the groups so far compacted (see the top of this file), whole or not at all (a temporary
  // file, synced, renamed over the log), and goes on appending to it. Throws
  // std::runtime_error on a failed read or write.
  void Compact(uint64_t through_step);

  uint64_t syncs() const { return syncs_; }
  uint64_t bytes() const { return bytes_; }

 private:
  LogWriter(int fd, std::string path, LogWriterOptions options, uint64_t bytes);
  void Reopen(const std::string& path);
  void Record(uint8_t type, const void* payload, uint32_t size);
  void Flush();
  void Sync();

  int fd_ = -1;
  std::string path_;
  LogWriterOptions options_;
  std::vector<uint8_t> buffer_;
  uint64_t bytes_ = 0;
  uint64_t syncs_ = 0;
  double last_sync_s_ = 0;
};

}  // namespace swima::missionlog
