// The address the web UI listens on, as the command line writes it: "[ADDR:]PORT".
#pragma once

#include <string>

namespace swima::web {

struct ServeAddress {
  std::string address = "127.0.0.1";  // numeric IPv4 or IPv6 (without brackets), or "localhost"
  int port = 8080;                    // 0..65535; 0 asks the system for any free port
};

// Parses "PORT", "ADDR:PORT" or "[IPV6]:PORT" (e.g. "8080", "0.0.0.0:8080", "[::1]:8080").
// Without ADDR the address is 127.0.0.1: the UI is local unless told otherwise. Throws
// std::invalid_argument naming the text and the problem for anything else (empty parts,
// non-digits, a port above 65535, an address that is not numeric IPv4/IPv6 or "localhost").
ServeAddress ParseServeAddress(const std::string& text);

// "127.0.0.1:8080", "[::1]:8080": the inverse of ParseServeAddress.
std::string FormatServeAddress(const ServeAddress& address);

}  // namespace swima::web
