// The project's Cyclone DDS configuration (idl/cyclonedds.xml): loopback, unicast discovery,
// room for many processes. Call UseProjectConfigUnlessSet() in main() before any participant.
#pragma once

#include <filesystem>

namespace swima::dds {

// Where the configuration is: cyclonedds.xml next to the running executable (the build
// copies it into bin/), else idl/cyclonedds.xml in the source tree this was built from.
// Throws std::runtime_error naming both places when neither exists.
std::filesystem::path ProjectConfigPath();

// Sets CYCLONEDDS_URI to ProjectConfigPath() unless CYCLONEDDS_URI is already set (then the
// user's configuration wins). Cyclone reads it when the first participant of a domain is
// created, so call this first.
void UseProjectConfigUnlessSet();

}  // namespace swima::dds
