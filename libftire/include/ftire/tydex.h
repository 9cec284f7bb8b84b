#pragma once
// TYDEX measurement files (format release 1.3, as docs/tydex.md describes the dialect this
// toolchain reads and writes): sections **HEADER, **COMMENTS, **CONSTANTS, **MEASURCHANNELS,
// **MEASURDATA, **END, in that order (COMMENTS and CONSTANTS may be missing).
//
//   **HEADER, **CONSTANTS    NAME  description words ...  UNIT  VALUE      (VALUE one token)
//   **COMMENTS               free text, one comment per line
//   **MEASURCHANNELS         NAME  description words ...  UNIT  FACTOR [OFFSET]
//   **MEASURDATA             one row per sample, one number per channel in channel order;
//                            the token NOTAVAIL (or the header/constant NOTAVAIL's value)
//                            marks a sample that is not available
//
// Fields are separated by white space; the writer aligns them in the classic columns (name 1-10,
// description 11-40, unit 41-50, value 51-). A stored sample s means the physical value
// s * FACTOR + OFFSET in UNIT; the accessors convert to SI (units.h). Parsing keeps everything
// as written, so that errors about a channel's unit point at the channel's line.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "ftire/units.h"

namespace ftire {

/// One line of **HEADER or **CONSTANTS.
struct TydexEntry {
  std::string name;         ///< e.g. "RELEASE", "LONGVEL"
  std::string description;  ///< free words (may be empty)
  std::string unit;         ///< as written; "-" for none
  std::string value;        ///< the value token as written
  int line = 0;             ///< 1-based line in the file (0 for entries built in code)
};

/// One measured channel: its line in **MEASURCHANNELS and its column of **MEASURDATA.
struct TydexChannel {
  std::string name;
  std::string description;
  std::string unit = "-";
  double factor = 1.0;  ///< physical = stored * factor + offset, in `unit`
  double offset = 0.0;
  int line = 0;
  /// physical values in `unit` (factor and offset applied); NaN: NOTAVAIL
  std::vector<double> values;
};

struct TydexFile {
  std::string label;  ///< file name used in messages
  std::vector<TydexEntry> header;
  std::vector<std::string> comments;
  std::vector<TydexEntry> constants;
  std::vector<TydexChannel> channels;
  int data_line = 0;  ///< line of **MEASURDATA

  const TydexEntry* find_header(const std::string& name) const;
  const TydexEntry* find_constant(const std::string& name) const;
  const TydexChannel* find_channel(const std::string& name) const;
  /// The constant's value in SI of dimension `d`, or nullopt when there is no such constant.
  /// Throws InputError (file:line, **CONSTANTS.NAME, expected a number in a unit of `d`) when
  /// the unit is unknown or of another dimension or the value is not a number.
  std::optional<double> constant_si(const std::string& name, Dimension d) const;
  /// The constant's value token (strings: profile names, rig kinds), or nullopt.
  std::optional<std::string> constant_text(const std::string& name) const;
  /// The channel's samples in SI of dimension `d` (NaN where not available), or nullopt when
  /// there is no such channel. Throws InputError at the channel's line for an unknown unit or
  /// one of another dimension.
  std::optional<std::vector<double>> channel_si(const std::string& name, Dimension d) const;
  std::size_t samples() const { return channels.empty() ? 0 : channels.front().values.size(); }
};

/// Parses TYDEX text; `label` names the file in errors (InputError: label:line:column, the
/// section and item, expected, found).
TydexFile parse_tydex(const std::string& text, const std::string& label);
/// Reads and parses the file at `path`.
TydexFile read_tydex_file(const std::string& path);
/// True when the text's first non-blank line is **HEADER (how tools tell TYDEX from CSV).
bool looks_like_tydex(const std::string& text);
/// The file as TYDEX text (release 1.3 layout). Samples are stored as (value - offset) / factor
/// with 9 significant digits (far below any measurement's resolution); NaN as NOTAVAIL.
std::string format_tydex(const TydexFile& file);

/// The SI factor and offset of a unit as written in TYDEX files ("N", "kN", "km/h", "deg",
/// "kPa", "-", "1", "%"), for dimension `d`: SI = value * factor + offset. nullopt when the unit
/// is unknown or not of that dimension.
struct UnitConversion {
  double factor = 1.0;
  double offset = 0.0;
};
std::optional<UnitConversion> tydex_unit_to_si(const std::string& unit, Dimension d);

inline constexpr double kNotAvailable = std::numeric_limits<double>::quiet_NaN();

}  // namespace ftire
