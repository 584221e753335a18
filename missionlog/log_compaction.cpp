// The checkpoint file (OUT/mission.ckpt) and the log's compaction after a checkpoint
// (mission_log.h). Both write a temporary file beside the target, sync it, rename it over the
// target and sync the directory: a kill or a machine crash leaves the old file or the new one.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>
#include <utility>

#include "missionlog/log_format.h"
#include "missionlog/mission_log.h"

namespace swima::missionlog {

using namespace format;

namespace {

constexpr char kCheckpointMagic[8] = {'S', 'W', 'I', 'M', 'A', 'C', 'K', 'P'};
constexpr uint32_t kCheckpointVersion = 1;
// magic, version, zero, step, time, state bytes; then the state and its CRC-32
constexpr size_t kCheckpointFixedBytes = 8 + 4 + 4 + 8 + 8 + 8;

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what + ": " + std::system_category().message(errno));
}

void WriteAll(int fd, const std::string& path, const uint8_t* p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) Fail(path, "write failed");
    p += w;
    n -= static_cast<size_t>(w);
  }
}

void SyncDirectoryOf(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) Fail(dir, "cannot open the directory");
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) Fail(dir, "fsync failed");
}

// path.tmp, written in pieces, then synced and renamed over path.
class Replacement {
 public:
  explicit Replacement(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) Fail(tmp_, "cannot create");
  }
  Replacement(const Replacement&) = delete;
  Replacement& operator=(const Replacement&) = delete;
  ~Replacement() {
    if (fd_ >= 0) ::close(fd_);
  }
  void Write(const std::vector<uint8_t>& bytes) {
    WriteAll(fd_, tmp_, bytes.data(), bytes.size());
    bytes_ += bytes.size();
  }
  uint64_t Commit() {
    if (::fdatasync(fd_) != 0) Fail(tmp_, "fdatasync failed");
    ::close(fd_);
    fd_ = -1;
    if (::rename(tmp_.c_str(), path_.c_str()) != 0) Fail(path_, "rename failed");
    SyncDirectoryOf(path_);
    return bytes_;
  }

 private:
  std::string path_, tmp_;
  int fd_ = -1;
  uint64_t bytes_ = 0;
};

void AppendRecord(std::vector<uint8_t>& out, uint8_t type, const uint8_t* payload, uint32_t size) {
  Put(out, size);
  const size_t start = out.size();
  out.push_back(type);
  out.insert(out.end(), payload, payload + size);
  Put(out, Crc32(out.data() + start, out.size() - start));
}

}  // namespace

std::string CheckpointPath(const std::string& out_dir) {
  return (out_dir.empty() ? std::string(".") : out_dir) + "/" + kCheckpointFileName;
}

uint64_t CompactedThroughStep(const MissionLog& log) {
  return log.header.value("compacted_through_step", uint64_t{0});
}

void WriteCheckpoint(const std::string& path, const Checkpoint& c) {
  std::vector<uint8_t> out;
  out.reserve(kCheckpointFixedBytes + c.state.size() + 4);
  out.insert(out.end(), kCheckpointMagic, kCheckpointMagic + sizeof kCheckpointMagic);
  Put(out, kCheckpointVersion);
  Put(out, uint32_t{0});
  Put(out, c.step);
  Put(out, c.time_s);
  Put(out, static_cast<uint64_t>(c.state.size()));
  out.insert(out.end(), c.state.begin(), c.state.end());
  Put(out, Crc32(out.data(), out.size()));
  Replacement file(path);
  file.Write(out);
  file.Commit();
}

Checkpoint ReadCheckpoint(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw LogError(path + ": no checkpoint (cannot open it)");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)),
                                   std::istreambuf_iterator<char>());
  if (bytes.size() < kCheckpointFixedBytes + 4 ||
      std::memcmp(bytes.data(), kCheckpointMagic, sizeof kCheckpointMagic) != 0)
    throw LogError(path + ": not a swima checkpoint (bad magic or too short)");
  if (Get<uint32_t>(bytes.data() + 8) != kCheckpointVersion)
    throw LogError(path + ": checkpoint format version " +
                   std::to_string(Get<uint32_t>(bytes.data() + 8)) + ", this swarm reads " +
                   std::to_string(kCheckpointVersion));
  Checkpoint c;
  c.step = Get<uint64_t>(bytes.data() + 16);
  c.time_s = Get<double>(bytes.data() + 24);
  const auto n = Get<uint64_t>(bytes.data() + 32);
  if (n != bytes.size() - kCheckpointFixedBytes - 4 ||
      Crc32(bytes.data(), bytes.size() - 4) != Get<uint32_t>(bytes.data() + bytes.size() - 4))
    throw LogError(path + ": corrupt checkpoint (length or CRC)");
  c.state.assign(bytes.begin() + kCheckpointFixedBytes, bytes.end() - 4);
  return c;
}

// Streams the log record by record into its compacted copy: the header with
// "compacted_through_step", step records, and every kCompactedPoseEverySteps-th step's poses
// (a pose's seq is its step); telemetry, samples and the other poses of those steps go (the
// checkpoint holds what the server made of them).
void LogWriter::Compact(uint64_t through_step) {
  Flush();
  Sync();
  std::ifstream in(path_, std::ios::binary);
  if (!in) Fail(path_, "cannot read the mission log to compact it");
  Replacement file(path_);
  std::vector<uint8_t> out(kPreambleBytes);
  in.read(reinterpret_cast<char*>(out.data()), kPreambleBytes);
  constexpr size_t kPieceBytes = size_t{1} << 20;
  std::vector<uint8_t> rec;
  bool header = true;
  for (;;) {
    uint32_t size = 0;
    if (!in.read(reinterpret_cast<char*>(&size), sizeof size)) break;
    rec.resize(size_t{1} + size + 4);
    if (!in.read(reinterpret_cast<char*>(rec.data()), static_cast<std::streamsize>(rec.size())))
      throw std::runtime_error(path_ + ": a short record while compacting the mission log");
    const uint8_t type = rec[0];
    const uint8_t* payload = rec.data() + 1;
    if (header) {
      nlohmann::json h = nlohmann::json::parse(payload, payload + size);
      h["compacted_through_step"] = through_step;
      const std::string text = h.dump();
      AppendRecord(out, kHeader, reinterpret_cast<const uint8_t*>(text.data()),
                   static_cast<uint32_t>(text.size()));
      header = false;
      continue;
    }
    const bool keep =
        type == kStepEnd || (type == kPose && size == sizeof(dds::TrackerPose) &&
                             Get<dds::TrackerPose>(payload).seq % kCompactedPoseEverySteps == 0);
    if (!keep) continue;
    Put(out, size);
    out.insert(out.end(), rec.begin(), rec.end());
    if (out.size() >= kPieceBytes) {
      file.Write(out);
      out.clear();
    }
  }
  in.close();
  file.Write(out);
  bytes_ = file.Commit();
  Reopen(path_);
}

void LogWriter::Reopen(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd < 0) Fail(path, "cannot reopen the compacted mission log");
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

}  // namespace swima::missionlog
