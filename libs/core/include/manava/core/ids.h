// Strongly typed integer ids, so an AgentId can never be passed where an EntityId is expected.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>

namespace manava {

/// A dense index tagged by what it indexes. Default-constructed ids are invalid.
template <class Tag>
class StrongId {
 public:
  using value_type = std::uint32_t;
  static constexpr value_type kInvalid = std::numeric_limits<value_type>::max();

  constexpr StrongId() = default;
  constexpr explicit StrongId(value_type v) : value_(v) {}

  constexpr value_type value() const { return value_; }
  constexpr bool valid() const { return value_ != kInvalid; }
  constexpr explicit operator bool() const { return valid(); }
  constexpr auto operator<=>(const StrongId&) const = default;

 private:
  value_type value_ = kInvalid;
};

struct EntityTag;
struct AgentTag;
struct CellTag;
using EntityId = StrongId<EntityTag>;  ///< index of an entity (object, furniture or agent) in a Scene
using AgentId = StrongId<AgentTag>;    ///< index of an agent in a Scene's agent list

}  // namespace manava

template <class Tag>
struct std::hash<manava::StrongId<Tag>> {
  std::size_t operator()(const manava::StrongId<Tag>& id) const noexcept { return id.value(); }
};
