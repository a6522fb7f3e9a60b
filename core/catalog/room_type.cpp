#include "core/catalog/room_type.h"

namespace cogddn::core {

std::string_view room_type_name(RoomType t) {
  switch (t) {
    case RoomType::Kitchen:
      return "Kitchen";
    case RoomType::LivingRoom:
      return "LivingRoom";
    case RoomType::Bedroom:
      return "Bedroom";
    case RoomType::Bathroom:
      return "Bathroom";
  }
  return "?";
}

std::optional<RoomType> parse_room_type(std::string_view name) {
  for (RoomType t : kAllRoomTypes)
    if (room_type_name(t) == name) return t;
  return std::nullopt;
}

}  // namespace cogddn::core
