#pragma once
// The static load cases of FTire/calc (the seed, section 2), shared by FETire/static and FTire's
// static solver so that both answer the same cases under the same names.
#include <optional>
#include <string_view>

namespace ftire {

/// The load cases of FTire/calc.
enum class StaticCase {
  kFlat,               ///< vertical deflection on a flat road
  kCleatTransversal,   ///< on a cleat across the tread (bar along y)
  kCleatLongitudinal,  ///< on a cleat along the tread (bar along x)
  kCamberFlat,         ///< on a flat road at camber
  kCamberCleat,        ///< on a cleat at camber (transversal unless the cleat's angle says otherwise)
  kLateral,            ///< loaded on a flat road, then the road moved along y at high friction
  kLongitudinal,       ///< ... moved along x
  kTorsion             ///< ... turned about its normal
};
/// "flat", "cleat-transversal", "cleat-longitudinal", "camber-flat", "camber-cleat", "lateral",
/// "longitudinal", "torsion".
const char* to_string(StaticCase c);
/// The case of a name as to_string() writes it, or nullopt.
std::optional<StaticCase> parse_static_case(std::string_view name);
bool is_cleat_case(StaticCase c);
bool is_camber_case(StaticCase c);
/// lateral, longitudinal, torsion: a tangential stage after the vertical one.
bool is_tangential_case(StaticCase c);

}  // namespace ftire
