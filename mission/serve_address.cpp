#include "mission/serve_address.h"

#include <arpa/inet.h>

#include <stdexcept>

namespace swima::mission {

namespace {

// what a message says is expected: an address, or for the Foxglove server also "off"
constexpr const char* kExpected = "[ADDR:]PORT, e.g. 8080, 127.0.0.1:8080 or [::1]:8080";
constexpr const char* kExpectedOrOff =
    "off or [ADDR:]PORT, e.g. 8080, 127.0.0.1:8080 or [::1]:8080";

[[noreturn]] void Fail(const std::string& text, const std::string& problem, const char* expected) {
  throw std::invalid_argument("serve address '" + text + "': " + problem + " (expected " +
                              expected + ")");
}

int ParsePort(const std::string& text, const std::string& digits, const char* expected) {
  if (digits.empty()) Fail(text, "the port is missing", expected);
  if (digits.size() > 5) Fail(text, "port '" + digits + "' is not in 0..65535", expected);
  int port = 0;
  for (const char c : digits) {
    if (c < '0' || c > '9') Fail(text, "port '" + digits + "' is not a decimal number", expected);
    port = port * 10 + (c - '0');
  }
  if (port > 65535) Fail(text, "port '" + digits + "' is not in 0..65535", expected);
  return port;
}

bool IsIpv4(const std::string& address) {
  in_addr out{};
  return inet_pton(AF_INET, address.c_str(), &out) == 1;
}

bool IsIpv6(const std::string& address) {
  in6_addr out{};
  return inet_pton(AF_INET6, address.c_str(), &out) == 1;
}

ServeAddress Parse(const std::string& text, const char* expected) {
  if (text.empty()) Fail(text, "it is empty", expected);
  ServeAddress out;
  if (text.front() == '[') {
    // [IPV6]:PORT
    const auto close = text.find(']');
    if (close == std::string::npos) Fail(text, "'[' without ']'", expected);
    out.address = text.substr(1, close - 1);
    if (!IsIpv6(out.address)) Fail(text, "'" + out.address + "' is not an IPv6 address", expected);
    if (close + 1 >= text.size() || text[close + 1] != ':')
      Fail(text, "the port is missing", expected);
    out.port = ParsePort(text, text.substr(close + 2), expected);
    return out;
  }
  const auto colon = text.rfind(':');
  if (colon == std::string::npos) {
    out.port = ParsePort(text, text, expected);
    return out;
  }
  if (text.find(':') != colon)
    Fail(text, "an IPv6 address needs brackets, e.g. [::1]:8080", expected);
  out.address = text.substr(0, colon);
  if (out.address.empty()) Fail(text, "the address before ':' is empty", expected);
  if (out.address != "localhost" && !IsIpv4(out.address)) {
    Fail(text, "'" + out.address + "' is not a numeric IPv4 address or localhost", expected);
  }
  out.port = ParsePort(text, text.substr(colon + 1), expected);
  return out;
}

}  // namespace

ServeAddress ParseServeAddress(const std::string& text) {
  return Parse(text, kExpected);
}

std::optional<ServeAddress> ParseServeAddressOrOff(const std::string& text) {
  if (text == "off") return std::nullopt;
  return Parse(text, kExpectedOrOff);
}

std::string FormatServeAddress(const ServeAddress& address) {
  const bool v6 = address.address.find(':') != std::string::npos;
  return (v6 ? "[" + address.address + "]" : address.address) + ":" + std::to_string(address.port);
}

}  // namespace swima::mission
