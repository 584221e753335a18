// UiServer's routes through a real HTTP client on an ephemeral port of 127.0.0.1.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "swima/web/ui_server.h"
#include "web_test_support.h"

namespace swima::web {
namespace {

using nlohmann::json;
using test::ClientFor;
using test::TempStaticDir;
using test::TestOptions;

class UiServerRoutes : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<UiServer>(TestOptions(static_dir_.dir()));
    server_->Start();
    client_ = ClientFor(*server_);
  }

  // POST /api/control with a JSON body
  httplib::Result Control(const std::string& body) {
    return client_->Post("/api/control", body, "application/json");
  }

  static std::string ErrorMessage(const httplib::Result& res) {
    const json body = json::parse(res->body, nullptr, false);
    return body.is_object() && body.contains("error") ? body["error"].get<std::string>() : "";
  }

  TempStaticDir static_dir_;
  std::unique_ptr<UiServer> server_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(UiServerRoutes, ServesThePageAndItsFilesWithTheirTypes) {
  struct Case {
    const char* path;
    const char* type;
    const char* body_part;
  };
  for (const Case c :
       {Case{"/", "text/html; charset=utf-8", "index page"},
        Case{"/index.html", "text/html; charset=utf-8", "index page"},
        Case{"/static/app.js", "text/javascript; charset=utf-8", "console.log"},
        Case{"/static/style.css", "text/css; charset=utf-8", "margin"},
        Case{"/static/favicon.png", "image/png", "PNG"},
        Case{"/static/vendor/uPlot.iife.min.js", "text/javascript; charset=utf-8", "var uPlot"},
        Case{"/static/vendor/uPlot.min.css", "text/css; charset=utf-8", ".uplot"}}) {
    const auto res = client_->Get(c.path);
    ASSERT_TRUE(res) << c.path << ": " << httplib::to_string(res.error());
    EXPECT_EQ(res->status, 200) << c.path;
    EXPECT_EQ(res->get_header_value("Content-Type"), c.type) << c.path;
    EXPECT_NE(res->body.find(c.body_part), std::string::npos) << c.path;
    EXPECT_EQ(res->get_header_value("X-Content-Type-Options"), "nosniff") << c.path;
  }
}

TEST_F(UiServerRoutes, HeadWorksWhereGetDoes) {
  const auto res = client_->Head("/static/app.js");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_TRUE(res->body.empty());
}

TEST_F(UiServerRoutes, MissingVendorFileIs404WithAHint) {
  std::filesystem::remove(static_dir_.dir() / "node_modules/uplot/dist/uPlot.min.css");
  const auto res = client_->Get("/static/vendor/uPlot.min.css");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 404);
  EXPECT_NE(ErrorMessage(res).find("npm install"), std::string::npos) << res->body;
}

TEST_F(UiServerRoutes, UnknownPathsAre404) {
  for (const char* path : {"/nope", "/static/package.json", "/static/", "/static", "/api",
                           "/api/state/", "/api/state/x", "/static/secret.txt", "/secret.txt",
                           "/etc/passwd", "/favicon.ico", "/index.html/", "/INDEX.HTML"}) {
    const auto res = client_->Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 404) << path;
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json") << path;
    EXPECT_EQ(res->body.find(TempStaticDir::kSecret), std::string::npos) << path;
    EXPECT_EQ(res->body.find("not served"), std::string::npos) << path;
  }
}

TEST_F(UiServerRoutes, TraversalIsRefused) {
  for (const char* path :
       {"/../secret.txt", "/static/../../secret.txt", "/static/%2e%2e/%2e%2e/secret.txt",
        "/%2E%2E/secret.txt", "/static/..%2fsecret.txt", "/static/..%2F..%2Fsecret.txt",
        "/..%5csecret.txt", "/static/vendor/../../../secret.txt", "/%2e%2e%2f%2e%2e%2fetc%2fpasswd",
        "/static/%00app.js", "/./index.html"}) {
    const auto res = client_->Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_TRUE(res->status == 400 || res->status == 404) << path << " -> " << res->status;
    EXPECT_EQ(res->body.find(TempStaticDir::kSecret), std::string::npos) << path;
  }
}

TEST_F(UiServerRoutes, OtherMethodsAre405WithAllow) {
  struct Case {
    httplib::Result res;
    const char* allow;
  };
  Case cases[] = {
      {client_->Post("/", "x", "text/plain"), "GET, HEAD"},
      {client_->Post("/api/state", "{}", "application/json"), "GET, HEAD"},
      {client_->Put("/static/app.js", "x", "text/plain"), "GET, HEAD"},
      {client_->Delete("/frame.jpg"), "GET, HEAD"},
      {client_->Patch("/api/control", "{}", "application/json"), "POST"},
      {client_->Get("/api/control"), "POST"},
      {client_->Options("/api/control"), "POST"},
  };
  for (auto& c : cases) {
    ASSERT_TRUE(c.res);
    EXPECT_EQ(c.res->status, 405);
    EXPECT_EQ(c.res->get_header_value("Allow"), c.allow);
    EXPECT_NE(ErrorMessage(c.res).find("not allowed"), std::string::npos) << c.res->body;
  }
  // and the connection is still good for the next request
  const auto after = client_->Get("/");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
}

// the page reads the speed range here rather than keeping a copy (issue #17 item 7)
TEST_F(UiServerRoutes, LimitsServeTheSpeedRangeBeforeAnyState) {
  const auto res = client_->Get("/api/limits");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->get_header_value("Content-Type"), "application/json");
  EXPECT_EQ(json::parse(res->body), UiLimits());
  EXPECT_EQ(json::parse(res->body)["realtime_factor"]["min"].get<double>(), 0.001);
}

TEST_F(UiServerRoutes, StateReflectsTheLatestPublish) {
  auto res = client_->Get("/api/state");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 503);  // nothing published yet

  server_->PublishState({{"sim_time_s", 1.5}, {"paused", false}, {"agents", json::array()}});
  server_->PublishState({{"sim_time_s", 2.5}, {"paused", true}, {"phase", "survey"}});
  res = client_->Get("/api/state");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->get_header_value("Content-Type"), "application/json");
  EXPECT_EQ(res->get_header_value("Cache-Control"), "no-store");
  const json state = json::parse(res->body);
  EXPECT_DOUBLE_EQ(state["sim_time_s"].get<double>(), 2.5);
  EXPECT_TRUE(state["paused"].get<bool>());
  EXPECT_EQ(state["phase"], "survey");
  EXPECT_EQ(server_->Stats().states_published, 2u);
}

TEST_F(UiServerRoutes, FrameIsTheLatestPublishedBytes) {
  auto res = client_->Get("/frame.jpg");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 503);

  std::vector<std::uint8_t> older(5000, 0x11);
  std::vector<std::uint8_t> newer(7000);
  for (std::size_t i = 0; i < newer.size(); ++i) newer[i] = static_cast<std::uint8_t>(i * 31);
  newer[0] = 0xff;
  newer[1] = 0xd8;
  server_->PublishFrame(older, 1.0);
  server_->PublishFrame(newer, 2.25);
  res = client_->Get("/frame.jpg");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->get_header_value("Content-Type"), "image/jpeg");
  EXPECT_EQ(res->body, std::string(newer.begin(), newer.end()));
  EXPECT_EQ(res->get_header_value("X-Frame-Sequence"), "2");
  EXPECT_DOUBLE_EQ(std::stod(res->get_header_value("X-Sim-Time-S")), 2.25);
}

TEST_F(UiServerRoutes, CommandsArriveThroughTakeCommands) {
  for (const char* body : {R"({"command": "pause"})", R"({"command": "speed", "value": 2.5})",
                           R"({"command": "kill", "agent_id": 3})", R"({"command": "resume"})"}) {
    const auto res = Control(body);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 202) << body << ": " << res->body;
  }
  const std::vector<UiCommand> commands = server_->TakeCommands();
  ASSERT_EQ(commands.size(), 4u);
  EXPECT_EQ(commands[0].command, "pause");
  EXPECT_EQ(commands[1].command, "speed");
  EXPECT_DOUBLE_EQ(commands[1].value, 2.5);
  EXPECT_EQ(commands[2].command, "kill");
  EXPECT_EQ(commands[2].agent_id, 3u);
  EXPECT_EQ(commands[3].command, "resume");
  EXPECT_TRUE(server_->TakeCommands().empty());  // each once
  EXPECT_EQ(server_->Stats().commands_accepted, 4u);
}

TEST_F(UiServerRoutes, BadCommandsAre400NamingTheProblem) {
  struct Case {
    const char* body;
    const char* message_part;
  };
  for (const Case c : {Case{"{not json", "not valid JSON"}, Case{"", "not valid JSON"},
                       Case{"[]", "JSON object"}, Case{"{}", "missing field 'command'"},
                       Case{R"({"command": "fly"})", "unknown command 'fly'"},
                       Case{R"({"command": "kill"})", "needs field 'agent_id'"},
                       Case{R"({"command": "speed", "value": -2})", "must be between 0.001 and"}}) {
    const auto res = Control(c.body);
    ASSERT_TRUE(res) << c.body;
    EXPECT_EQ(res->status, 400) << c.body;
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json");
    EXPECT_NE(ErrorMessage(res).find(c.message_part), std::string::npos) << res->body;
  }
  EXPECT_TRUE(server_->TakeCommands().empty());
}

TEST_F(UiServerRoutes, ControlNeedsJsonContentType) {
  const auto res = client_->Post("/api/control", R"({"command": "pause"})", "text/plain");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 415);
  const auto with_charset =
      client_->Post("/api/control", R"({"command": "pause"})", "application/json; charset=utf-8");
  ASSERT_TRUE(with_charset);
  EXPECT_EQ(with_charset->status, 202);
}

TEST_F(UiServerRoutes, OversizedBodyIs413) {
  const std::string body = R"({"command": "pause", "value": ")" +
                           std::string(server_->Options().max_request_bytes, 'x') + "\"}";
  const auto res = Control(body);
  ASSERT_TRUE(res) << httplib::to_string(res.error());
  EXPECT_EQ(res->status, 413);
  EXPECT_TRUE(server_->TakeCommands().empty());
  // a new connection is served as usual
  const auto next = ClientFor(*server_)->Get("/");
  ASSERT_TRUE(next);
  EXPECT_EQ(next->status, 200);
}

TEST_F(UiServerRoutes, BodyJustUnderTheLimitIsRead) {
  // a valid command padded with whitespace to the limit
  std::string body = R"({"command": "pause"})";
  body += std::string(server_->Options().max_request_bytes - body.size(), ' ');
  const auto res = Control(body);
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 202) << res->body;
}

TEST_F(UiServerRoutes, OversizedHeaderIsRejected) {
  // one header line over httplib's 8192 bytes
  httplib::Headers one_long = {{"X-Long", std::string(10000, 'a')}};
  const auto long_line = client_->Get("/", one_long);
  if (long_line) {
    EXPECT_EQ(long_line->status, 400);
  }
  // many short lines: over the server's 32 KiB for the whole head
  httplib::Headers many;
  for (int i = 0; i < 100; ++i) many.emplace("X-Pad-" + std::to_string(i), std::string(500, 'b'));
  const auto many_lines = ClientFor(*server_)->Get("/", many);
  if (many_lines) {
    EXPECT_EQ(many_lines->status, 400);
  }
  // neither got the page, and the server still serves
  const auto next = ClientFor(*server_)->Get("/");
  ASSERT_TRUE(next);
  EXPECT_EQ(next->status, 200);
  EXPECT_GE(server_->Stats().requests_rejected, 1u);
}

TEST_F(UiServerRoutes, LoopbackServerAnswersOnlyLoopbackHostNames) {
  // DNS rebinding: a page from evil.example re-pointed at 127.0.0.1 sends its own Host
  for (const char* host : {"evil.example", "evil.example:8080", "192.168.1.5", "[fe80::1]:80"}) {
    const auto res = client_->Get("/api/state", {{"Host", host}});
    ASSERT_TRUE(res) << host;
    EXPECT_EQ(res->status, 403) << host;
  }
  for (const char* host : {"localhost", "LOCALHOST:1234", "127.0.0.1", "[::1]:8080", "127.1.2.3"}) {
    const auto res = client_->Get("/", {{"Host", host}});
    ASSERT_TRUE(res) << host;
    EXPECT_EQ(res->status, 200) << host;
  }
  const auto refused = client_->Post("/api/control", {{"Host", "evil.example"}},
                                     R"({"command": "kill", "agent_id": 1})", "application/json");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 403);
  EXPECT_TRUE(server_->TakeCommands().empty());
}

TEST_F(UiServerRoutes, CountsServedAndRejected) {
  const UiServerStats before = server_->Stats();
  ASSERT_TRUE(client_->Get("/"));
  ASSERT_TRUE(client_->Get("/static/app.js"));
  ASSERT_TRUE(client_->Get("/nope"));
  const UiServerStats after = server_->Stats();
  EXPECT_EQ(after.requests_served - before.requests_served, 2u);
  EXPECT_EQ(after.requests_rejected - before.requests_rejected, 1u);
}

// A replay's server: seeks within the span reach TakeCommands; a seek outside it, a
// non-numeric or missing time, and a kill are 400s naming the problem; the server goes on.
TEST(UiServer, ReplaySeeksAndRefusals) {
  TempStaticDir dir;
  UiServerOptions options = TestOptions(dir.dir());
  options.replay = ReplaySpan{0.1, 30.0};
  UiServer server(options);
  server.Start();
  auto client = ClientFor(server);
  const auto post = [&](const std::string& body) {
    return client->Post("/api/control", body, "application/json");
  };
  const auto limits = client->Get("/api/limits");
  ASSERT_TRUE(limits);
  EXPECT_EQ(json::parse(limits->body).at("replay"), json({{"start_s", 0.1}, {"end_s", 30.0}}));
  struct Case {
    const char* body;
    const char* message_part;
  };
  for (const Case c : {Case{R"({"command": "seek", "value": 99})", "within the recording's"},
                       Case{R"({"command": "seek", "value": -3})", "within the recording's"},
                       Case{R"({"command": "seek", "value": "ten"})", "must be a number"},
                       Case{R"({"command": "seek"})", "needs field 'value'"},
                       Case{R"({"command": "seek", "value": 1e999})", "not valid JSON"},
                       Case{R"({"command": "kill", "agent_id": 0})", "replay"}}) {
    const auto res = post(c.body);
    ASSERT_TRUE(res) << c.body;
    EXPECT_EQ(res->status, 400) << c.body;
    const json body = json::parse(res->body, nullptr, false);
    EXPECT_NE(body.value("error", "").find(c.message_part), std::string::npos) << res->body;
  }
  EXPECT_TRUE(server.TakeCommands().empty());
  const auto ok = post(R"({"command": "seek", "value": 12.5})");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 202) << ok->body;
  const std::vector<UiCommand> commands = server.TakeCommands();
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].command, "seek");
  EXPECT_DOUBLE_EQ(commands[0].value, 12.5);
  EXPECT_TRUE(server.Running());
}

TEST(UiServer, RefusesBadOptions) {
  TempStaticDir dir;
  UiServerOptions options = TestOptions(dir.dir());
  options.static_dir = dir.root() / "no-such-dir";
  EXPECT_THROW(UiServer{options}, std::invalid_argument);
  options = TestOptions(dir.dir());
  options.port = 70000;
  EXPECT_THROW(UiServer{options}, std::invalid_argument);
  options = TestOptions(dir.dir());
  options.max_stream_fps = 0.0;
  EXPECT_THROW(UiServer{options}, std::invalid_argument);
  options = TestOptions(dir.dir());
  options.max_stream_clients = 0;
  EXPECT_THROW(UiServer{options}, std::invalid_argument);
  options = TestOptions(dir.dir());
  options.replay = ReplaySpan{5.0, 1.0};
  EXPECT_THROW(UiServer{options}, std::invalid_argument);
}

TEST(UiServer, BindFailureNamesTheAddress) {
  TempStaticDir dir;
  UiServer first(TestOptions(dir.dir()));
  first.Start();
  UiServerOptions options = TestOptions(dir.dir());
  options.port = first.Port();
  UiServer second(options);
  try {
    second.Start();
    FAIL() << "bound a port that is taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.Port())),
              std::string::npos)
        << e.what();
  }
}

TEST(UiServer, StartsOnceStopsTwice) {
  TempStaticDir dir;
  UiServer server(TestOptions(dir.dir()));
  server.Start();
  EXPECT_TRUE(server.Running());
  EXPECT_GT(server.Port(), 0);
  EXPECT_EQ(server.Url(), "http://127.0.0.1:" + std::to_string(server.Port()) + "/");
  EXPECT_THROW(server.Start(), std::logic_error);
  server.Stop();
  server.Stop();
  EXPECT_FALSE(server.Running());
}

TEST(UiServer, OptionsFromServeAddress) {
  const UiServerOptions o = MakeUiServerOptions("0.0.0.0:9123");
  EXPECT_EQ(o.bind_address, "0.0.0.0");
  EXPECT_EQ(o.port, 9123);
  EXPECT_THROW((void)MakeUiServerOptions("nope"), std::invalid_argument);
}

TEST(UiServer, ServesTheRealPage) {
  UiServerOptions options = TestOptions(DefaultStaticDir());
  UiServer server(options);
  server.Start();
  auto client = ClientFor(server);
  const auto page = client->Get("/");
  ASSERT_TRUE(page);
  ASSERT_EQ(page->status, 200);
  for (const char* id : {"id=\"frame\"", "id=\"agents-table\"", "id=\"sim-time\"", "id=\"pause\"",
                         "id=\"resume\"", "id=\"speed\"", "id=\"kill-id\"", "id=\"kill\""}) {
    EXPECT_NE(page->body.find(id), std::string::npos) << id;
  }
  for (const char* path : {"/static/app.js", "/static/style.css", "/static/favicon.png",
                           "/static/vendor/uPlot.iife.min.js", "/static/vendor/uPlot.min.css"}) {
    const auto res = client->Get(path);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 200) << path << " (npm install done?)";
  }
}

}  // namespace
}  // namespace swima::web
