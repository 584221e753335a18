// The mission server's web side: the static page, the state JSON, the latest frame as JPEG
// and as an MJPEG stream, and the control commands coming back from the page.
//
// Routes (a fixed list; see web_ui_static/README.md):
//   GET  /, /index.html                 the page (static_dir/index.html)
//   GET  /static/app.js, /static/style.css, /static/favicon.png
//   GET  /static/vendor/uPlot.iife.min.js, /static/vendor/uPlot.min.css
//                                       from static_dir/node_modules/uplot/dist (npm install)
//   GET  /api/state                     the latest PublishState (503 before the first)
//   GET  /api/limits                    what POST /api/control accepts (UiLimits)
//   GET  /frame.jpg                     the latest PublishFrame (503 before the first)
//   GET  /stream.mjpg                   multipart/x-mixed-replace JPEG stream
//   POST /api/control                   {"command", "agent_id", "value"} -> 202 (a replay's
//                                       "seek" too: UiServerOptions::replay)
// HEAD works wherever GET does. Any other path is 404, another method on a listed path 405,
// a path with "." or ".." segments, "\", spaces, control bytes or not starting with "/" 400,
// a body over max_request_bytes 413, a control POST that is not application/json 415, a
// head (request line + headers) over 32 KiB or a header line over 8 KiB 400. Bound to a
// loopback address, the server answers only requests whose Host names loopback (403 else:
// DNS rebinding). Errors carry {"error": "...", "status": N}.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "swima/web/serve_address.h"
#include "swima/web/ui_command.h"

namespace swima::web {

// The source tree's web_ui_static/ as configured at build time (SWIMA_WEB_UI_STATIC_DIR).
std::filesystem::path DefaultStaticDir();

struct UiServerOptions {
  std::string bind_address = "127.0.0.1";                 // local unless told otherwise
  int port = 8080;                                        // 0: any free port, see UiServer::Port()
  std::filesystem::path static_dir = DefaultStaticDir();  // must hold index.html
  std::size_t max_request_bytes = 64 * 1024;              // request body limit (413 above it)
  int max_stream_clients = 8;    // concurrent /stream.mjpg viewers (503 above)
  double max_stream_fps = 10.0;  // per viewer; each gets only the newest frame
  // A recorded run (`swarm replay --serve`): POST /api/control takes "seek" within this span
  // and refuses "kill"; GET /api/limits names the span, and the page shows its time slider.
  std::optional<ReplaySpan> replay;
};

// Options with bind_address and port taken from "[ADDR:]PORT" (ParseServeAddress).
UiServerOptions MakeUiServerOptions(const std::string& serve_address);

// What the server has done so far (monotonic counters, except the two "now" gauges). A
// request is counted once its answer is ready, before it is written.
struct UiServerStats {
  std::uint64_t requests_served = 0;    // responses with status < 400
  std::uint64_t requests_rejected = 0;  // responses with status >= 400 (incl. unparsable ones)
  std::uint64_t connections_cut = 0;    // closed for sending more than a request may, or too slowly
  std::uint64_t states_published = 0;
  std::uint64_t frames_published = 0;
  std::uint64_t stream_frames_sent = 0;  // frames written to MJPEG viewers, all together
  std::uint64_t commands_accepted = 0;   // 202s of POST /api/control
  std::uint64_t commands_dropped = 0;    // refused (503) because nobody took them
  int stream_clients_now = 0;            // MJPEG viewers connected
  int frame_buffers_now = 0;             // JPEG buffers alive: the newest + those being sent
};

class UiServer {
 public:
  // Checks the options (std::invalid_argument naming the bad one); does not bind yet.
  explicit UiServer(const UiServerOptions& options);
  ~UiServer();  // Stop()
  UiServer(const UiServer&) = delete;
  UiServer& operator=(const UiServer&) = delete;

  // Binds and serves on the server's own threads; returns once it accepts connections.
  // Throws std::runtime_error naming ADDR:PORT when it cannot bind, std::logic_error when
  // called twice.
  void Start();
  // Stops accepting, ends open streams and joins every thread. Idempotent; never throws.
  void Stop();
  bool Running() const;

  int Port() const;         // the bound port (the chosen one when options.port was 0)
  std::string Url() const;  // "http://127.0.0.1:8080/"
  const UiServerOptions& Options() const;

  // Publishing side, for the mission server's loop. None of these waits for a viewer: each
  // replaces one pointer under a lock that no network I/O ever holds.
  void PublishState(nlohmann::json state);                               // GET /api/state
  void PublishFrame(std::vector<std::uint8_t> jpeg, double sim_time_s);  // newest only
  std::vector<UiCommand> TakeCommands();  // in arrival order, each once

  UiServerStats Stats() const;

  // At most this many commands wait for TakeCommands; POSTs beyond it get 503.
  static constexpr std::size_t kMaxPendingCommands = 256;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swima::web
