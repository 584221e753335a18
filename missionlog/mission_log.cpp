#include "missionlog/mission_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>
#include <utility>

#include "missionlog/log_format.h"

namespace swima::missionlog {
using namespace format;

namespace {

double WallS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

nlohmann::json StructSizes() {
  return {{"tracker_pose", sizeof(dds::TrackerPose)},
          {"agent_telemetry", sizeof(dds::AgentTelemetry)},
          {"pollution_sample", sizeof(dds::PollutionSample)}};
}

}  // namespace

std::string LogPath(const std::string& out_dir) {
  return (out_dir.empty() ? std::string(".") : out_dir) + "/" + kFileName;
}

MissionLog ReadMissionLog(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw LogError(path + ": no mission log (cannot open it)");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)),
                                   std::istreambuf_iterator<char>());
  if (bytes.size() < kPreambleBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw LogError(path + ": not a swima mission log (bad magic)");
  const auto version = Get<uint32_t>(bytes.data() + 8);
  if (version != kFormatVersion)
    throw LogError(path + ": mission log format version " + std::to_string(version) +
                   ", this swarm reads version " + std::to_string(kFormatVersion));

  MissionLog log;
  size_t pos = kPreambleBytes;
  bool have_header = false;
  LoggedStep open;
  // one record: false at a torn tail
  auto next = [&](uint8_t& type, const uint8_t*& payload, uint32_t& size) {
    if (bytes.size() - pos < 9) return false;
    size = Get<uint32_t>(bytes.data() + pos);
    if (size > kMaxPayloadBytes || bytes.size() - pos < size_t{9} + size) return false;
    type = bytes[pos + 4];
    payload = bytes.data() + pos + 5;
    const uint32_t crc = Get<uint32_t>(payload + size);
    if (Crc32(bytes.data() + pos + 4, size_t{1} + size) != crc) return false;
    pos += size_t{9} + size;
    return true;
  };
  uint8_t type = 0;
  const uint8_t* payload = nullptr;
  uint32_t size = 0;
  if (!next(type, payload, size) || type != kHeader)
    throw LogError(path + ": corrupt header (the first record is missing or damaged)");
  try {
    log.header = nlohmann::json::parse(payload, payload + size);
  } catch (const nlohmann::json::exception& e) {
    throw LogError(path + ": corrupt header (" + e.what() + ")");
  }
  if (!log.header.is_object() || !log.header.contains("mission_file"))
    throw LogError(path + ": corrupt header (no mission_file)");
  if (log.header.value("struct_sizes", nlohmann::json()) != StructSizes())
    throw LogError(path + ": written by a build with other message layouts (struct_sizes " +
                   log.header.value("struct_sizes", nlohmann::json()).dump() + ")");
  have_header = true;
  log.valid_bytes = pos;
  auto take = [&](auto& vec) {
    using T = typename std::decay_t<decltype(vec)>::value_type;
    if (size != sizeof(T)) return false;
    vec.push_back(Get<T>(payload));
    return true;
  };
  while (have_header && next(type, payload, size)) {
    bool ok = true;
    switch (type) {
      case kPose:
        ok = take(open.poses);
        break;
      case kTelemetry:
        ok = take(open.telemetry);
        break;
      case kSample:
        ok = take(open.samples);
        break;
      case kStepEnd: {
        if (size < kStepFixedBytes) {
          ok = false;
          break;
        }
        open.step = Get<uint64_t>(payload);
        open.time_s = Get<double>(payload + 8);
        open.end_run = payload[16] != 0;
        const auto agents = Get<uint32_t>(payload + 17);
        if (size != kStepFixedBytes + agents * kCommandBytes) {
          ok = false;
          break;
        }
        open.commands.resize(agents);
        for (uint32_t i = 0; i < agents; ++i) {
          const uint8_t* c = payload + kStepFixedBytes + i * kCommandBytes;
          open.commands[i].heading_rad = Get<double>(c);
          open.commands[i].enable = c[8];
        }
        if (!log.steps.empty() && open.step <= log.steps.back().step) {
          ok = false;
          break;
        }
        log.steps.push_back(std::move(open));
        open = LoggedStep{};
        log.valid_bytes = pos;
        break;
      }
      default:
        ok = false;
    }
    if (!ok) break;
  }
  log.dropped_bytes = bytes.size() - log.valid_bytes;
  return log;
}

LogWriter::LogWriter(int fd, std::string path, LogWriterOptions options, uint64_t bytes)
    : fd_(fd), path_(std::move(path)), options_(options), bytes_(bytes), last_sync_s_(WallS()) {}

LogWriter LogWriter::Create(const std::string& path, const nlohmann::json& header,
                            LogWriterOptions options) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error(
        path + ": cannot create the mission log: " + std::system_category().message(errno));
  LogWriter w(fd, path, options, 0);
  w.buffer_.insert(w.buffer_.end(), kMagic, kMagic + sizeof kMagic);
  Put(w.buffer_, kFormatVersion);
  Put(w.buffer_, uint32_t{0});
  nlohmann::json h = header;
  h["format"] = "swima-mission-log";
  h["version"] = kFormatVersion;
  h["struct_sizes"] = StructSizes();
  const std::string text = h.dump();
  w.Record(kHeader, text.data(), static_cast<uint32_t>(text.size()));
  w.Flush();
  w.Sync();
  return w;
}

LogWriter LogWriter::Append(const std::string& path, uint64_t valid_bytes,
                            LogWriterOptions options) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0 || ::ftruncate(fd, static_cast<off_t>(valid_bytes)) != 0 ||
      ::lseek(fd, static_cast<off_t>(valid_bytes), SEEK_SET) < 0) {
    const std::string why = std::system_category().message(errno);
    if (fd >= 0) ::close(fd);
    throw std::runtime_error(path + ": cannot append to the mission log: " + why);
  }
  return LogWriter(fd, path, options, valid_bytes);
}

LogWriter::LogWriter(LogWriter&& o) noexcept
    : fd_(std::exchange(o.fd_, -1)),
      path_(std::move(o.path_)),
      options_(o.options_),
      buffer_(std::move(o.buffer_)),
      bytes_(o.bytes_),
      syncs_(o.syncs_),
      last_sync_s_(o.last_sync_s_) {}

LogWriter& LogWriter::operator=(LogWriter&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(o.fd_, -1);
    path_ = std::move(o.path_);
    options_ = o.options_;
    buffer_ = std::move(o.buffer_);
    bytes_ = o.bytes_;
    syncs_ = o.syncs_;
    last_sync_s_ = o.last_sync_s_;
  }
  return *this;
}

LogWriter::~LogWriter() {
  if (fd_ < 0) return;
  try {
    Close();
  } catch (...) {  // a destructor never throws; Close() is the checked path
  }
  ::close(fd_);
}

void LogWriter::Record(uint8_t type, const void* payload, uint32_t size) {
  Put(buffer_, size);
  const size_t start = buffer_.size();
  buffer_.push_back(type);
  const auto* p = static_cast<const uint8_t*>(payload);
  buffer_.insert(buffer_.end(), p, p + size);
  Put(buffer_, Crc32(buffer_.data() + start, buffer_.size() - start));
}

void LogWriter::AddPose(const dds::TrackerPose& p) {
  Record(kPose, &p, sizeof p);
}
void LogWriter::AddTelemetry(const dds::AgentTelemetry& t) {
  Record(kTelemetry, &t, sizeof t);
}
void LogWriter::AddSample(const dds::PollutionSample& s) {
  Record(kSample, &s, sizeof s);
}

void LogWriter::EndStep(uint64_t step, double time_s, bool end_run,
                        const std::vector<LoggedCommand>& commands) {
  std::vector<uint8_t> payload;
  payload.reserve(kStepFixedBytes + commands.size() * kCommandBytes);
  Put(payload, step);
  Put(payload, time_s);
  payload.push_back(end_run ? 1 : 0);
  Put(payload, static_cast<uint32_t>(commands.size()));
  for (const auto& c : commands) {
    Put(payload, c.heading_rad);
    payload.push_back(c.enable);
  }
  Record(kStepEnd, payload.data(), static_cast<uint32_t>(payload.size()));
  Flush();
  if (WallS() - last_sync_s_ >= options_.sync_every_s) Sync();
}

void LogWriter::Flush() {
  size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t w = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0)
      throw std::runtime_error(
          path_ + ": mission log write failed: " + std::system_category().message(errno));
    done += static_cast<size_t>(w);
  }
  bytes_ += buffer_.size();
  buffer_.clear();
}

void LogWriter::Sync() {
  if (::fdatasync(fd_) != 0)
    throw std::runtime_error(
        path_ + ": mission log fdatasync failed: " + std::system_category().message(errno));
  ++syncs_;
  last_sync_s_ = WallS();
}

void LogWriter::Close() {
  if (fd_ < 0) return;
  Flush();
  Sync();
}

}  // namespace swima::missionlog
