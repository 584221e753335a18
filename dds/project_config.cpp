#include "dds/project_config.h"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>

#ifndef SWIMA_DDS_SOURCE_CONFIG
#error "SWIMA_DDS_SOURCE_CONFIG (absolute path of idl/cyclonedds.xml) must be defined"
#endif

namespace swima::dds {
namespace {

constexpr const char* kFileName = "cyclonedds.xml";

std::filesystem::path NextToExecutable() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return exe.parent_path() / kFileName;
}

}  // namespace

std::filesystem::path ProjectConfigPath() {
  const std::filesystem::path beside = NextToExecutable();
  if (!beside.empty() && std::filesystem::is_regular_file(beside)) return beside;
  const std::filesystem::path source = SWIMA_DDS_SOURCE_CONFIG;
  if (std::filesystem::is_regular_file(source)) return source;
  throw std::runtime_error("swima::dds::ProjectConfigPath: no " + std::string(kFileName) +
                           " next to the executable (" + beside.string() +
                           ") nor in the source tree (" + source.string() +
                           "); set CYCLONEDDS_URI to a Cyclone DDS configuration");
}

void UseProjectConfigUnlessSet() {
  const char* current = std::getenv("CYCLONEDDS_URI");
  if (current != nullptr && current[0] != '\0') return;
  const std::string uri = "file://" + ProjectConfigPath().string();
  if (setenv("CYCLONEDDS_URI", uri.c_str(), 1) != 0) {
    throw std::runtime_error(
        "swima::dds::UseProjectConfigUnlessSet: setenv(CYCLONEDDS_URI) failed");
  }
}

}  // namespace swima::dds
