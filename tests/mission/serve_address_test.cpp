#include "mission/serve_address.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace swima::mission {
namespace {

TEST(ServeAddress, PortAloneBindsLocalhost) {
  const ServeAddress a = ParseServeAddress("8080");
  EXPECT_EQ(a.address, "127.0.0.1");
  EXPECT_EQ(a.port, 8080);
}

TEST(ServeAddress, AddressAndPort) {
  EXPECT_EQ(ParseServeAddress("0.0.0.0:9000").address, "0.0.0.0");
  EXPECT_EQ(ParseServeAddress("0.0.0.0:9000").port, 9000);
  EXPECT_EQ(ParseServeAddress("localhost:1").address, "localhost");
  EXPECT_EQ(ParseServeAddress("127.0.0.1:0").port, 0);
  EXPECT_EQ(ParseServeAddress("127.0.0.1:65535").port, 65535);
}

TEST(ServeAddress, BracketedIpv6) {
  const ServeAddress a = ParseServeAddress("[::1]:8080");
  EXPECT_EQ(a.address, "::1");
  EXPECT_EQ(a.port, 8080);
  EXPECT_EQ(FormatServeAddress(a), "[::1]:8080");
}

TEST(ServeAddress, FormatIsTheInverse) {
  for (const std::string text : {"127.0.0.1:8080", "0.0.0.0:1", "[::]:443", "localhost:80"}) {
    EXPECT_EQ(FormatServeAddress(ParseServeAddress(text)), text);
  }
}

TEST(ServeAddress, RejectsBadInputNamingIt) {
  for (const std::string text :
       {"", ":", ":8080", "127.0.0.1:", "abc", "80a", "-1", "65536", "123456", "1.2.3.4:abc",
        "999.1.1.1:80", "example.com:80", "::1:8080", "[::1]", "[::1]8080", "[nope]:80", "[::1:80",
        "1.2.3.4:+80", " 8080"}) {
    try {
      (void)ParseServeAddress(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + text + "'"), std::string::npos) << e.what();
    }
  }
}

// the Foxglove server's address (--foxglove, outputs.foxglove): also "off", said in the message
TEST(ServeAddress, OffOrAnAddress) {
  EXPECT_FALSE(ParseServeAddressOrOff("off").has_value());
  EXPECT_EQ(ParseServeAddressOrOff("[::1]:8766")->port, 8766);
  for (const std::string text : {"", "Off", "of", "127.0.0.1:99999"}) {
    try {
      (void)ParseServeAddressOrOff(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("'" + text + "'"), std::string::npos) << what;
      EXPECT_NE(what.find("expected off or [ADDR:]PORT"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace swima::mission
