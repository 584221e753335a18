#include "dds/entity.h"

#include "dds/error.h"

namespace swima::dds {

dds_instance_handle_t Entity::InstanceHandle() const {
  dds_instance_handle_t ihandle = 0;
  Check(dds_get_instance_handle(handle_, &ihandle), "dds_get_instance_handle");
  return ihandle;
}

}  // namespace swima::dds
