// Errors of the DDS layer: every negative Cyclone return code becomes a swima::dds::Error.
#pragma once

#include <dds/dds.h>

#include <source_location>
#include <stdexcept>
#include <string>
#include <string_view>

namespace swima::dds {

#if defined(__cpp_lib_source_location)
using SourceLocation = std::source_location;
#else
// clang 14 with libstdc++ 12 (the sanitizer and fuzz build) has no std::source_location: it
// needs __builtin_source_location (clang 15). The same three facts from older builtins.
class SourceLocation {
 public:
  static constexpr SourceLocation current(const char* file = __builtin_FILE(),
                                          unsigned line = __builtin_LINE(),
                                          const char* function = __builtin_FUNCTION()) noexcept {
    SourceLocation s;
    s.file_ = file;
    s.line_ = line;
    s.function_ = function;
    return s;
  }
  constexpr const char* file_name() const noexcept { return file_; }
  constexpr unsigned line() const noexcept { return line_; }
  constexpr const char* function_name() const noexcept { return function_; }

 private:
  const char* file_ = "";
  unsigned line_ = 0;
  const char* function_ = "";
};
#endif

// Thrown when a Cyclone call fails. what() reads
// "dds_create_participant failed: Bad Parameter (-3) [dds/participant.cpp:41 in Participant]".
class Error : public std::runtime_error {
 public:
  Error(std::string_view call, dds_return_t code, SourceLocation where = SourceLocation::current());

  // The Cyclone call that failed, e.g. "dds_create_writer".
  const std::string& call() const noexcept { return call_; }
  // The negative DDS_RETCODE_* value.
  dds_return_t code() const noexcept { return code_; }

 private:
  std::string call_;
  dds_return_t code_;
};

// Returns `result` when it is not negative, otherwise throws Error naming `call`.
// Use on every Cyclone call that returns an entity or a dds_return_t.
inline int32_t Check(int32_t result, std::string_view call,
                     SourceLocation where = SourceLocation::current()) {
  if (result < 0) throw Error(call, result, where);
  return result;
}

}  // namespace swima::dds
