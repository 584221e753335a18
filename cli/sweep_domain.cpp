#include "sweep_domain.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>
#include <utility>

namespace swima::cli {

std::optional<DomainLock> DomainLock::TakeFree(std::uint32_t preferred) {
  const std::uint32_t span = kLastSweepDomain - kFirstSweepDomain + 1;
  for (std::uint32_t k = 0; k < span; ++k) {
    const std::uint32_t d = kFirstSweepDomain + (preferred - kFirstSweepDomain + k) % span;
    if (auto lock = TryTake(d)) return lock;
  }
  return std::nullopt;
}

std::optional<DomainLock> DomainLock::TryTake(std::uint32_t domain) {
  const std::string path = "/tmp/swima-dds-domain-" + std::to_string(domain) + ".lock";
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) return std::nullopt;
  if (flock(fd, LOCK_EX | LOCK_NB) == 0) return DomainLock(domain, fd);
  close(fd);
  return std::nullopt;
}

DomainLock::DomainLock(DomainLock&& other) noexcept
    : domain_(other.domain_), fd_(std::exchange(other.fd_, -1)) {}

DomainLock& DomainLock::operator=(DomainLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    domain_ = other.domain_;
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

DomainLock::~DomainLock() {
  if (fd_ >= 0) close(fd_);
}

}  // namespace swima::cli
