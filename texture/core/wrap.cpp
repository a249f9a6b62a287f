#include "texture/core/wrap.h"

namespace tt {

std::optional<Wrap> parse_wrap(std::string_view name) {
  if (name == "repeat") return Wrap::Repeat;
  if (name == "clamp") return Wrap::Clamp;
  if (name == "mirror") return Wrap::Mirror;
  if (name == "black") return Wrap::Black;
  return std::nullopt;
}

std::string_view to_string(Wrap w) {
  switch (w) {
    case Wrap::Repeat: return "repeat";
    case Wrap::Clamp: return "clamp";
    case Wrap::Mirror: return "mirror";
    case Wrap::Black: return "black";
  }
  return "?";
}

}  // namespace tt
