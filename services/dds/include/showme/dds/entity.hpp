// RAII ownership of one Cyclone DDS entity handle. Deleting an entity deletes its children, so
// owners are declared parent first; a destructor logs a failure and never throws.
#pragma once

#include <dds/dds.h>

#include <string_view>

namespace showme::dds {

class Entity {
 public:
  Entity() = default;
  // Takes ownership of `handle`; throws DdsError naming `operation` when it is an error code.
  Entity(dds_entity_t handle, std::string_view operation);
  ~Entity();
  Entity(Entity&& other) noexcept;
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  [[nodiscard]] dds_entity_t handle() const noexcept { return handle_; }
  [[nodiscard]] explicit operator bool() const noexcept { return handle_ > 0; }

 private:
  void reset() noexcept;
  dds_entity_t handle_{0};
};

}  // namespace showme::dds
