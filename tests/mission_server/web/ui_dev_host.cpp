// A UiServer with a fake mission that moves, for developing web_ui_static/ and for the
// browser test: simulated time runs (times the real-time factor) unless paused, agents swim
// circles and drain their batteries, and the frame is a gradient that shifts with simulated
// time, with a dot per live agent. Answers pause, resume, speed and kill.
//
//   swima_ui_dev_host [--serve [ADDR:]PORT] [--agents N] [--static-dir DIR] [--url-file FILE]
//
// --serve 127.0.0.1:0 picks a free port; the URL goes to stdout and to --url-file (written
// whole, by rename). Runs until SIGINT or SIGTERM.
#include <signal.h>
#include <turbojpeg.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "swima/web/ui_server.h"

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr int kWidthPx = 320;
constexpr int kHeightPx = 240;
constexpr double kPondWidthM = 2.0;
constexpr double kPondHeightM = 1.5;

struct FakeAgent {
  std::uint32_t id = 0;
  bool killed = false;
  double x_m = 0.0;
  double y_m = 0.0;
  double soc = 1.0;
  double battery_v = 4.2;
  double heading_error_deg = 0.0;
};

struct FakeMission {
  double sim_time_s = 0.0;
  bool paused = false;
  double realtime_factor = 1.0;
  std::vector<FakeAgent> agents;
};

void Advance(FakeMission& m, double wall_dt_s) {
  if (!m.paused) m.sim_time_s += wall_dt_s * m.realtime_factor;
  const double t = m.sim_time_s;
  for (FakeAgent& a : m.agents) {
    if (a.killed) continue;
    const double phase = 0.8 * a.id + 0.15 * t;
    a.x_m = kPondWidthM / 2 + 0.6 * std::cos(phase) * (0.5 + 0.05 * a.id);
    a.y_m = kPondHeightM / 2 + 0.45 * std::sin(phase) * (0.5 + 0.05 * a.id);
    a.soc = std::clamp(1.0 - t / 1200.0 - 0.01 * a.id, 0.0, 1.0);
    a.battery_v = 3.3 + 0.9 * a.soc;
    a.heading_error_deg = 6.5 * std::sin(0.7 * t + a.id);
  }
}

json StateJson(const FakeMission& m) {
  json agents = json::array();
  int alive = 0;
  for (const FakeAgent& a : m.agents) {
    alive += a.killed ? 0 : 1;
    agents.push_back({{"id", a.id},
                      {"battery_v", a.battery_v},
                      {"soc", a.soc},
                      {"firmware_state", a.killed ? "killed" : "running"},
                      {"heading_error_deg", a.heading_error_deg},
                      {"x_m", a.x_m},
                      {"y_m", a.y_m}});
  }
  const double t = m.sim_time_s;
  return {{"sim_time_s", t},
          {"paused", m.paused},
          {"realtime_factor", m.realtime_factor},
          {"measured_realtime_factor", m.paused ? 0.0 : m.realtime_factor},  // it keeps it exactly
          {"mode", "realtime"},
          {"phase", t < 5.0 ? "deploy" : (t < 600.0 ? "survey" : "return")},
          {"coverage_fraction", std::min(1.0, t / 600.0)},
          {"map_nrmse", 1.0 / (1.0 + t / 60.0)},
          {"agents_alive", alive},
          {"agents_total", m.agents.size()},
          {"agents", agents}};
}

std::vector<std::uint8_t> EncodeRgbJpeg(const std::vector<unsigned char>& rgb) {
  tjhandle tj = tjInitCompress();
  if (tj == nullptr) throw std::runtime_error("ui_dev_host: tjInitCompress failed");
  unsigned char* jpeg = nullptr;
  unsigned long jpeg_bytes = 0;  // NOLINT(runtime/int): TurboJPEG's type
  const int rc = tjCompress2(tj, rgb.data(), kWidthPx, kWidthPx * 3, kHeightPx, TJPF_RGB, &jpeg,
                             &jpeg_bytes, TJSAMP_420, 80, TJFLAG_FASTDCT);
  const std::string error = rc != 0 ? tjGetErrorStr2(tj) : "";
  tjDestroy(tj);
  if (rc != 0) {
    tjFree(jpeg);
    throw std::runtime_error("ui_dev_host: tjCompress2: " + error);
  }
  std::vector<std::uint8_t> out(jpeg, jpeg + jpeg_bytes);
  tjFree(jpeg);
  return out;
}

// A gradient shifted by simulated time (so frames differ while time runs), agents as dots.
std::vector<std::uint8_t> RenderFrame(const FakeMission& m) {
  std::vector<unsigned char> rgb(static_cast<std::size_t>(kWidthPx * kHeightPx * 3));
  const int shift = static_cast<int>(m.sim_time_s * 40.0);
  for (int y = 0; y < kHeightPx; ++y) {
    for (int x = 0; x < kWidthPx; ++x) {
      unsigned char* p = &rgb[static_cast<std::size_t>((y * kWidthPx + x) * 3)];
      p[0] = static_cast<unsigned char>((x + shift) & 0xff);
      p[1] = static_cast<unsigned char>(40 + y * 150 / kHeightPx);
      p[2] = static_cast<unsigned char>(120 + ((y + shift / 2) & 0x3f));
    }
  }
  for (const FakeAgent& a : m.agents) {
    if (a.killed) continue;
    const int cx = static_cast<int>(a.x_m / kPondWidthM * kWidthPx);
    const int cy = static_cast<int>((1.0 - a.y_m / kPondHeightM) * kHeightPx);
    for (int dy = -3; dy <= 3; ++dy) {
      for (int dx = -3; dx <= 3; ++dx) {
        const int x = cx + dx;
        const int y = cy + dy;
        if (x < 0 || y < 0 || x >= kWidthPx || y >= kHeightPx) continue;
        unsigned char* p = &rgb[static_cast<std::size_t>((y * kWidthPx + x) * 3)];
        p[0] = p[1] = p[2] = 255;
      }
    }
  }
  return EncodeRgbJpeg(rgb);
}

void Apply(const swima::web::UiCommand& c, FakeMission& m) {
  if (c.command == "pause") m.paused = true;
  if (c.command == "resume") m.paused = false;
  if (c.command == "speed") m.realtime_factor = c.value;
  if (c.command == "kill") {
    for (FakeAgent& a : m.agents) a.killed = a.killed || a.id == c.agent_id;
  }
  std::printf("ui_dev_host: %s (agent %u, value %g)\n", c.command.c_str(), c.agent_id, c.value);
  std::fflush(stdout);
}

void WriteUrlFile(const std::filesystem::path& path, const std::string& url) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << url << "\n";
    if (!out) throw std::runtime_error("ui_dev_host: cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"UiServer with a fake moving mission (web UI development and browser test)"};
  std::string serve = "127.0.0.1:8090";
  int agents = 6;
  std::string static_dir = swima::web::DefaultStaticDir().string();
  std::string url_file;
  double frame_hz = 10.0;
  app.add_option("--serve", serve, "[ADDR:]PORT to listen on (port 0: any free port)");
  app.add_option("--agents", agents, "Number of fake agents")->check(CLI::Range(0, 10000));
  app.add_option("--static-dir", static_dir, "The page's files (web_ui_static/)");
  app.add_option("--url-file", url_file, "Write the served URL here once listening");
  app.add_option("--frame-hz", frame_hz, "Frames published per wall-clock second")
      ->check(CLI::Range(0.1, 100.0));
  CLI11_PARSE(app, argc, argv);

  // SIGINT/SIGTERM are taken with sigtimedwait in the loop, in this thread only
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  try {
    swima::web::UiServerOptions options = swima::web::MakeUiServerOptions(serve);
    options.static_dir = static_dir;
    swima::web::UiServer server(options);
    server.Start();
    std::printf("ui_dev_host: serving %s (%d agents, static files from %s)\n", server.Url().c_str(),
                agents, static_dir.c_str());
    std::fflush(stdout);
    if (!url_file.empty()) WriteUrlFile(url_file, server.Url());

    FakeMission mission;
    for (int i = 0; i < agents; ++i) mission.agents.push_back({static_cast<std::uint32_t>(i)});
    auto last = Clock::now();
    auto last_frame = last - std::chrono::hours(1);
    const auto frame_period = std::chrono::duration<double>(1.0 / frame_hz);
    for (;;) {
      const timespec tick{0, 50'000'000};  // 20 Hz loop
      siginfo_t info{};
      if (sigtimedwait(&stop_signals, &info, &tick) > 0) break;
      const auto now = Clock::now();
      for (const auto& command : server.TakeCommands()) Apply(command, mission);
      Advance(mission, std::chrono::duration<double>(now - last).count());
      last = now;
      server.PublishState(StateJson(mission));
      if (now - last_frame >= frame_period) {
        server.PublishFrame(RenderFrame(mission), mission.sim_time_s);
        last_frame = now;
      }
    }
    server.Stop();
    const swima::web::UiServerStats s = server.Stats();
    std::printf("ui_dev_host: stopped; %llu requests served, %llu rejected, %llu stream frames\n",
                static_cast<unsigned long long>(s.requests_served),
                static_cast<unsigned long long>(s.requests_rejected),
                static_cast<unsigned long long>(s.stream_frames_sent));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ui_dev_host: %s\n", e.what());
    return 1;
  }
}
