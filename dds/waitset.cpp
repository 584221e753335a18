#include "dds/waitset.h"

#include "dds/error.h"

namespace swima::dds {

GuardCondition::GuardCondition(const Participant& participant)
    : Entity(Check(dds_create_guardcondition(participant.handle()), "dds_create_guardcondition")) {}

void GuardCondition::Trigger() {
  Check(dds_set_guardcondition(handle(), true), "dds_set_guardcondition");
}

void GuardCondition::Reset() {
  Check(dds_set_guardcondition(handle(), false), "dds_set_guardcondition");
}

WaitSet::WaitSet()
    : Entity(Check(dds_create_waitset(DDS_CYCLONEDDS_HANDLE), "dds_create_waitset")) {}

WaitSet::WaitSet(const Participant& participant)
    : Entity(Check(dds_create_waitset(participant.handle()), "dds_create_waitset")) {}

void WaitSet::AttachDataOf(dds_entity_t reader, intptr_t token) {
  Entity condition(
      Check(dds_create_readcondition(
                reader, DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ANY_INSTANCE_STATE),
            "dds_create_readcondition"));
  Check(dds_waitset_attach(handle(), condition.handle(), token), "dds_waitset_attach");
  conditions_.push_back(std::move(condition));
  ++attached_;
}

void WaitSet::Attach(const GuardCondition& guard, intptr_t token) {
  Check(dds_waitset_attach(handle(), guard.handle(), token), "dds_waitset_attach");
  ++attached_;
}

std::vector<intptr_t> WaitSet::Wait(std::chrono::nanoseconds timeout) {
  std::vector<intptr_t> fired(attached_);
  const int32_t n = Check(dds_waitset_wait(handle(), fired.data(), fired.size(), timeout.count()),
                          "dds_waitset_wait");
  fired.resize(std::min(fired.size(), static_cast<std::size_t>(n)));
  return fired;
}

}  // namespace swima::dds
