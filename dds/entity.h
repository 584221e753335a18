// Entity: owns one Cyclone entity handle; the base of every RAII type in swima::dds.
#pragma once

#include <dds/dds.h>

#include <utility>

namespace swima::dds {

// Move-only owner of a dds_entity_t. The destructor deletes the entity (and Cyclone deletes
// its children with it) and never throws. Deleting a parent first is allowed: the child's
// later delete finds the handle gone and does nothing, and using the child then throws Error.
class Entity {
 public:
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      Reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  ~Entity() { Reset(); }

  // The Cyclone handle; 0 after a move.
  dds_entity_t handle() const noexcept { return handle_; }
  explicit operator bool() const noexcept { return handle_ > 0; }

  // The instance handle other entities use to name this one (e.g. in SampleInfo).
  dds_instance_handle_t InstanceHandle() const;

  Entity() = default;
  // Adopts `handle`, which Check() has already accepted (dds/ internals).
  explicit Entity(dds_entity_t handle) noexcept : handle_(handle) {}

 private:
  void Reset() noexcept {
    if (handle_ > 0) (void)dds_delete(handle_);
    handle_ = 0;
  }

  dds_entity_t handle_ = 0;
};

}  // namespace swima::dds
