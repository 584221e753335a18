// A Foxglove WebSocket server (the ws-protocol, spec v1: subprotocols foxglove.websocket.v1 and
// foxglove.sdk.v1, the same protocol) for watching a run live in Foxglove or Lichtblick. On
// connection a client gets serverInfo (capability "time") and one advertise of every channel;
// it subscribes and unsubscribes; each message on a subscribed channel reaches it as a binary
// Message Data frame (0x01, subscription id u32 LE, log time u64 LE ns, payload), and each new
// server time as a Time frame (0x02, u64 LE ns).
//
// The caller's thread (the simulation loop) never waits on a socket: Publish() and
// PublishTime() copy the bytes into each subscribed client's queue and return; the server's own
// thread writes them. A client whose queue holds more than max_queued_bytes_per_client (a slow
// reader) loses the newest messages, counted in WsServerStats::messages_dropped. Anything a
// client sends that is not a valid subscribe / unsubscribe (garbage text or binary, unknown
// channel or subscription ids) is answered with a status message and otherwise ignored; a
// frame over max_client_message_bytes closes that client's connection (1009).
//
// Plain bytes and strings only: nothing of DDS or the mission here. Not copyable or movable.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace swima::foxglove {

inline constexpr const char* kSubprotocolV1 = "foxglove.websocket.v1";
inline constexpr const char* kSubprotocolSdkV1 = "foxglove.sdk.v1";

// One advertised channel; its id on the wire is its index in the list plus one.
struct WsChannel {
  std::string topic;            // "/swarm/agent_telemetry"
  std::string encoding;         // "cdr"
  std::string schema_name;      // "swarm_msgs/msg/AgentTelemetry"
  std::string schema_encoding;  // "ros2msg"
  std::string schema;           // the schema text in that encoding
};

struct WsServerOptions {
  std::string address = "127.0.0.1";  // numeric IPv4 / IPv6 or "localhost"
  int port = 8765;                    // Foxglove's usual port; 0: any free, see Url()
  std::string name = "swima-swarm";   // serverInfo's name
  // a client frame above this closes its connection: subscribe requests are small
  std::size_t max_client_message_bytes = 64 * 1024;
  // what may wait for one client's socket before its newest messages are dropped
  std::size_t max_queued_bytes_per_client = 8u << 20;
  std::size_t max_clients = 16;  // more are refused at the handshake (503)
};

// Counters since Start(); monotonic.
struct WsServerStats {
  uint64_t clients_accepted = 0;
  uint64_t clients_refused = 0;   // too many, or no subprotocol of ours offered
  uint64_t messages_sent = 0;     // Message Data frames handed to a client's socket
  uint64_t messages_dropped = 0;  // frames (data, time, status) not queued: the client was slow
  uint64_t client_errors = 0;     // invalid requests answered with a status message
  uint64_t connections_cut = 0;   // closed for a frame above max_client_message_bytes
};

class WsServer {
 public:
  WsServer(WsServerOptions options, std::vector<WsChannel> channels);
  ~WsServer();  // closes every connection and joins the server's thread
  WsServer(const WsServer&) = delete;
  WsServer& operator=(const WsServer&) = delete;

  // Listens and starts the server's thread; throws std::runtime_error if it cannot listen.
  void Start();
  std::string Url() const;  // "ws://127.0.0.1:8765", with the real port once started

  // True when some client is subscribed to the channel at `channel_index` (cheap: lets the
  // caller skip work nobody will see).
  bool Subscribed(std::size_t channel_index) const;
  // One message of the channel at `channel_index` to every client subscribed to it; never
  // blocks on a socket. An index out of range is ignored.
  void Publish(std::size_t channel_index, uint64_t log_time_ns, const uint8_t* data,
               std::size_t size);
  // The server's clock (simulated time) to every client, when it changed.
  void PublishTime(uint64_t time_ns);

  WsServerStats Stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swima::foxglove
