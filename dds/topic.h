// Topic<T>: a topic of a participant, named and typed by TopicTraits<T>.
#pragma once

#include "dds/detail/untyped.h"
#include "dds/entity.h"
#include "dds/participant.h"
#include "dds/topic_traits.h"

namespace swima::dds {

// Writers and readers create their own Topic; create one directly only to hold the topic
// open. Creating the same topic twice in a participant is fine (Cyclone shares it).
template <TopicType T>
class Topic : public Entity {
 public:
  explicit Topic(const Participant& participant, const Qos& qos = TopicTraits<T>::DefaultQos())
      : Entity(detail::CreateTopic(participant.handle(), TopicTraits<T>::Descriptor(),
                                   TopicTraits<T>::kTopicName, qos)) {}

  static constexpr const char* name() noexcept { return TopicTraits<T>::kTopicName; }
};

}  // namespace swima::dds
