// The MJPEG stream: viewers get the newest frames, at most max_stream_fps, at most
// max_stream_clients of them, and a stalled viewer neither blocks PublishFrame nor makes
// the server hold more frames.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "swima/web/ui_server.h"
#include "web_test_support.h"

namespace swima::web {
namespace {

using test::ClientFor;
using test::FirstStatus;
using test::RawSocket;
using test::TempStaticDir;
using test::TestOptions;
using Clock = std::chrono::steady_clock;

// The frame published as number `n`: its text names it; padded to `bytes`.
std::vector<std::uint8_t> FrameBytes(std::uint64_t n, std::size_t bytes = 2000) {
  std::string text = "\xff\xd8 frame " + std::to_string(n) + " ";
  text.resize(std::max(bytes, text.size()), static_cast<char>('a' + n % 26));
  return {text.begin(), text.end()};
}

struct Part {
  std::uint64_t sequence = 0;
  std::string body;
};

// Takes the complete parts off the front of a multipart/x-mixed-replace byte stream.
std::vector<Part> TakeParts(std::string& bytes) {
  std::vector<Part> parts;
  for (;;) {
    const auto head_end = bytes.find("\r\n\r\n");
    if (bytes.rfind("--swimaframe\r\n", 0) != 0 || head_end == std::string::npos) break;
    const std::string head = bytes.substr(0, head_end);
    const auto length_at = head.find("Content-Length: ");
    const auto sequence_at = head.find("X-Frame-Sequence: ");
    EXPECT_NE(head.find("Content-Type: image/jpeg"), std::string::npos) << head;
    if (length_at == std::string::npos || sequence_at == std::string::npos) break;
    const std::size_t length = std::stoul(head.substr(length_at + 16));
    const std::size_t body_at = head_end + 4;
    if (bytes.size() < body_at + length + 2) break;
    parts.push_back({std::stoull(head.substr(sequence_at + 18)), bytes.substr(body_at, length)});
    EXPECT_EQ(bytes.substr(body_at + length, 2), "\r\n");
    bytes.erase(0, body_at + length + 2);
  }
  return parts;
}

// Publishes FrameBytes(1), FrameBytes(2), ... every `period` until stopped.
class Publisher {
 public:
  Publisher(UiServer& server, std::chrono::milliseconds period, std::size_t bytes = 2000)
      : thread_([this, &server, period, bytes] {
          for (std::uint64_t n = 1; !stop_; ++n) {
            server.PublishFrame(FrameBytes(n, bytes), static_cast<double>(n) * 0.1);
            published_ = n;
            std::this_thread::sleep_for(period);
          }
        }) {}
  ~Publisher() {
    stop_ = true;
    thread_.join();
  }
  std::uint64_t published() const { return published_; }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> published_{0};
  std::thread thread_;
};

TEST(UiServerStream, DeliversNewestFramesInOrderAtMostMaxFps) {
  TempStaticDir dir;
  UiServerOptions options = TestOptions(dir.dir());
  options.max_stream_fps = 20.0;
  UiServer server(options);
  server.Start();
  Publisher publisher(server, std::chrono::milliseconds(2));

  std::string content_type;
  std::string buffer;
  std::vector<Part> parts;
  const auto start = Clock::now();
  auto client = ClientFor(server);
  const auto res = client->Get(
      "/stream.mjpg",
      [&](const httplib::Response& r) {
        content_type = r.get_header_value("Content-Type");
        return r.status == 200;
      },
      [&](const char* data, std::size_t length) {
        buffer.append(data, length);
        for (Part& p : TakeParts(buffer)) parts.push_back(std::move(p));
        return parts.size() < 5;
      });
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_EQ(content_type, "multipart/x-mixed-replace; boundary=swimaframe");
  ASSERT_GE(parts.size(), 5u);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::vector<std::uint8_t> expected = FrameBytes(parts[i].sequence);
    EXPECT_EQ(parts[i].body, std::string(expected.begin(), expected.end()));
    if (i > 0) {
      EXPECT_GT(parts[i].sequence, parts[i - 1].sequence);
    }
  }
  // frames come at most every 1/20 s (the first at once): fewer than published
  EXPECT_LE(static_cast<double>(parts.size()), elapsed_s * options.max_stream_fps + 2.0);
  EXPECT_LT(parts.size(), publisher.published());
  // counted once written: the fifth may still be on its way to the counter
  EXPECT_GE(server.Stats().stream_frames_sent, 4u);
}

TEST(UiServerStream, AtMostMaxStreamClients) {
  TempStaticDir dir;
  UiServerOptions options = TestOptions(dir.dir());
  options.max_stream_clients = 2;
  UiServer server(options);
  server.Start();
  const std::string request = "GET /stream.mjpg HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";

  std::vector<std::unique_ptr<RawSocket>> viewers;
  for (int i = 0; i < 2; ++i) {
    viewers.push_back(std::make_unique<RawSocket>(server.Port()));
    ASSERT_TRUE(viewers.back()->Send(request));
    std::string head;
    ASSERT_TRUE(viewers.back()->ReadUntil("\r\n\r\n", head));
    EXPECT_EQ(FirstStatus(head), 200) << head;
  }
  EXPECT_EQ(server.Stats().stream_clients_now, 2);

  RawSocket third(server.Port());
  ASSERT_TRUE(third.Send(request));
  std::string refused;
  ASSERT_TRUE(third.ReadUntil("\r\n\r\n", refused));
  EXPECT_EQ(FirstStatus(refused), 503) << refused;
  // /frame.jpg still answers meanwhile (503: no frame yet)
  const auto frame = ClientFor(server)->Get("/frame.jpg");
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->status, 503);

  // a viewer leaves: its place is freed once the server notices (no frame needed)
  viewers.front()->Close();
  int status = 0;
  for (int attempt = 0; attempt < 100 && status != 200; ++attempt) {
    RawSocket next(server.Port());
    ASSERT_TRUE(next.Send(request));
    std::string head;
    ASSERT_TRUE(next.ReadUntil("\r\n\r\n", head));
    status = FirstStatus(head);
    if (status == 200) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(status, 200);
}

TEST(UiServerStream, StalledViewerNeitherBlocksPublishingNorHoldsFrames) {
  TempStaticDir dir;
  UiServerOptions options = TestOptions(dir.dir());
  options.max_stream_fps = 50.0;
  UiServer server(options);
  server.Start();

  // a viewer that asks for the stream and then never reads: its receive window closes
  RawSocket stalled(server.Port(), /*receive_buffer_bytes=*/4096);
  ASSERT_TRUE(stalled.Send("GET /stream.mjpg HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
  std::string head;
  ASSERT_TRUE(stalled.ReadUntil("\r\n\r\n", head));
  ASSERT_EQ(FirstStatus(head), 200);

  // big frames fill the socket buffers within a few sends; publish until the server gives
  // up on the stalled viewer (its write timeout) - every PublishFrame must return meanwhile
  constexpr std::size_t kFrameBytes = 256 * 1024;
  int most_buffers = 0;
  std::uint64_t published = 0;
  const auto give_up = Clock::now() + std::chrono::seconds(60);
  bool healthy_checked = false;
  while (server.Stats().stream_clients_now > 0 && Clock::now() < give_up) {
    ++published;
    server.PublishFrame(FrameBytes(published, kFrameBytes), static_cast<double>(published));
    most_buffers = std::max(most_buffers, server.Stats().frame_buffers_now);
    if (!healthy_checked && server.Stats().stream_frames_sent >= 2) {
      // while the stalled viewer is connected the rest of the server answers, with the
      // newest frame
      const auto frame = ClientFor(server)->Get("/frame.jpg");
      ASSERT_TRUE(frame);
      EXPECT_EQ(frame->status, 200);
      EXPECT_EQ(std::stoull(frame->get_header_value("X-Frame-Sequence")), published);
      healthy_checked = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const UiServerStats stats = server.Stats();
  EXPECT_EQ(stats.stream_clients_now, 0) << "the stalled viewer was never dropped";
  EXPECT_TRUE(healthy_checked);
  // the newest frame plus the one being written to the stalled viewer, never a queue
  EXPECT_LE(most_buffers, 2);
  EXPECT_LT(stats.stream_frames_sent, published);
  std::printf("stalled viewer: %llu frames published, %llu sent, at most %d buffers alive\n",
              static_cast<unsigned long long>(published),
              static_cast<unsigned long long>(stats.stream_frames_sent), most_buffers);
}

TEST(UiServerStream, StopEndsOpenStreams) {
  TempStaticDir dir;
  UiServer server(TestOptions(dir.dir()));
  server.Start();
  server.PublishFrame(FrameBytes(1), 0.1);

  std::mutex mutex;
  std::condition_variable got_part;
  bool received = false;
  bool finished = false;
  std::thread viewer([&] {
    std::string buffer;
    auto client = ClientFor(server);
    (void)client->Get("/stream.mjpg", [&](const char* data, std::size_t length) {
      buffer.append(data, length);
      if (!TakeParts(buffer).empty()) {
        std::lock_guard<std::mutex> lock(mutex);
        received = true;
        got_part.notify_all();
      }
      return true;  // would watch forever
    });
    std::lock_guard<std::mutex> lock(mutex);
    finished = true;
  });
  {
    std::unique_lock<std::mutex> lock(mutex);
    got_part.wait_for(lock, std::chrono::seconds(30), [&] { return received; });
  }
  EXPECT_TRUE(received);
  server.Stop();  // returns: the stream ended
  viewer.join();
  EXPECT_TRUE(finished);
  EXPECT_EQ(server.Stats().stream_clients_now, 0);
}

}  // namespace
}  // namespace swima::web
