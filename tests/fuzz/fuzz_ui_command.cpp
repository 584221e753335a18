// libFuzzer target: the web UI's pure request checks, on the same bytes. ParseUiCommand (the
// body of POST /api/control) returns a command that keeps ui_command.h's contract or throws
// std::invalid_argument; IsCleanRequestPath/FindStaticFile (every request's path) only let
// through what the route table serves; ParseServeAddress (--serve) returns an address that
// formats back to itself or throws std::invalid_argument.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_support.h"
#include "static_files.h"
#include "swima/web/serve_address.h"
#include "swima/web/ui_command.h"

using swima::fuzz::Finding;
using swima::fuzz::UnexpectedException;

namespace {

void CheckCommand(const std::string& body) {
  swima::web::UiCommand c;
  try {
    c = swima::web::ParseUiCommand(body);
  } catch (const std::invalid_argument&) {
    return;
  } catch (const std::exception& e) {
    UnexpectedException("ParseUiCommand", e);
  }
  if (c.command == "speed") {
    if (!std::isfinite(c.value) || c.value < swima::mission::kMinRealtimeFactor ||
        c.value > swima::mission::kMaxRealtimeFactor) {
      Finding("speed with a bad value accepted");
    }
  } else if (c.command != "pause" && c.command != "resume" && c.command != "kill") {
    Finding("unknown command accepted: " + c.command);
  }
}

void CheckPath(const std::string& path) {
  namespace d = swima::web::detail;
  if (!d::IsCleanRequestPath(path)) return;
  if (path.empty() || path.front() != '/') Finding("clean path without a leading '/'");
  if (path.find('\\') != std::string::npos) Finding("clean path with a backslash");
  if (path.find("/../") != std::string::npos || path.ends_with("/..") ||
      path.find("/./") != std::string::npos || path.ends_with("/.")) {
    Finding("clean path with a dot segment: " + path);
  }
  if (const d::StaticFile* f = d::FindStaticFile(path)) {
    if (f->url_path != path) Finding("FindStaticFile returned another path");
    if (f->file.is_absolute() || f->file.string().find("..") != std::string::npos) {
      Finding("static file outside static_dir");
    }
    (void)d::ContentTypeForPath(f->file);
  }
}

void CheckServeAddress(const std::string& text) {
  swima::web::ServeAddress a;
  try {
    a = swima::web::ParseServeAddress(text);
  } catch (const std::invalid_argument&) {
    return;
  } catch (const std::exception& e) {
    UnexpectedException("ParseServeAddress", e);
  }
  if (a.port < 0 || a.port > 65535) Finding("port out of range accepted");
  try {
    const swima::web::ServeAddress b = swima::web::ParseServeAddress(FormatServeAddress(a));
    if (b.address != a.address || b.port != a.port) Finding("ServeAddress does not round-trip");
  } catch (const std::exception& e) {
    Finding(std::string("formatted address refused: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  CheckCommand(text);
  CheckPath(text);
  CheckServeAddress(text);
  return 0;
}
