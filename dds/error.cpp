#include "dds/error.h"

#include <filesystem>
#include <sstream>

namespace swima::dds {
namespace {

std::string Describe(std::string_view call, dds_return_t code, const SourceLocation& where) {
  // dir/file.cpp: enough to find the line, short enough to read.
  const std::filesystem::path file(where.file_name());
  std::ostringstream text;
  text << call << " failed: " << dds_strretcode(code) << " (" << code << ") ["
       << (file.parent_path().filename() / file.filename()).string() << ":" << where.line()
       << " in " << where.function_name() << "]";
  return text.str();
}

}  // namespace

Error::Error(std::string_view call, dds_return_t code, SourceLocation where)
    : std::runtime_error(Describe(call, code, where)), call_(call), code_(code) {}

}  // namespace swima::dds
