#include "showme/dds/entity.hpp"

#include <spdlog/spdlog.h>

#include <utility>

#include "showme/dds/error.hpp"

namespace showme::dds {

Entity::Entity(dds_entity_t handle, std::string_view operation) : handle_(check(handle, operation)) {}

Entity::~Entity() { reset(); }

Entity::Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    reset();
    handle_ = std::exchange(other.handle_, 0);
  }
  return *this;
}

void Entity::reset() noexcept {
  if (handle_ <= 0) return;
  const dds_return_t code = dds_delete(handle_);
  // A child is gone already when its parent was deleted first: nothing to release then.
  if (code < 0 && code != DDS_RETCODE_BAD_PARAMETER && code != DDS_RETCODE_ALREADY_DELETED) {
    spdlog::warn("DDS: deleting entity {} failed: {}", handle_, dds_strretcode(code));
  }
  handle_ = 0;
}

}  // namespace showme::dds
