// TestDomain: a DDS domain id no other swima test on this machine is using right now, so
// concurrent ctest runs never see each other's traffic. Shared with tests/interop/*.sh, which
// take the same lock files with flock(1).
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace swima::dds::testing {

// Domains 1..230: 0 is left to real runs, and with MaxAutoParticipantIndex 119 the ports of
// domain 232 would pass 65535.
constexpr uint32_t kFirstTestDomain = 1;
constexpr uint32_t kLastTestDomain = 230;

inline std::string DomainLockPath(uint32_t domain_id) {
  return "/tmp/swima-dds-domain-" + std::to_string(domain_id) + ".lock";
}

// Holds an exclusive flock on /tmp/swima-dds-domain-<id>.lock for its lifetime, starting the
// search at a PID-derived domain. Move-only.
class TestDomain {
 public:
  TestDomain() {
    constexpr uint32_t kCount = kLastTestDomain - kFirstTestDomain + 1;
    const uint32_t start = static_cast<uint32_t>(getpid()) % kCount;
    for (uint32_t k = 0; k < kCount; ++k) {
      const uint32_t domain = kFirstTestDomain + (start + k) % kCount;
      const int fd = open(DomainLockPath(domain).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
        fd_ = fd;
        id_ = domain;
        return;
      }
      close(fd);
    }
    throw std::runtime_error("TestDomain: every test domain " + std::to_string(kFirstTestDomain) +
                             ".." + std::to_string(kLastTestDomain) + " is locked");
  }
  TestDomain(const TestDomain&) = delete;
  TestDomain& operator=(const TestDomain&) = delete;
  ~TestDomain() {
    if (fd_ >= 0) close(fd_);  // releases the lock
  }

  uint32_t id() const noexcept { return id_; }

 private:
  int fd_ = -1;
  uint32_t id_ = 0;
};

}  // namespace swima::dds::testing
