#include "swima/web/ui_server.h"

#include <httplib.h>
#include <sys/socket.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <thread>

#include "http_server.h"
#include "latest_frame.h"
#include "mjpeg.h"
#include "static_files.h"

#ifndef SWIMA_WEB_DEFAULT_STATIC_DIR
#define SWIMA_WEB_DEFAULT_STATIC_DIR "web_ui_static"
#endif

namespace swima::web {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kMaxStaticFileBytes = 16u << 20;
// request line + headers together (httplib itself refuses any one line over 8192 bytes)
constexpr std::size_t kHeadBudgetBytes = 32u << 10;
// a chunked body's framing on top of the body limit
constexpr std::size_t kChunkFramingBytes = 8u << 10;

enum class Route { kNone, kStatic, kState, kLimits, kFrame, kStream, kControl };

Route Classify(const std::string& path) {
  if (path == "/api/state") return Route::kState;
  if (path == "/api/limits") return Route::kLimits;
  if (path == "/frame.jpg") return Route::kFrame;
  if (path == "/stream.mjpg") return Route::kStream;
  if (path == "/api/control") return Route::kControl;
  if (detail::FindStaticFile(path) != nullptr) return Route::kStatic;
  return Route::kNone;
}

std::string Dump(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

void SetError(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(Dump(json{{"error", message}, {"status", status}}), "application/json");
}

// the message for httplib's own rejections, which come without a body
std::string ReasonFor(int status) {
  switch (status) {
    case 400:
      return "bad request: the request line or a header could not be parsed";
    case 404:
      return "not found";
    case 413:
      return "request body over the limit";
    case 414:
      return "request URI over 8192 bytes";
    case 416:
      return "range not satisfiable";
    default:
      return "HTTP error " + std::to_string(status);
  }
}

// Content-Length as a number; nullopt when absent, SIZE_MAX when unreadable
std::optional<std::size_t> DeclaredLength(const httplib::Request& req) {
  if (!req.has_header("Content-Length")) return std::nullopt;
  const std::string text = req.get_header_value("Content-Length");
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return SIZE_MAX;
  return value;
}

bool IsJsonContentType(const std::string& content_type) {
  std::string media = content_type.substr(0, content_type.find(';'));
  while (!media.empty() && media.back() == ' ') media.pop_back();
  for (char& c : media) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return media == "application/json";
}

bool IsLoopbackName(std::string host) {
  for (char& c : host) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

// The host part of a Host header: "127.0.0.1:8080" -> "127.0.0.1", "[::1]:80" -> "::1"
std::string HostName(const std::string& header) {
  if (!header.empty() && header.front() == '[') {
    const auto close = header.find(']');
    return close == std::string::npos ? header : header.substr(1, close - 1);
  }
  return header.substr(0, header.find(':'));
}

void ValidateOptions(const UiServerOptions& o) {
  const auto bad = [](const std::string& what) {
    throw std::invalid_argument("UiServerOptions: " + what);
  };
  if (o.bind_address.empty()) bad("bind_address is empty");
  if (o.port < 0 || o.port > 65535) bad("port " + std::to_string(o.port) + " is not in 0..65535");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(o.static_dir / "index.html", ec)) {
    bad("static_dir '" + o.static_dir.string() + "' has no index.html (expected web_ui_static/)");
  }
  if (o.max_request_bytes < 1024 || o.max_request_bytes > (64u << 20)) {
    bad("max_request_bytes " + std::to_string(o.max_request_bytes) + " is not in 1 KiB..64 MiB");
  }
  if (o.max_stream_clients < 1 || o.max_stream_clients > 256) {
    bad("max_stream_clients " + std::to_string(o.max_stream_clients) + " is not in 1..256");
  }
  if (!std::isfinite(o.max_stream_fps) || o.max_stream_fps <= 0.0 || o.max_stream_fps > 120.0) {
    bad("max_stream_fps " + std::to_string(o.max_stream_fps) + " is not in (0, 120]");
  }
  if (o.replay && !(std::isfinite(o.replay->start_s) && std::isfinite(o.replay->end_s) &&
                    o.replay->start_s <= o.replay->end_s)) {
    bad("replay span " + std::to_string(o.replay->start_s) + " .. " +
        std::to_string(o.replay->end_s) + " is not a finite, ordered pair");
  }
}

detail::ConnectionLimits LimitsFor(const UiServerOptions& o) {
  detail::ConnectionLimits limits;
  limits.head_bytes = kHeadBudgetBytes;
  limits.body_bytes = o.max_request_bytes + kChunkFramingBytes;
  return limits;
}

}  // namespace

std::filesystem::path DefaultStaticDir() {
  return SWIMA_WEB_DEFAULT_STATIC_DIR;
}

UiServerOptions MakeUiServerOptions(const std::string& serve_address) {
  const ServeAddress parsed = ParseServeAddress(serve_address);
  UiServerOptions options;
  options.bind_address = parsed.address;
  options.port = parsed.port;
  return options;
}

class UiServer::Impl {
 public:
  explicit Impl(const UiServerOptions& options)
      : options_((ValidateOptions(options), options)), server_(LimitsFor(options)) {
    // every stream viewer holds a worker for as long as it watches; the rest serve requests
    const std::size_t workers = static_cast<std::size_t>(options_.max_stream_clients) + 8;
    server_.new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
    server_.set_payload_max_length(options_.max_request_bytes);
    // httplib's default sets SO_REUSEPORT, which lets a second server bind the same port
    // and take half its connections; SO_REUSEADDR alone only skips TIME_WAIT
    server_.set_socket_options([](socket_t sock) {
      int yes = 1;
      ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    server_.set_default_headers({
        {"X-Content-Type-Options", "nosniff"},
        {"Referrer-Policy", "no-referrer"},
        {"X-Frame-Options", "DENY"},
        {"Content-Security-Policy",
         "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; "
         "frame-ancestors 'none'; base-uri 'none'; form-action 'none'"},
    });
    server_.SetBodyPolicy([this](const httplib::Request& req) { return WantsBody(req); });
    server_.set_pre_routing_handler(
        [this](const httplib::Request& req, httplib::Response& res) { return PreRoute(req, res); });
    const std::string any_path = "[\\s\\S]*";
    server_.Get(any_path, [this](const httplib::Request& req, httplib::Response& res) {
      HandleGet(req, res);
    });
    server_.Post(any_path, [this](const httplib::Request& req, httplib::Response& res) {
      HandleControl(req, res);
    });
    server_.set_error_handler(httplib::Server::HandlerWithResponse(
        [this](const httplib::Request&, httplib::Response& res) {
          // every answer >= 400 passes here before it is written: count it; give httplib's
          // own rejections (unparsable request 400, URI too long 414) a JSON body
          ++rejected_;
          if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
          SetError(res, res.status, ReasonFor(res.status));
          return httplib::Server::HandlerResponse::Handled;
        }));
    server_.set_exception_handler(
        [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
          std::string what = "unknown exception";
          try {
            if (ep) std::rethrow_exception(ep);
          } catch (const std::exception& e) {
            what = e.what();
          } catch (...) {
          }
          SetError(res, 500, "internal error: " + what);
        });
  }

  ~Impl() { Stop(); }

  void Start() {
    std::lock_guard<std::mutex> lock(lifecycle_);
    if (started_) throw std::logic_error("UiServer::Start: already started");
    started_ = true;
    const std::string where = FormatServeAddress({options_.bind_address, options_.port});
    errno = 0;
    if (options_.port == 0) {
      port_ = server_.bind_to_any_port(options_.bind_address);
    } else if (server_.bind_to_port(options_.bind_address, options_.port)) {
      port_ = options_.port;
    }
    if (port_ <= 0) {
      const int error = errno;
      throw std::runtime_error("UiServer: cannot listen on " + where +
                               (error != 0 ? std::string(": ") + std::strerror(error) : ""));
    }
    listening_done_ = false;
    thread_ = std::thread([this] {
      server_.listen_after_bind();
      listening_done_ = true;
    });
    // return once connections are accepted (and stop() would end the loop)
    while (!server_.is_running() && !listening_done_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  void Stop() noexcept {
    std::lock_guard<std::mutex> lock(lifecycle_);
    frames_.Shutdown();
    if (thread_.joinable()) {
      server_.stop();
      thread_.join();
    }
  }

  bool Running() const { return server_.is_running(); }
  int Port() const { return port_; }

  std::string Url() const {
    std::string host = options_.bind_address;
    if (host == "0.0.0.0") host = "127.0.0.1";
    if (host == "::") host = "::1";
    return "http://" + FormatServeAddress({host, port_}) + "/";
  }

  const UiServerOptions& Options() const { return options_; }

  void PublishState(json state) {
    auto next = std::make_shared<const json>(std::move(state));
    std::shared_ptr<const json> previous;  // freed outside the lock
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      previous = std::move(state_);
      state_ = std::move(next);
    }
    ++states_published_;
  }

  void PublishFrame(std::vector<std::uint8_t> jpeg, double sim_time_s) {
    frames_.Publish(std::move(jpeg), sim_time_s);
  }

  std::vector<UiCommand> TakeCommands() {
    std::lock_guard<std::mutex> lock(commands_mutex_);
    std::vector<UiCommand> out(std::make_move_iterator(commands_.begin()),
                               std::make_move_iterator(commands_.end()));
    commands_.clear();
    return out;
  }

  UiServerStats Stats() const {
    UiServerStats s;
    s.requests_served = served_.load();
    s.requests_rejected = rejected_.load();
    s.connections_cut = server_.ConnectionsCut();
    s.states_published = states_published_.load();
    s.frames_published = frames_.Published();
    s.stream_frames_sent = stream_frames_sent_.load();
    s.commands_accepted = commands_accepted_.load();
    s.commands_dropped = commands_dropped_.load();
    s.stream_clients_now = stream_clients_.load();
    s.frame_buffers_now = frames_.BuffersAlive();
    return s;
  }

 private:
  struct Viewer {
    std::uint64_t last_sequence = 0;
    Clock::time_point next_send = Clock::now();
  };

  struct Refusal {
    int status = 400;
    std::string message;
    const char* allow = nullptr;  // for 405
  };

  // Everything that can be decided from the request line and headers, before any body:
  // the refusal, or nothing for a request the handlers take.
  std::optional<Refusal> Screen(const httplib::Request& req) const {
    // bound to loopback, answer only requests addressed to loopback: a web page whose name
    // was re-pointed at 127.0.0.1 (DNS rebinding) must not reach the controls
    if (loopback_only_ && req.has_header("Host") &&
        !IsLoopbackName(HostName(req.get_header_value("Host")))) {
      return Refusal{403, "Host '" + req.get_header_value("Host") +
                              "' is not this server (it listens on " + options_.bind_address +
                              " only)"};
    }
    if (!detail::IsCleanRequestPath(req.path)) {
      return Refusal{400,
                     "request path refused: it must start with '/' and hold no '.' or '..' "
                     "segment, '\\', space or control byte"};
    }
    const Route route = Classify(req.path);
    if (route == Route::kNone) return Refusal{404, "no such path: " + req.path};
    const bool is_get = req.method == "GET" || req.method == "HEAD";
    const bool allowed = route == Route::kControl ? req.method == "POST" : is_get;
    if (!allowed) {
      const char* allow = route == Route::kControl ? "POST" : "GET, HEAD";
      return Refusal{
          405,
          "method " + req.method + " is not allowed on " + req.path + " (allowed: " + allow + ")",
          allow};
    }
    if (route == Route::kControl) {
      if (!IsJsonContentType(req.get_header_value("Content-Type"))) {
        return Refusal{415, "POST /api/control needs Content-Type: application/json"};
      }
      const auto length = DeclaredLength(req);
      if (length && *length == SIZE_MAX) return Refusal{400, "Content-Length is not a number"};
      if (length && *length > options_.max_request_bytes) {
        return Refusal{413, "body of " + std::to_string(*length) + " bytes is over the limit of " +
                                std::to_string(options_.max_request_bytes)};
      }
    }
    return std::nullopt;
  }

  // Only a request Screen lets through has its body read (that is POST /api/control).
  bool WantsBody(const httplib::Request& req) const { return !Screen(req).has_value(); }

  httplib::Server::HandlerResponse PreRoute(const httplib::Request& req, httplib::Response& res) {
    const auto refusal = Screen(req);
    if (!refusal) return httplib::Server::HandlerResponse::Unhandled;
    if (refusal->allow != nullptr) res.set_header("Allow", refusal->allow);
    SetError(res, refusal->status, refusal->message);
    return httplib::Server::HandlerResponse::Handled;
  }

  void HandleGet(const httplib::Request& req, httplib::Response& res) {
    Dispatch(req, res);
    if (res.status < 400) ++served_;  // -1 becomes 200 on the way out; >= 400 count as rejected
  }

  void Dispatch(const httplib::Request& req, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    switch (Classify(req.path)) {
      case Route::kStatic:
        return ServeStatic(*detail::FindStaticFile(req.path), res);
      case Route::kState:
        return ServeState(res);
      case Route::kLimits:
        return res.set_content(Dump(UiLimits(options_.replay)), "application/json");
      case Route::kFrame:
        return ServeFrame(res);
      case Route::kStream:
        return ServeStream(res);
      default:  // PreRoute answered everything else
        return SetError(res, 404, "no such path: " + req.path);
    }
  }

  void ServeStatic(const detail::StaticFile& file, httplib::Response& res) {
    const std::filesystem::path path = options_.static_dir / file.file;
    const auto body = detail::ReadWholeFile(path, kMaxStaticFileBytes);
    if (!body) {
      const bool vendor = file.file.string().rfind("node_modules/", 0) == 0;
      SetError(res, 404,
               file.url_path + " is not installed" +
                   (vendor ? " (run `npm install` in web_ui_static/; the build does it)" : ""));
      return;
    }
    res.set_header("Cache-Control", "no-cache");
    res.set_content(*body, detail::ContentTypeForPath(file.file));
  }

  void ServeState(httplib::Response& res) {
    std::shared_ptr<const json> state;
    {
      std::lock_guard<std::mutex> lock(state_mutex_);
      state = state_;
    }
    if (!state) {
      res.set_header("Retry-After", "1");
      return SetError(res, 503, "no state published yet");
    }
    res.set_content(Dump(*state), "application/json");
  }

  void ServeFrame(httplib::Response& res) {
    const auto frame = frames_.Latest();
    if (!frame) {
      res.set_header("Retry-After", "1");
      return SetError(res, 503, "no frame published yet");
    }
    res.set_header("X-Sim-Time-S", std::to_string(frame->sim_time_s));
    res.set_header("X-Frame-Sequence", std::to_string(frame->sequence));
    res.set_content(reinterpret_cast<const char*>(frame->jpeg.data()), frame->jpeg.size(),
                    "image/jpeg");
  }

  void ServeStream(httplib::Response& res) {
    if (stream_clients_.fetch_add(1) >= options_.max_stream_clients) {
      --stream_clients_;
      res.set_header("Retry-After", "5");
      return SetError(res, 503,
                      "too many stream viewers (at most " +
                          std::to_string(options_.max_stream_clients) +
                          "); poll /frame.jpg instead");
    }
    auto viewer = std::make_shared<Viewer>();
    res.set_chunked_content_provider(
        detail::kMjpegContentType,
        [this, viewer](std::size_t, httplib::DataSink& sink) { return StreamStep(*viewer, sink); },
        [this](bool) { --stream_clients_; });
  }

  // One turn of a viewer's stream: wait for its rate limit and a newer frame, send it.
  bool StreamStep(Viewer& viewer, httplib::DataSink& sink) {
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / options_.max_stream_fps));
    const auto deadline = std::max(Clock::now(), viewer.next_send) + std::chrono::milliseconds(250);
    const auto frame = frames_.WaitNewer(viewer.last_sequence, viewer.next_send, deadline);
    if (frames_.ShuttingDown()) {
      sink.done();
      return true;
    }
    if (!frame) return sink.is_writable();  // nothing new: is the viewer still there?
    viewer.last_sequence = frame->sequence;
    viewer.next_send = Clock::now() + period;
    const std::string head =
        detail::MjpegPartHeader(frame->jpeg.size(), frame->sim_time_s, frame->sequence);
    if (!sink.write(head.data(), head.size()) ||
        !sink.write(reinterpret_cast<const char*>(frame->jpeg.data()), frame->jpeg.size()) ||
        !sink.write("\r\n", 2)) {
      return false;
    }
    ++stream_frames_sent_;
    return true;
  }

  void HandleControl(const httplib::Request& req, httplib::Response& res) {
    if (req.path != "/api/control") return SetError(res, 404, "no such path: " + req.path);
    if (req.body.size() > options_.max_request_bytes) {  // a chunked body
      return SetError(res, 413,
                      "body of " + std::to_string(req.body.size()) +
                          " bytes is over the limit of " +
                          std::to_string(options_.max_request_bytes));
    }
    UiCommand command;
    try {
      command = ParseUiCommand(req.body, options_.replay);
    } catch (const std::invalid_argument& e) {
      return SetError(res, 400, e.what());
    }
    std::size_t pending = 0;
    {
      std::lock_guard<std::mutex> lock(commands_mutex_);
      if (commands_.size() >= kMaxPendingCommands) {
        pending = SIZE_MAX;
      } else {
        commands_.push_back(command);
        pending = commands_.size();
      }
    }
    if (pending == SIZE_MAX) {
      ++commands_dropped_;
      res.set_header("Retry-After", "1");
      return SetError(res, 503, "command queue full: the mission server is not taking commands");
    }
    ++commands_accepted_;
    ++served_;
    res.status = 202;
    res.set_content(Dump(json{{"accepted",
                               {{"command", command.command},
                                {"agent_id", command.agent_id},
                                {"value", command.value}}},
                              {"pending", pending}}),
                    "application/json");
  }

  const UiServerOptions options_;
  const bool loopback_only_ = IsLoopbackName(options_.bind_address);
  detail::HttpServer server_;
  detail::LatestFrame frames_;

  std::mutex lifecycle_;
  bool started_ = false;
  int port_ = -1;
  std::thread thread_;
  std::atomic<bool> listening_done_{false};

  mutable std::mutex state_mutex_;
  std::shared_ptr<const json> state_;

  std::mutex commands_mutex_;
  std::deque<UiCommand> commands_;

  std::atomic<std::uint64_t> served_{0};
  std::atomic<std::uint64_t> rejected_{0};
  std::atomic<std::uint64_t> states_published_{0};
  std::atomic<std::uint64_t> stream_frames_sent_{0};
  std::atomic<std::uint64_t> commands_accepted_{0};
  std::atomic<std::uint64_t> commands_dropped_{0};
  std::atomic<int> stream_clients_{0};
};

UiServer::UiServer(const UiServerOptions& options) : impl_(std::make_unique<Impl>(options)) {}
UiServer::~UiServer() = default;
void UiServer::Start() {
  impl_->Start();
}
void UiServer::Stop() {
  impl_->Stop();
}
bool UiServer::Running() const {
  return impl_->Running();
}
int UiServer::Port() const {
  return impl_->Port();
}
std::string UiServer::Url() const {
  return impl_->Url();
}
const UiServerOptions& UiServer::Options() const {
  return impl_->Options();
}
void UiServer::PublishState(nlohmann::json state) {
  impl_->PublishState(std::move(state));
}
void UiServer::PublishFrame(std::vector<std::uint8_t> jpeg, double sim_time_s) {
  impl_->PublishFrame(std::move(jpeg), sim_time_s);
}
std::vector<UiCommand> UiServer::TakeCommands() {
  return impl_->TakeCommands();
}
UiServerStats UiServer::Stats() const {
  return impl_->Stats();
}

}  // namespace swima::web
