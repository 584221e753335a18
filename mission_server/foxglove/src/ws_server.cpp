// WsServer on websocketpp (asio transport, one thread of its own). Built as C++17: the headers
// of Debian 12's websocketpp 0.8.2 are not valid C++20 (template-ids on constructors and
// destructors, CWG 2237), and nothing of them leaks out of this file.
//
// Threads: the caller's (Publish, PublishTime, Stats) and the server's (every websocketpp call
// and handler). They share `clients_` and `subscribers_` under `mutex_`, held only to copy
// bytes or swap queues, never across a socket call. A Publish that queues something posts one
// Flush() to the server's thread (coalesced by `flush_posted_`), which hands the queued frames
// to websocketpp and reads back how much each socket still buffers.
#include "swima/foxglove/ws_server.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "ws_protocol.h"

namespace swima::foxglove {
namespace {

using Endpoint = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
namespace frame_op = websocketpp::frame::opcode;

// the first of our subprotocols the client offers, or "" if none
std::string PickSubprotocol(const std::vector<std::string>& offered) {
  for (const std::string& p : offered)
    if (p == kSubprotocolV1 || p == kSubprotocolSdkV1) return p;
  return "";
}

}  // namespace

struct WsServer::Impl {
  struct Client {
    Endpoint::connection_ptr con;
    protocol::Subscriptions subscriptions;
    std::vector<std::string> pending;  // binary frames not yet handed to the socket
    std::size_t pending_bytes = 0;
    std::size_t buffered_bytes = 0;  // what the socket held at the last Flush
  };

  Impl(WsServerOptions o, std::vector<WsChannel> c)
      : options(std::move(o)), channels(std::move(c)), subscribers(channels.size(), 0) {}

  // server's thread
  bool OnValidate(Hdl hdl);
  void OnOpen(Hdl hdl);
  void OnClose(Hdl hdl);
  void OnMessage(Hdl hdl, const Endpoint::message_ptr& msg);
  void Flush();
  void SendStatus(const Endpoint::connection_ptr& con, protocol::StatusLevel level,
                  const std::string& text);
  void CloseAll();

  // either thread, with mutex_ held
  bool Fits(const Client& c, std::size_t bytes) const {
    return c.pending_bytes + c.buffered_bytes + bytes <= options.max_queued_bytes_per_client;
  }
  void RequestFlushLocked();
  void CountSubscribersLocked();

  const WsServerOptions options;
  const std::vector<WsChannel> channels;
  std::string advertise_json;
  Endpoint endpoint;
  std::thread thread;
  uint16_t port = 0;
  std::string session_id;  // the start time: a reconnecting client sees a new server
  bool started = false;

  mutable std::mutex mutex;
  std::map<Hdl, Client, std::owner_less<Hdl>> clients;
  std::set<Hdl, std::owner_less<Hdl>> opening;  // accepted handshakes not open yet: count too
  std::vector<uint32_t> subscribers;            // per channel: how many clients
  bool flush_posted = false;
  bool have_time = false;
  uint64_t last_time_ns = 0;

  std::atomic<uint64_t> accepted{0}, refused{0}, sent{0}, dropped{0}, errors{0}, cut{0};
};

bool WsServer::Impl::OnValidate(Hdl hdl) {
  const Endpoint::connection_ptr con = endpoint.get_con_from_hdl(hdl);
  const std::string protocol = PickSubprotocol(con->get_requested_subprotocols());
  const std::lock_guard<std::mutex> lock(mutex);
  if (protocol.empty() || clients.size() + opening.size() >= options.max_clients) {
    ++refused;
    con->set_status(protocol.empty() ? websocketpp::http::status_code::bad_request
                                     : websocketpp::http::status_code::service_unavailable);
    con->set_body(protocol.empty() ? std::string("offer the subprotocol ") + kSubprotocolV1 +
                                         " or " + kSubprotocolSdkV1 + "\n"
                                   : "too many Foxglove clients\n");
    return false;
  }
  con->select_subprotocol(protocol);
  opening.insert(hdl);
  return true;
}

void WsServer::Impl::OnOpen(Hdl hdl) {
  const Endpoint::connection_ptr con = endpoint.get_con_from_hdl(hdl);
  websocketpp::lib::error_code ec =
      con->send(protocol::ServerInfoJson(options.name, session_id), frame_op::text);
  if (!ec) ec = con->send(advertise_json, frame_op::text);
  const std::lock_guard<std::mutex> lock(mutex);
  opening.erase(hdl);
  if (ec) return;
  ++accepted;
  clients.emplace(hdl, Client{con, protocol::Subscriptions(channels.size()), {}, 0, 0});
}

void WsServer::Impl::OnClose(Hdl hdl) {
  const Endpoint::connection_ptr con = endpoint.get_con_from_hdl(hdl);
  if (con->get_local_close_code() == websocketpp::close::status::message_too_big) ++cut;
  const std::lock_guard<std::mutex> lock(mutex);
  opening.erase(hdl);
  clients.erase(hdl);
  CountSubscribersLocked();
}

void WsServer::Impl::SendStatus(const Endpoint::connection_ptr& con, protocol::StatusLevel level,
                                const std::string& text) {
  const std::string json = protocol::StatusJson(level, text);
  if (con->get_buffered_amount() + json.size() > options.max_queued_bytes_per_client) {
    ++dropped;  // a client that floods us with bad requests and reads nothing
    return;
  }
  con->send(json, frame_op::text);  // an error here: the connection is closing
}

void WsServer::Impl::OnMessage(Hdl hdl, const Endpoint::message_ptr& msg) {
  const Endpoint::connection_ptr con = endpoint.get_con_from_hdl(hdl);
  if (msg->get_opcode() != frame_op::text) {
    ++errors;
    return SendStatus(con, protocol::StatusLevel::kError,
                      "binary client messages are not supported (no clientPublish or services)");
  }
  const protocol::ClientRequest request = protocol::ParseClientText(msg->get_payload());
  std::vector<std::string> problems;
  if (request.kind == protocol::ClientRequest::Kind::kInvalid) {
    problems.push_back(request.error);
  } else {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = clients.find(hdl);
    if (it == clients.end()) return;
    problems = it->second.subscriptions.Apply(request);
    CountSubscribersLocked();
  }
  for (const std::string& p : problems) {
    ++errors;
    SendStatus(con, protocol::StatusLevel::kError, p);
  }
}

void WsServer::Impl::CountSubscribersLocked() {
  std::fill(subscribers.begin(), subscribers.end(), 0);
  for (const auto& [hdl, c] : clients)
    for (const auto& [id, channel] : c.subscriptions.entries()) ++subscribers[channel];
}

void WsServer::Impl::RequestFlushLocked() {
  if (flush_posted || !started) return;
  flush_posted = true;
  asio::post(endpoint.get_io_service(), [this] { Flush(); });
}

void WsServer::Impl::Flush() {
  std::vector<std::pair<Endpoint::connection_ptr, std::vector<std::string>>> out;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    flush_posted = false;
    for (auto& [hdl, c] : clients) {
      out.emplace_back(c.con, std::move(c.pending));
      c.pending.clear();
      c.pending_bytes = 0;
    }
  }
  for (auto& [con, frames] : out) {
    for (const std::string& f : frames) {
      const websocketpp::lib::error_code ec = con->send(f, frame_op::binary);
      if (!ec && f[0] == static_cast<char>(protocol::kOpMessageData)) ++sent;
    }
  }
  const std::lock_guard<std::mutex> lock(mutex);
  for (auto& [hdl, c] : clients) c.buffered_bytes = c.con->get_buffered_amount();
}

void WsServer::Impl::CloseAll() {
  websocketpp::lib::error_code ec;
  endpoint.stop_listening(ec);
  std::vector<Endpoint::connection_ptr> open;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (auto& [hdl, c] : clients) open.push_back(c.con);
  }
  for (const auto& con : open) con->close(websocketpp::close::status::going_away, "run ended", ec);
}

WsServer::WsServer(WsServerOptions options, std::vector<WsChannel> channels)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(channels))) {
  impl_->advertise_json = protocol::AdvertiseJson(impl_->channels);
}

WsServer::~WsServer() {
  if (!impl_->started) return;
  asio::post(impl_->endpoint.get_io_service(), [this] { impl_->CloseAll(); });
  impl_->thread.join();
}

void WsServer::Start() {
  Impl& s = *impl_;
  if (s.started) return;
  Endpoint& ep = s.endpoint;
  ep.clear_access_channels(websocketpp::log::alevel::all);
  ep.clear_error_channels(websocketpp::log::elevel::all);
  ep.set_max_message_size(s.options.max_client_message_bytes);
  ep.set_max_http_body_size(s.options.max_client_message_bytes);
  // the run's end waits for these: a client that never finishes a handshake costs at most this
  ep.set_open_handshake_timeout(2000);
  ep.set_close_handshake_timeout(500);
  websocketpp::lib::error_code ec;
  ep.init_asio(ec);
  if (ec) throw std::runtime_error("Foxglove WebSocket server: " + ec.message());
  ep.set_reuse_addr(true);
  ep.set_validate_handler([&s](Hdl h) { return s.OnValidate(h); });
  ep.set_open_handler([&s](Hdl h) { s.OnOpen(h); });
  ep.set_close_handler([&s](Hdl h) { s.OnClose(h); });
  ep.set_fail_handler([&s](Hdl h) { s.OnClose(h); });
  ep.set_message_handler([&s](Hdl h, Endpoint::message_ptr m) { s.OnMessage(h, m); });
  const std::string address = s.options.address == "localhost" ? "127.0.0.1" : s.options.address;
  const asio::ip::address ip = asio::ip::make_address(address, ec);
  if (ec) throw std::runtime_error("Foxglove WebSocket server: bad address '" + address + "'");
  ep.listen(asio::ip::tcp::endpoint(ip, static_cast<uint16_t>(s.options.port)), ec);
  if (!ec) ep.start_accept(ec);
  if (ec)
    throw std::runtime_error("Foxglove WebSocket server: cannot listen on " + address + ":" +
                             std::to_string(s.options.port) + ": " + ec.message());
  s.port = ep.get_local_endpoint(ec).port();
  s.session_id = std::to_string(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                    std::chrono::system_clock::now().time_since_epoch())
                                    .count());
  {
    const std::lock_guard<std::mutex> lock(s.mutex);
    s.started = true;
  }
  s.thread = std::thread([&s] {
    for (;;) {
      try {
        s.endpoint.run();
        return;
      } catch (const std::exception&) {
        ++s.errors;  // a handler threw: count it and keep serving
      }
    }
  });
}

std::string WsServer::Url() const {
  const std::string& a = impl_->options.address;
  const std::string host = a.find(':') != std::string::npos ? "[" + a + "]" : a;
  const int port = impl_->started ? impl_->port : impl_->options.port;
  return "ws://" + host + ":" + std::to_string(port);
}

bool WsServer::Subscribed(std::size_t channel_index) const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return channel_index < impl_->subscribers.size() && impl_->subscribers[channel_index] > 0;
}

void WsServer::Publish(std::size_t channel_index, uint64_t log_time_ns, const uint8_t* data,
                       std::size_t size) {
  Impl& s = *impl_;
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (channel_index >= s.subscribers.size() || s.subscribers[channel_index] == 0) return;
  const std::size_t bytes = protocol::kMessageDataHeaderBytes + size;
  for (auto& [hdl, c] : s.clients) {
    for (const auto& [id, channel] : c.subscriptions.entries()) {
      if (channel != channel_index) continue;
      if (!s.Fits(c, bytes)) {
        ++s.dropped;
        continue;
      }
      c.pending.push_back(protocol::MessageDataFrame(id, log_time_ns, data, size));
      c.pending_bytes += bytes;
    }
  }
  s.RequestFlushLocked();  // also when all was dropped: the flush reads the sockets' state again
}

void WsServer::PublishTime(uint64_t time_ns) {
  Impl& s = *impl_;
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (s.have_time && time_ns == s.last_time_ns) return;
  s.have_time = true;
  s.last_time_ns = time_ns;
  if (s.clients.empty()) return;
  for (auto& [hdl, c] : s.clients) {
    if (!s.Fits(c, protocol::kTimeFrameBytes)) {
      ++s.dropped;
      continue;
    }
    c.pending.push_back(protocol::TimeFrame(time_ns));
    c.pending_bytes += protocol::kTimeFrameBytes;
  }
  s.RequestFlushLocked();
}

WsServerStats WsServer::Stats() const {
  const Impl& s = *impl_;
  return {s.accepted.load(), s.refused.load(), s.sent.load(),
          s.dropped.load(),  s.errors.load(),  s.cut.load()};
}

}  // namespace swima::foxglove
