#pragma once
// The FTire tire data file, schema version 1 (docs/data-file.md, DESIGN.md section 7).
//
// One YAML file holds two documents: the basic data (what a person can measure or look up),
// and optionally, after a line `---`, the preprocessed internal data tied to the basic data by
// the SHA-256 hash of the first document's bytes. The loader turns both into the checked,
// typed structs below; no YAML node leaves it. Everything inside is SI (m, kg, s, N, Pa, rad,
// K; pressures are gauge), whatever unit the file used.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace ftire {

/// The schema version this build reads and writes.
inline constexpr int kTireDataSchemaVersion = 1;

/// Who the tire is.
struct Identification {
  std::string size;                         ///< designation as written, e.g. "205/55 R16 91V"
  std::optional<std::string> name;          ///< free text
  std::optional<std::string> manufacturer;  ///< free text
  bool operator==(const Identification&) const = default;
};

/// Tread depth across the tread: depth[i] at lateral position y[i].
struct TreadDepthProfile {
  std::vector<double> y;      ///< [m] lateral position from the centre plane, strictly increasing
  std::vector<double> depth;  ///< [m] groove depth at y, >= 0
  bool operator==(const TreadDepthProfile&) const = default;
};

/// Belt contour: radial drop of the belt below its centre at lateral position y.
struct BeltProfile {
  std::vector<double> y;     ///< [m] lateral position from the centre plane, strictly increasing
  std::vector<double> drop;  ///< [m] radial drop below the belt centre (positive inwards)
  bool operator==(const BeltProfile&) const = default;
};

/// Outer dimensions and the tread contour.
struct Geometry {
  double rolling_circumference = 0.0;  ///< [m] free rolling circumference at nominal load, pressure
  double overall_diameter = 0.0;  ///< [m] unloaded outer diameter (loader default: from the size)
  double section_width = 0.0;     ///< [m] section width (loader default: from the size)
  double rim_diameter = 0.0;      ///< [m] bead seat diameter
  double rim_width = 0.0;         ///< [m] rim width between the flanges
  double tread_width = 0.0;       ///< [m] width of the tread, < section_width
  /// [m] uniform groove depth, or a profile across the tread.
  std::variant<double, TreadDepthProfile> tread_depth = 0.0;
  double cap_base_height = 0.0;  ///< [m] rubber between the belt and the groove bottom
  std::optional<BeltProfile> belt_profile;  ///< absent: flat belt
  bool operator==(const Geometry&) const = default;
};

struct Mass {
  double total = 0.0;          ///< [kg] tire mass without rim, > 0
  double belt_fraction = 0.7;  ///< [-] share of the mass moving with the belt, in (0, 1)
  bool operator==(const Mass&) const = default;
};

struct Tread {
  double rubber_modulus = 0.0;     ///< [Pa] Young's modulus of the tread rubber
  double net_to_gross = 0.0;       ///< [-] rubber share of the footprint, in (0, 1]
  double rubber_loss_factor = 0.15;  ///< [-] loss factor tan(delta) of the tread rubber
  /// beta [-] in [0, 5]: the rubber column stiffens as it is squeezed,
  /// F_n = k_n delta (1 + beta delta / t) (t: cap base + groove depth); 0 (absent) = linear.
  /// FETire's tread couplings use the same law (beta = 1, the neo-Hookean small-strain limit);
  /// fetire-calc does not write it (docs/ftire-preprocessing.md, "Results").
  double compression_progression = 0.0;
  bool operator==(const Tread&) const = default;
};

/// Static friction coefficient as a function of contact pressure.
struct AdhesionTable {
  std::vector<double> contact_pressure;  ///< [Pa] strictly increasing, >= 0
  std::vector<double> mu;                ///< [-] > 0
  bool operator==(const AdhesionTable&) const = default;
};

/// Sliding friction coefficient as a function of sliding speed.
struct SlidingTable {
  std::vector<double> sliding_speed;  ///< [m/s] strictly increasing, >= 0
  std::vector<double> mu;             ///< [-] > 0
  bool operator==(const SlidingTable&) const = default;
};

struct Friction {
  /// [-] constant static friction coefficient, or a table over contact pressure.
  std::variant<double, AdhesionTable> adhesion = 1.0;
  SlidingTable sliding;
  bool operator==(const Friction&) const = default;
};

/// One measured eigenmode. Names: in_plane_rotation, in_plane_translation,
/// out_of_plane_translation, out_of_plane_rotation, in_plane_bending_N, out_of_plane_bending_N
/// (N >= 2, no leading zero); see is_valid_mode_name().
struct Mode {
  std::string name;
  double frequency = 0.0;      ///< [Hz] > 0
  double damping_ratio = 0.0;  ///< [-] share of critical damping, in [0, 1)
  bool operator==(const Mode&) const = default;
};

/// Eigenmodes measured at one inflation pressure, in file order.
struct ModalDataSet {
  double pressure = 0.0;  ///< [Pa] gauge
  std::vector<Mode> modes;
  bool operator==(const ModalDataSet&) const = default;
};

/// Vertical force over deflection: fz[i] at deflection[i].
struct ForceDeflection {
  std::vector<double> deflection;  ///< [m] strictly increasing, > 0
  std::vector<double> fz;          ///< [N] > 0, strictly increasing with deflection
  bool operator==(const ForceDeflection&) const = default;
};

enum class CleatProfile { kRect, kTrapezoid, kRound };
/// "rect", "trapezoid", "round" (as files write them).
const char* to_string(CleatProfile p);
/// The profile of one of those names, or nullopt.
std::optional<CleatProfile> parse_cleat_profile(std::string_view name);

/// A cleat (obstacle bar) pressed into the tire.
struct Cleat {
  double width = 0.0;   ///< [m] > 0
  double height = 0.0;  ///< [m] > 0
  CleatProfile profile = CleatProfile::kRect;
  double edge = 0.0;  ///< [m] chamfer or rounding size of the edges, >= 0
  bool operator==(const Cleat&) const = default;
};

/// Vertical force on a cleat (across or along the tread).
struct CleatCase {
  Cleat cleat;
  ForceDeflection curve;
  bool operator==(const CleatCase&) const = default;
};

/// Vertical force on a flat road at a camber angle.
struct CamberFlatCase {
  double camber = 0.0;  ///< [rad] inclination of the wheel plane, |camber| <= 30 deg
  ForceDeflection curve;
  bool operator==(const CamberFlatCase&) const = default;
};

/// Vertical force on a cleat at a camber angle.
struct CamberCleatCase {
  double camber = 0.0;  ///< [rad] inclination of the wheel plane, |camber| <= 30 deg
  Cleat cleat;
  ForceDeflection curve;
  bool operator==(const CamberCleatCase&) const = default;
};

/// Vertical force while rolling on a flat road at one speed.
struct RollingCase {
  double speed = 0.0;  ///< [m/s] > 0
  ForceDeflection curve;
  bool operator==(const RollingCase&) const = default;
};

struct Footprint {
  double length = 0.0;  ///< [m] footprint length at nominal load
  double width = 0.0;   ///< [m] footprint width at nominal load
  bool operator==(const Footprint&) const = default;
};

/// Static measurements at one inflation pressure; each case optional.
struct StaticDataSet {
  double pressure = 0.0;  ///< [Pa] gauge
  std::optional<ForceDeflection> flat;
  std::optional<CleatCase> cleat_transversal;   ///< cleat across the tread
  std::optional<CleatCase> cleat_longitudinal;  ///< cleat along the tread
  std::optional<CamberFlatCase> camber_flat;
  std::optional<CamberCleatCase> camber_cleat;
  std::vector<RollingCase> rolling;                 ///< in file order
  std::optional<double> lateral_stiffness;        ///< [N/m] at nominal load
  std::optional<double> longitudinal_stiffness;   ///< [N/m] at nominal load
  std::optional<double> torsional_stiffness;      ///< [N m/rad] at nominal load
  std::optional<Footprint> footprint;             ///< at nominal load
  bool operator==(const StaticDataSet&) const = default;
};

struct Operating {
  double nominal_pressure = 0.0;         ///< [Pa] gauge, in [0, 2e7)
  double nominal_load = 0.0;             ///< [N] > 0
  double ambient_temperature = 293.15;  ///< [K]
  bool operator==(const Operating&) const = default;
};

enum class ContactPlacement { kParallel, kRandom };

/// Model resolution settings; every field has a default.
struct Discretization {
  int belt_segments = 100;        ///< [-] belt elements around the circumference, 20..400
  int contact_lines = 10;         ///< [-] contact-element lines across the tread, 1..100
  double contact_spacing = 0.002;  ///< [m] circumferential spacing of contact elements
  ContactPlacement contact_placement = ContactPlacement::kParallel;
  long random_seed = 1;  ///< [-] seed for random placement, >= 0
  /// [rad] rim rotation above which a time step is split into substeps (default 1 deg)
  double max_rim_rotation_per_step = 0.017453292519943295;
  /// [-] 1..16: where the road is not planar under a contact element (a cleat edge), its
  /// normal force is spread over contact_subpoints x contact_subpoints points of its strip
  /// (TreadParameters::subpoints); 1 (the default when the key is absent) = one point each
  int contact_subpoints = 1;
  bool operator==(const Discretization&) const = default;
};

/// An input a tool read to write this file.
struct ProvenanceInput {
  std::string path;
  std::string sha256;  ///< 64 lower-case hex digits of the file's bytes
  bool operator==(const ProvenanceInput&) const = default;
};

/// Where the data came from. All parts optional; an empty Provenance is not written.
struct Provenance {
  std::optional<std::string> tool;     ///< e.g. "fetire-calc"
  std::optional<std::string> version;  ///< version of that tool
  std::optional<std::string> date;     ///< ISO 8601, "2024-05-01" or "2024-05-01T12:00:00Z"
  std::vector<ProvenanceInput> inputs;
  /// Key paths ("mass.belt_fraction") whose values are assumed rather than measured or computed.
  /// The loader adds the paths of physical values it filled with a default.
  std::vector<std::string> assumed;
  std::optional<std::string> notes;
  bool empty() const;
  bool operator==(const Provenance&) const = default;
};

/// The basic data: the first document of a tire data file.
struct TireData {
  Identification identification;
  Geometry geometry;
  Mass mass;
  Tread tread;
  Friction friction;
  std::vector<ModalDataSet> modal;       ///< per pressure, in file order (key `modal`)
  std::vector<StaticDataSet> static_data;  ///< per pressure, in file order (key `static`)
  Operating operating;
  Discretization discretization;
  Provenance provenance;
  bool operator==(const TireData&) const = default;
};

/// One named internal value; a scalar has one element.
struct InternalValue {
  std::string name;            ///< [a-z0-9_]+, unique within the list
  std::vector<double> values;  ///< SI; the meaning and unit are documented by the model
  bool operator==(const InternalValue&) const = default;
};

/// The preprocessed internal data: the second document of a tire data file.
struct PreprocessedData {
  std::string basic_data_sha256;      ///< tire_data_hash() of the basic data it was made from
  std::string preprocessing_version;  ///< version of the preprocessing that made it
  /// Set by hand: a tool must not overwrite it unless asked, even when it is stale.
  bool hand_parameterized = false;
  std::vector<InternalValue> internal;  ///< in file order
  bool operator==(const PreprocessedData&) const = default;
};

/// A loaded tire data file.
struct TireDataFile {
  TireData basic;
  std::optional<PreprocessedData> preprocessed;
  std::string basic_sha256;  ///< tire_data_hash() of the text as read
  /// True when there is preprocessed data, its hash equals basic_sha256 and its version equals
  /// `current_version`. Says nothing about hand_parameterized (a caller's policy).
  bool preprocessed_is_current(std::string_view current_version) const;
};

/// Byte offsets of the documents of a tire data file's text.
struct TireDataDocuments {
  std::size_t first_end = 0;  ///< end of the first document (start of the separator line)
  /// Start of the second document's separator line, or npos when there is none.
  std::size_t second_begin = std::string::npos;
  int separator_line = 0;  ///< 1-based line of the second document's `---`, 0 when none
};

/// Finds the first document's end in `text`: the first line that begins with `---` (followed by
/// the end of the line, a space or a tab) after any content or after a leading `---` start
/// marker. Throws InputError (labelled `label`) for a third document.
TireDataDocuments split_tire_data_documents(std::string_view text, const std::string& label);

/// The hash that ties preprocessed data to basic data: SHA-256 (lower-case hex) of the first
/// document's bytes, i.e. text[0, first_end); when there is no second document and the text does
/// not end with a line feed, one line feed is appended before hashing (so that adding a second
/// document never changes the hash). A leading `---` marker, comments and a trailing `...` are
/// part of the first document. Throws InputError for a third document.
std::string tire_data_hash(std::string_view text);

/// Loads and checks a tire data file. Throws InputError (file:line:col, key path, expected,
/// found) for anything that does not follow schema version 1.
TireDataFile load_tire_data_file(const std::string& path);
/// Same for a text; `label` stands for the file name in messages.
TireDataFile parse_tire_data(const std::string& text, const std::string& label);

/// The cross-field and range rules of the loader applied to programmatically built data
/// (InputError with the key path, file "<data>", no line). The size is checked as a designation.
void check_tire_data(const TireData& data);
/// Range rules for preprocessed data (hex hash, names, finite values).
void check_preprocessed(const PreprocessedData& data);

/// True for the mode names listed at Mode.
bool is_valid_mode_name(std::string_view name);

/// The basic data as the first YAML document: a header comment, one key per line, SI numbers in
/// shortest round-trip form with the unit in a trailing comment, tables as flow sequences.
std::string format_basic_data(const TireData& data);
/// The preprocessed data as the second YAML document, starting with the `---` line.
std::string format_preprocessed(const PreprocessedData& data);

/// Writes a tire data file atomically: format_basic_data(data), then, if given, the internal
/// data with its basic_data_sha256 set to the hash of the written first document. `inputs` are
/// files the output must not overwrite. Checks `data` first (check_tire_data).
void write_tire_data_file(const std::string& path, const TireData& data,
                          const std::optional<PreprocessedData>& internal_for_this_basic_data,
                          const std::vector<std::string>& inputs);

/// Replaces the second document of `original_file_text` (or adds one) by `data`, leaving every
/// byte of the first document as it was (a line feed is added if the text does not end with
/// one, which the hash definition already counts). `data.basic_data_sha256` is set to
/// tire_data_hash(original_file_text), so the result's internal data is current.
std::string append_preprocessed(const std::string& original_file_text, PreprocessedData data);

}  // namespace ftire
