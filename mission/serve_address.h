// An address to listen on as the command line and the mission file write it, "[ADDR:]PORT":
// the web UI's (--serve) and the Foxglove server's (--foxglove, outputs.foxglove).
#pragma once

#include <optional>
#include <string>

namespace swima::mission {

struct ServeAddress {
  std::string address = "127.0.0.1";  // numeric IPv4 or IPv6 (without brackets), or "localhost"
  int port = 8080;                    // 0..65535; 0 asks the system for any free port
};

// Parses "PORT", "ADDR:PORT" or "[IPV6]:PORT" (e.g. "8080", "0.0.0.0:8080", "[::1]:8080").
// Without ADDR the address is 127.0.0.1: a server is local unless told otherwise. Throws
// std::invalid_argument naming the text and the problem for anything else (empty parts,
// non-digits, a port above 65535, an address that is not numeric IPv4/IPv6 or "localhost").
ServeAddress ParseServeAddress(const std::string& text);

// The Foxglove server's address (--foxglove, outputs.foxglove): "off" (no server, nullopt) or
// an [ADDR:]PORT as ParseServeAddress takes it, which throws for anything else.
std::optional<ServeAddress> ParseServeAddressOrOff(const std::string& text);

// "127.0.0.1:8080", "[::1]:8080": the inverse of ParseServeAddress.
std::string FormatServeAddress(const ServeAddress& address);

}  // namespace swima::mission
