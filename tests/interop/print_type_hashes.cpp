// print_type_hashes: "<DDS type name> <RIHS01 hash>" for every topic type of the swarm and for
// ros_discovery_info's, as dds/type_hash.h computes them from idl/*/msg/*.msg.
#include <cstdio>
#include <tuple>

#include "dds/topic_traits.h"
#include "dds/type_hash.h"

int main() {
  using namespace swima::dds;
  const auto print = [](const char* type) {
    std::printf("%s %s\n", type, TypeHashOfDdsType(type).c_str());
  };
  std::apply([&](auto... t) { (print(TypeName<decltype(t)>()), ...); }, AllTopicTypes{});
  print(TypeName<ParticipantEntitiesInfo>());
  return 0;
}
