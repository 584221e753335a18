// DDS domains for the runs of a sweep, taken with the lock files every test and sweep on this
// machine shares (/tmp/swima-dds-domain-D.lock, tests/lib/dds_test_env.sh): a domain is one
// run's while it holds the flock, so two sweeps, or a sweep beside the test suite, never share.
#pragma once

#include <cstdint>
#include <optional>

namespace swima::cli {

// Domains a sweep takes from: 1..232 (Cyclone's range), trying from 100 first, so that
// domain 0 (swarm run's default) and the low domains people pick by hand come last.
inline constexpr std::uint32_t kFirstSweepDomain = 1;
inline constexpr std::uint32_t kLastSweepDomain = 232;
inline constexpr std::uint32_t kPreferredSweepDomain = 100;

class DomainLock {
 public:
  // The first free domain from `preferred` on (wrapping); nullopt when all are held.
  static std::optional<DomainLock> TakeFree(std::uint32_t preferred = kPreferredSweepDomain);
  // Exactly `domain`, if no other process holds it (`swarm run --domain D`); nullopt otherwise.
  static std::optional<DomainLock> TryTake(std::uint32_t domain);

  DomainLock(DomainLock&& other) noexcept;
  DomainLock& operator=(DomainLock&& other) noexcept;
  DomainLock(const DomainLock&) = delete;
  DomainLock& operator=(const DomainLock&) = delete;
  ~DomainLock();

  std::uint32_t domain() const { return domain_; }
  // the locked file descriptor (close-on-exec); a child keeps the lock with a dup() of it
  int fd() const { return fd_; }

 private:
  DomainLock(std::uint32_t domain, int fd) : domain_(domain), fd_(fd) {}
  std::uint32_t domain_ = 0;
  int fd_ = -1;
};

}  // namespace swima::cli
