// Byte archives for the server's checkpoint (server_checkpoint.h): one field list per type,
// `Io(ar, value)`, serves both directions, so what is saved is what is restored. Values are
// this machine's bytes (like the mission log's payloads): a checkpoint is read back by the
// build and machine that wrote it (the log header's struct sizes say so).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <deque>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace swima::planner {
struct LaneSegment;
struct AgentPlan;
struct Allocation;
struct SurveyPlan;
}  // namespace swima::planner

namespace swima::server {
struct AgentDisplay;
}  // namespace swima::server

namespace swima::server::checkpoint {

// The types that are not plain bytes (server_checkpoint.cpp), before the containers use them.
template <class Ar>
void Io(Ar& ar, planner::LaneSegment& l);
template <class Ar>
void Io(Ar& ar, planner::AgentPlan& p);
template <class Ar>
void Io(Ar& ar, planner::Allocation& a);
template <class Ar>
void Io(Ar& ar, planner::SurveyPlan& p);
template <class Ar>
void Io(Ar& ar, AgentDisplay& d);

class Writer {
 public:
  static constexpr bool kLoading = false;
  void Bytes(void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    out_.insert(out_.end(), b, b + n);
  }
  std::vector<uint8_t>& bytes() { return out_; }

 private:
  std::vector<uint8_t> out_;
};

// Throws std::runtime_error when the bytes run out (a checkpoint of another layout).
class Reader {
 public:
  static constexpr bool kLoading = true;
  Reader(const uint8_t* p, size_t n) : p_(p), end_(p + n) {}
  void Bytes(void* p, size_t n) {
    if (static_cast<size_t>(end_ - p_) < n)
      throw std::runtime_error("server checkpoint: ends early (another build's layout?)");
    std::memcpy(p, p_, n);
    p_ += n;
  }
  bool done() const { return p_ == end_; }

 private:
  const uint8_t* p_;
  const uint8_t* end_;
};

template <class Ar, class T>
requires std::is_trivially_copyable_v<T>
void Io(Ar& ar, T& v) {
  ar.Bytes(&v, sizeof v);
}

template <class Ar>
uint64_t IoSize(Ar& ar, size_t n) {
  uint64_t k = n;
  Io(ar, k);
  return k;
}

template <class Ar, class T>
void Io(Ar& ar, std::vector<T>& v) {
  const uint64_t n = IoSize(ar, v.size());
  if constexpr (Ar::kLoading) v.resize(n);
  for (auto& x : v) Io(ar, x);
}

template <class Ar, class T>
void Io(Ar& ar, std::deque<T>& v) {
  const uint64_t n = IoSize(ar, v.size());
  if constexpr (Ar::kLoading) v.resize(n);
  for (auto& x : v) Io(ar, x);
}

template <class Ar, class K, class V>
void Io(Ar& ar, std::map<K, V>& m) {
  const uint64_t n = IoSize(ar, m.size());
  if constexpr (Ar::kLoading) {
    m.clear();
    for (uint64_t i = 0; i < n; ++i) {
      K k{};
      V v{};
      Io(ar, k);
      Io(ar, v);
      m.emplace(k, std::move(v));
    }
  } else {
    for (auto& [k, v] : m) {
      K key = k;
      Io(ar, key);
      Io(ar, v);
    }
  }
}

template <class Ar, class T>
void Io(Ar& ar, std::optional<T>& o) {
  bool has = o.has_value();
  Io(ar, has);
  if constexpr (Ar::kLoading) {
    if (has) {
      o.emplace();
    } else {
      o.reset();
    }
  }
  if (has) Io(ar, *o);
}

// Several fields in order.
template <class Ar, class... T>
void IoAll(Ar& ar, T&... v) {
  (Io(ar, v), ...);
}

}  // namespace swima::server::checkpoint
