// The static load cases shared by FETire and FTire (ftire/static_case.h).
#include "ftire/static_case.h"

namespace ftire {

const char* to_string(StaticCase c) {
  switch (c) {
    case StaticCase::kFlat: return "flat";
    case StaticCase::kCleatTransversal: return "cleat-transversal";
    case StaticCase::kCleatLongitudinal: return "cleat-longitudinal";
    case StaticCase::kCamberFlat: return "camber-flat";
    case StaticCase::kCamberCleat: return "camber-cleat";
    case StaticCase::kLateral: return "lateral";
    case StaticCase::kLongitudinal: return "longitudinal";
    case StaticCase::kTorsion: return "torsion";
  }
  return "?";
}

std::optional<StaticCase> parse_static_case(std::string_view name) {
  for (StaticCase c : {StaticCase::kFlat, StaticCase::kCleatTransversal, StaticCase::kCleatLongitudinal,
                       StaticCase::kCamberFlat, StaticCase::kCamberCleat, StaticCase::kLateral, StaticCase::kLongitudinal,
                       StaticCase::kTorsion})
    if (name == to_string(c)) return c;
  return std::nullopt;
}

bool is_cleat_case(StaticCase c) {
  return c == StaticCase::kCleatTransversal || c == StaticCase::kCleatLongitudinal || c == StaticCase::kCamberCleat;
}
bool is_camber_case(StaticCase c) { return c == StaticCase::kCamberFlat || c == StaticCase::kCamberCleat; }
bool is_tangential_case(StaticCase c) {
  return c == StaticCase::kLateral || c == StaticCase::kLongitudinal || c == StaticCase::kTorsion;
}

}  // namespace ftire
