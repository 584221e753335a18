// Rendering benchmark: frames per second of swima_render at 1280 x 720 with 100 and 1000
// agents (50-point trails, a 100 x 75 field, lanes, planned paths, obstacles), and the time
// of PNG and JPEG encoding, as markdown tables. Medians over several runs.
//
//   swima_render_bench [--runs N] [--frames N] [--width W] [--height H] [--png out.png]
//                      [--jpeg out.jpg] [--lp-threads N]
//
// llvmpipe's rasteriser thread count follows LP_NUM_THREADS (default: one per core), read
// once per process; --lp-threads sets it before the renderer is created. On this 2-core
// machine, shared with other work, 1 (or 0: rasterise in the calling thread) beat 2.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "swima/render/jpeg_codec.h"
#include "swima/render/png_codec.h"
#include "swima/render/renderer.h"

namespace {

using swima::AgentHealth;
using swima::render::AgentView;
using swima::render::FiringTail;
using swima::render::Scene;

constexpr double kPondW_m = 10.0;
constexpr double kPondH_m = 7.5;

struct Args {
  int runs = 5;
  int frames = 30;
  int width_px = 1280;
  int height_px = 720;
  std::string png_path;
  std::string jpeg_path;
  std::string lp_threads;  // empty: leave LP_NUM_THREADS as it is
};

Args ParseArgs(int argc, char** argv) {
  Args args;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "--runs") {
      args.runs = std::stoi(value());
    } else if (flag == "--frames") {
      args.frames = std::stoi(value());
    } else if (flag == "--width") {
      args.width_px = std::stoi(value());
    } else if (flag == "--height") {
      args.height_px = std::stoi(value());
    } else if (flag == "--png") {
      args.png_path = value();
    } else if (flag == "--jpeg") {
      args.jpeg_path = value();
    } else if (flag == "--lp-threads") {
      args.lp_threads = std::to_string(std::stoi(value()));
    } else {
      throw std::invalid_argument(
          "unknown flag " + flag +
          " (flags: --runs --frames --width --height --png --jpeg --lp-threads)");
    }
  }
  if (args.runs < 1 || args.frames < 1) throw std::invalid_argument("--runs and --frames >= 1");
  return args;
}

// A survey in progress: agents spread over the pond, each with a 50-point trail, a planned
// path, lanes, a plume-shaped field estimate and two islands.
Scene MakeScene(int agents, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.3, kPondW_m - 0.3);
  std::uniform_real_distribution<double> uy(0.3, kPondH_m - 0.3);
  std::uniform_real_distribution<double> ua(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Scene scene;
  scene.title = "swima-swarm bench: " + std::to_string(agents) + " agents";
  scene.time_s = 123.4;
  scene.pond = {{0, 0},          {kPondW_m, 0},         {kPondW_m, kPondH_m},
                {6.0, kPondH_m}, {5.0, kPondH_m - 0.8}, {4.0, kPondH_m},
                {0, kPondH_m}};
  scene.obstacles = {{{2.0, 2.0}, {2.6, 2.1}, {2.5, 2.7}, {1.9, 2.5}},
                     {{7.0, 4.0}, {7.8, 4.2}, {7.5, 5.0}, {7.2, 4.6}, {6.8, 4.9}}};
  for (int k = 0; k < 36; ++k) {
    const double y = 0.2 + k * 0.2;
    scene.lanes.push_back({{0.2, y}, {kPondW_m - 0.2, y}});
  }
  scene.field.spec.cell_m = 0.1;
  scene.field.spec.nx = 100;
  scene.field.spec.ny = 75;
  scene.field.values.resize(100 * 75);
  for (std::uint32_t iy = 0; iy < 75; ++iy) {
    for (std::uint32_t ix = 0; ix < 100; ++ix) {
      const double x = (ix + 0.5) * 0.1;
      const double y = (iy + 0.5) * 0.1;
      const double plume = std::exp(-((x - 3.0) * (x - 3.0) + (y - 4.0) * (y - 4.0)) / 2.0) +
                           0.6 * std::exp(-((x - 8.0) * (x - 8.0) + (y - 2.0) * (y - 2.0)) / 0.8);
      scene.field.values[iy * 100 + ix] = static_cast<float>(plume);
    }
  }
  scene.field_min = 0.0F;
  scene.field_max = 1.0F;
  for (int i = 0; i < agents; ++i) {
    AgentView agent;
    agent.id = static_cast<std::uint32_t>(i);
    agent.x_m = ux(rng);
    agent.y_m = uy(rng);
    agent.psi_rad = ua(rng);
    agent.battery_soc = u01(rng);
    agent.firing_tail = static_cast<FiringTail>(i % 3);
    agent.firmware_state = i % 50 == 0 ? AgentHealth::kBrownedOut : AgentHealth::kRunning;
    // trail: a gentle arc behind the agent, 2 cm apart, oldest first
    agent.trail.resize(50);
    double x = agent.x_m;
    double y = agent.y_m;
    double psi = agent.psi_rad;
    for (int k = 49; k >= 0; --k) {
      agent.trail[static_cast<std::size_t>(k)] = {x, y};
      x -= 0.02 * std::cos(psi);
      y -= 0.02 * std::sin(psi);
      psi += 0.03;
    }
    scene.agents.push_back(agent);
    swima::render::PlannedPath path;
    path.agent_id = agent.id;
    for (int k = 0; k < 5; ++k) {
      path.points.push_back({agent.x_m + 0.3 * k * std::cos(agent.psi_rad + 0.2 * k),
                             agent.y_m + 0.3 * k * std::sin(agent.psi_rad + 0.2 * k)});
    }
    scene.paths.push_back(path);
  }
  return scene;
}

// Moves every agent a little, as a new telemetry frame would.
void Step(Scene& scene, double dt_s) {
  scene.time_s += dt_s;
  for (AgentView& agent : scene.agents) {
    agent.psi_rad += 0.2 * dt_s;
    agent.x_m += 0.0224 * dt_s * std::cos(agent.psi_rad);
    agent.y_m += 0.0224 * dt_s * std::sin(agent.psi_rad);
    agent.firing_tail =
        agent.firing_tail == FiringTail::kRight ? FiringTail::kLeft : FiringTail::kRight;
  }
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

using Clock = std::chrono::steady_clock;
double Ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

void WriteFile(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

// CPU time of the whole process (all llvmpipe threads): on a shared machine it says what a
// frame costs even when other work steals the cores.
double ProcessCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

int Run(const Args& args) {
  // before the first OSMesa context: llvmpipe reads it when it creates its screen
  if (!args.lp_threads.empty()) setenv("LP_NUM_THREADS", args.lp_threads.c_str(), 1);
  swima::render::RenderOptions options = swima::render::MakeDefaultRenderOptions();
  options.width_px = args.width_px;
  options.height_px = args.height_px;
  swima::render::Renderer renderer(options);
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::printf("renderer: %s, GL %s, LP_NUM_THREADS=%s\n\n", renderer.gl_renderer().c_str(),
              renderer.gl_version().c_str(), threads != nullptr ? threads : "(unset)");

  std::printf(
      "| agents | frame | fps (median of %d runs x %d frames) | ms/frame median | "
      "ms/frame best run | CPU ms/frame median | draw calls | vertices |\n",
      args.runs, args.frames);
  std::printf("|---:|---|---:|---:|---:|---:|---:|---:|\n");
  for (int agents : {100, 1000}) {
    Scene scene = MakeScene(agents, 42);
    for (int i = 0; i < 5; ++i) renderer.Render(scene);  // warm up (shader compiles, caches)
    std::vector<double> ms_per_frame;
    std::vector<double> cpu_ms_per_frame;
    for (int run = 0; run < args.runs; ++run) {
      Clock::duration total{};
      double cpu_ms = 0.0;
      for (int f = 0; f < args.frames; ++f) {
        Step(scene, 0.1);
        const double c0 = ProcessCpuMs();
        const auto t0 = Clock::now();
        renderer.Render(scene);
        total += Clock::now() - t0;
        cpu_ms += ProcessCpuMs() - c0;
      }
      ms_per_frame.push_back(Ms(total) / args.frames);
      cpu_ms_per_frame.push_back(cpu_ms / args.frames);
    }
    const double median_ms = Median(ms_per_frame);
    const double best_ms = *std::min_element(ms_per_frame.begin(), ms_per_frame.end());
    std::printf("| %d | %dx%d | %.1f | %.2f | %.2f | %.2f | %u | %u |\n", agents, args.width_px,
                args.height_px, 1000.0 / median_ms, median_ms, best_ms, Median(cpu_ms_per_frame),
                renderer.stats().draw_calls, renderer.stats().vertices);
  }

  // encoders, on a 1000-agent frame
  const Scene scene = MakeScene(1000, 42);
  const swima::render::Image frame = renderer.Render(scene);
  const swima::render::Image rgb = swima::render::ToRgb(frame);
  if (!args.png_path.empty()) swima::render::WritePng(args.png_path, frame);
  struct Encoder {
    const char* name;
    std::vector<std::uint8_t> (*encode)(const swima::render::Image&);
    const swima::render::Image* input;
  };
  std::vector<Encoder> encoders = {
      {"PNG fast (RGBA)",
       [](const swima::render::Image& i) { return swima::render::EncodePng(i, {true}); }, &frame},
      {"PNG fast (RGB)",
       [](const swima::render::Image& i) { return swima::render::EncodePng(i, {true}); }, &rgb},
      {"PNG default zlib (RGB)",
       [](const swima::render::Image& i) { return swima::render::EncodePng(i, {false}); }, &rgb},
  };
  if (swima::render::JpegAvailable()) {
    encoders.push_back(
        {"JPEG q80 (RGBA in)",
         [](const swima::render::Image& i) { return swima::render::EncodeJpeg(i, 80); }, &frame});
    encoders.push_back(
        {"JPEG q60 (RGBA in)",
         [](const swima::render::Image& i) { return swima::render::EncodeJpeg(i, 60); }, &frame});
    if (!args.jpeg_path.empty()) WriteFile(args.jpeg_path, swima::render::EncodeJpeg(frame, 80));
  }
  std::printf("\n| encoder (1000-agent %dx%d frame) | bytes | ms median | ms min |\n",
              args.width_px, args.height_px);
  std::printf("|---|---:|---:|---:|\n");
  for (const Encoder& e : encoders) {
    std::vector<double> ms;
    std::size_t bytes = 0;
    for (int run = 0; run < std::max(3, args.runs); ++run) {
      const auto t0 = Clock::now();
      bytes = e.encode(*e.input).size();
      ms.push_back(Ms(Clock::now() - t0));
    }
    std::printf("| %s | %zu | %.2f | %.2f |\n", e.name, bytes, Median(ms),
                *std::min_element(ms.begin(), ms.end()));
  }
  std::vector<double> ms;
  for (int run = 0; run < std::max(3, args.runs); ++run) {
    const auto t0 = Clock::now();
    const swima::render::Image copy = swima::render::ToRgb(frame);
    ms.push_back(Ms(Clock::now() - t0));
  }
  std::printf("| (ToRgb copy alone) | - | %.2f | %.2f |\n", Median(ms),
              *std::min_element(ms.begin(), ms.end()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(ParseArgs(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swima_render_bench: %s\n", e.what());
    return 1;
  }
}
