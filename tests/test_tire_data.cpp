// The tire data file (docs/data-file.md): exact round trips, unit conversion, defaults, the
// basic-data hash and its invalidation of preprocessed data, and one bad file per rule with the
// reported line, key path and wording.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "ftire/atomic_file.h"
#include "ftire/error.h"
#include "ftire/sha256.h"
#include "ftire/tire_data.h"

namespace ftire {
namespace {

const std::string kSource = FTIRE_SOURCE_DIR;
const std::string kFull = kSource + "/tests/data/tire/full.yaml";
const std::string kMinimal = kSource + "/tests/data/tire/minimal.yaml";
const std::string kDesign = kSource + "/designs/205_55R16/ftire.yaml";

constexpr double kDeg = std::numbers::pi / 180.0;

// a fresh folder per test, removed afterwards
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("ftire_tire_data_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "fixture text not found: " << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

PreprocessedData sample_internal() {
  PreprocessedData d;
  d.basic_data_sha256 = std::string(64, '0');
  d.preprocessing_version = "1";
  d.internal = {{"radial_stiffness", {1.2e6}}, {"segment_mass", {0.06, 0.07}}};
  return d;
}

// --- loading and units ---------------------------------------------------------------------

TEST(TireData, FullFixtureConvertsUnitStrings) {
  const TireDataFile f = load_tire_data_file(kFull);
  const TireData& t = f.basic;
  EXPECT_EQ(t.identification.size, "205/55 R16 91V");
  EXPECT_EQ(t.identification.name, "Fixture tire: all keys");
  EXPECT_DOUBLE_EQ(t.geometry.section_width, 0.205);             // "205 mm"
  EXPECT_DOUBLE_EQ(t.geometry.overall_diameter, 0.632);          // "632 mm"
  EXPECT_DOUBLE_EQ(t.geometry.rim_diameter, 16 * 0.0254);        // "16 in"
  EXPECT_DOUBLE_EQ(t.geometry.rim_width, 6.5 * 0.0254);          // "6.5 in"
  ASSERT_TRUE(std::holds_alternative<TreadDepthProfile>(t.geometry.tread_depth));
  EXPECT_DOUBLE_EQ(std::get<TreadDepthProfile>(t.geometry.tread_depth).depth[0], 0.006);
  EXPECT_DOUBLE_EQ(t.tread.rubber_modulus, 6e6);                 // "6 MPa"
  EXPECT_DOUBLE_EQ(t.tread.net_to_gross, 0.7);                   // "70 %"
  ASSERT_TRUE(std::holds_alternative<AdhesionTable>(t.friction.adhesion));
  EXPECT_DOUBLE_EQ(std::get<AdhesionTable>(t.friction.adhesion).contact_pressure[1], 2e5);
  EXPECT_DOUBLE_EQ(t.friction.sliding.sliding_speed[3], 10.0 / 3.6);  // "10 km/h"

  ASSERT_EQ(t.modal.size(), 2u);
  EXPECT_DOUBLE_EQ(t.modal[0].pressure, 2.5e5);                  // "2.5 bar"
  EXPECT_DOUBLE_EQ(t.modal[1].pressure, 2e5);                    // "200 kPa"
  ASSERT_EQ(t.modal[0].modes.size(), 6u);
  // modes in file order
  EXPECT_EQ(t.modal[0].modes[0].name, "in_plane_rotation");
  EXPECT_EQ(t.modal[0].modes[5].name, "out_of_plane_bending_2");
  EXPECT_DOUBLE_EQ(t.modal[0].modes[1].frequency, 80.0);         // "80 Hz"
  EXPECT_DOUBLE_EQ(t.modal[0].modes[1].damping_ratio, 0.06);     // "6 %"

  ASSERT_EQ(t.static_data.size(), 2u);
  const StaticDataSet& s = t.static_data[0];
  ASSERT_TRUE(s.flat);
  EXPECT_DOUBLE_EQ(s.flat->deflection[0], 0.005);                // "5 mm"
  ASSERT_TRUE(s.camber_flat);
  EXPECT_DOUBLE_EQ(s.camber_flat->camber, 6 * kDeg);             // "6 deg"
  ASSERT_TRUE(s.camber_cleat);
  EXPECT_DOUBLE_EQ(s.camber_cleat->camber, -3 * kDeg);
  EXPECT_EQ(s.camber_cleat->cleat.profile, CleatProfile::kRound);
  ASSERT_TRUE(s.cleat_longitudinal);
  EXPECT_EQ(s.cleat_longitudinal->cleat.edge, 0.0);              // default edge
  ASSERT_EQ(s.rolling.size(), 2u);
  EXPECT_DOUBLE_EQ(s.rolling[1].speed, 100.0 / 3.6);             // "100 km/h"
  EXPECT_DOUBLE_EQ(*s.longitudinal_stiffness, 220e3);            // "220 N/mm"
  EXPECT_DOUBLE_EQ(*s.torsional_stiffness, 60.0 * 180.0 / std::numbers::pi);  // "60 N m/deg"
  EXPECT_DOUBLE_EQ(s.footprint->width, 0.15);

  EXPECT_DOUBLE_EQ(t.operating.nominal_load, 4500.0);            // "4.5 kN"
  EXPECT_DOUBLE_EQ(t.operating.ambient_temperature, 298.15);     // "25 degC"
  EXPECT_EQ(t.discretization.contact_placement, ContactPlacement::kRandom);
  EXPECT_DOUBLE_EQ(t.discretization.max_rim_rotation_per_step, 0.5 * kDeg);
  EXPECT_EQ(t.provenance.date, "2024-05-01T12:00:00Z");
  EXPECT_EQ(t.provenance.notes, "Fixture for the loader tests.\nTwo lines of notes.\n");
  // every key given: nothing is added to the assumed list
  EXPECT_EQ(t.provenance.assumed,
            (std::vector<std::string>{"mass.belt_fraction", "tread.rubber_loss_factor"}));

  ASSERT_TRUE(f.preprocessed);
  ASSERT_EQ(f.preprocessed->internal.size(), 3u);
  EXPECT_EQ(f.preprocessed->internal[1].values, (std::vector<double>{0.061, 0.062, 0.063}));
  EXPECT_EQ(f.preprocessed->internal[2].values, std::vector<double>{8.5e5});  // [8.5e5] is length 1
  // the fixture's hash was computed from its first document
  EXPECT_TRUE(f.preprocessed_is_current("1"));
}

TEST(TireData, MinimalFixtureGetsDefaults) {
  const TireData t = load_tire_data_file(kMinimal).basic;
  // from the size 205/55 R16: S_N = 0.205 m, D = 16 * 0.0254 + 2 * 0.55 * 0.205 m
  EXPECT_DOUBLE_EQ(t.geometry.section_width, 0.205);
  EXPECT_NEAR(t.geometry.overall_diameter, 0.4064 + 2 * 0.55 * 0.205, 1e-12);
  EXPECT_EQ(t.mass.belt_fraction, 0.7);
  EXPECT_EQ(t.tread.rubber_loss_factor, 0.15);
  EXPECT_EQ(t.operating.ambient_temperature, 293.15);
  EXPECT_EQ(t.discretization, Discretization{});
  EXPECT_EQ(t.discretization.belt_segments, 100);
  EXPECT_EQ(t.discretization.contact_lines, 10);
  EXPECT_EQ(t.discretization.contact_spacing, 0.002);
  EXPECT_EQ(t.discretization.contact_placement, ContactPlacement::kParallel);
  EXPECT_EQ(t.discretization.random_seed, 1);
  EXPECT_DOUBLE_EQ(t.discretization.max_rim_rotation_per_step, kDeg);
  EXPECT_TRUE(t.modal.empty());
  EXPECT_TRUE(t.static_data.empty());
  EXPECT_FALSE(t.geometry.belt_profile);
  EXPECT_FALSE(t.identification.name);
  // defaulted physical values are marked as assumed, in reading order
  EXPECT_EQ(t.provenance.assumed,
            (std::vector<std::string>{"geometry.overall_diameter", "geometry.section_width",
                                      "mass.belt_fraction", "tread.rubber_loss_factor"}));
  // and the defaults survive a round trip unchanged
  EXPECT_EQ(parse_tire_data(format_basic_data(t), "<round trip>").basic, t);
}

TEST(TireData, DesignFileLoads) {
  const TireDataFile f = load_tire_data_file(kDesign);
  const TireData& t = f.basic;
  EXPECT_EQ(t.identification.size, "205/55 R16 91V");
  EXPECT_GE(t.mass.total, 8.0);
  EXPECT_LE(t.mass.total, 9.5);
  EXPECT_NEAR(t.geometry.rolling_circumference, 1.93, 0.01);
  ASSERT_EQ(t.modal.size(), 2u);
  ASSERT_EQ(t.static_data.size(), 2u);
  for (const StaticDataSet& s : t.static_data) {
    ASSERT_TRUE(s.flat);
    EXPECT_EQ(s.flat->deflection.size(), 5u);
    EXPECT_TRUE(s.cleat_transversal && s.cleat_longitudinal && s.camber_flat);
    EXPECT_EQ(s.rolling.size(), 2u);
  }
  // vertical stiffness at 2.5 bar within the published 200-250 N/mm (secant at 10 mm)
  const ForceDeflection& flat = *t.static_data[0].flat;
  EXPECT_GT(flat.fz[1] / flat.deflection[1], 200e3);
  EXPECT_LT(flat.fz[1] / flat.deflection[1], 250e3);
  // hand-set internal data for FTire until preprocessing exists, hashed on this basic data
  ASSERT_TRUE(f.preprocessed);
  EXPECT_TRUE(f.preprocessed->hand_parameterized);
  EXPECT_EQ(f.preprocessed->basic_data_sha256, f.basic_sha256);
}

// --- round trips -----------------------------------------------------------------------------

TEST(TireData, RoundTripIsExact) {
  const TireData a = load_tire_data_file(kFull).basic;
  const std::string text = format_basic_data(a);
  const TireData b = parse_tire_data(text, "<formatted>").basic;
  EXPECT_EQ(a, b);
  EXPECT_EQ(format_basic_data(b), text);  // byte for byte
  // the minimal and design files as well
  for (const std::string& path : {kMinimal, kDesign}) {
    const TireData x = load_tire_data_file(path).basic;
    const std::string tx = format_basic_data(x);
    EXPECT_EQ(parse_tire_data(tx, path).basic, x) << path;
    EXPECT_EQ(format_basic_data(parse_tire_data(tx, path).basic), tx) << path;
  }
}

TEST(TireData, WriterUsesSiNumbersWithUnitComments) {
  const std::string text = format_basic_data(load_tire_data_file(kFull).basic);
  EXPECT_EQ(text.rfind("# FTire tire data file", 0), 0u);
  EXPECT_NE(text.find("  total: 8.6  # kg\n"), std::string::npos);
  EXPECT_NE(text.find("  nominal_pressure: 250000.0  # Pa\n"), std::string::npos);
  EXPECT_NE(text.find("      fz: [1100.0, 2230.0, 3390.0, 4580.0, 5800.0]  # N\n"),
            std::string::npos);
  EXPECT_NE(text.find("  size: \"205/55 R16 91V\"\n"), std::string::npos);
  EXPECT_NE(text.find("  notes: \"Fixture for the loader tests.\\nTwo lines of notes.\\n\"\n"),
            std::string::npos);
  EXPECT_EQ(split_tire_data_documents(text, "t").second_begin, std::string::npos);
}

TEST(TireData, WriteFileTiesInternalDataToWrittenBasicData) {
  TempDir dir;
  const TireData t = load_tire_data_file(kFull).basic;
  const std::string out = dir.file("out.yaml");
  write_tire_data_file(out, t, sample_internal(), {kFull});
  const TireDataFile f = load_tire_data_file(out);
  EXPECT_EQ(f.basic, t);
  ASSERT_TRUE(f.preprocessed);
  EXPECT_EQ(f.preprocessed->basic_data_sha256, sha256_hex(format_basic_data(t)));
  EXPECT_TRUE(f.preprocessed_is_current("1"));
  PreprocessedData expect = sample_internal();
  expect.basic_data_sha256 = f.basic_sha256;
  EXPECT_EQ(*f.preprocessed, expect);

  // without internal data there is one document
  write_tire_data_file(out, t, std::nullopt, {});
  EXPECT_FALSE(load_tire_data_file(out).preprocessed);
  // an input is never overwritten
  EXPECT_THROW(write_tire_data_file(kFull, t, std::nullopt, {kFull}), InputError);
}

// --- the hash --------------------------------------------------------------------------------

TEST(TireDataHash, IsTheSha256OfTheFirstDocumentBytes) {
  const std::string text = read_text_file(kFull);
  const auto sep = text.find("\n---\n") + 1;
  const TireDataFile f = parse_tire_data(text, "full");
  EXPECT_EQ(f.basic_sha256, sha256_hex(text.substr(0, sep)));
  const TireDataDocuments d = split_tire_data_documents(text, "full");
  EXPECT_EQ(d.first_end, sep);
  EXPECT_EQ(d.second_begin, sep);
  // the trailing `...` belongs to the first document
  EXPECT_EQ(text.substr(sep - 4, 4), "...\n");
}

TEST(TireDataHash, OneCharacterInTheFirstDocumentChangesItAndInvalidates) {
  const std::string text = read_text_file(kFull);
  const TireDataFile f = parse_tire_data(text, "full");
  ASSERT_TRUE(f.preprocessed_is_current("1"));
  // a changed value, and a changed comment (bytes, not meaning, are hashed)
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"total: 8.6 kg", "total: 8.7 kg"}, {"# Test fixture", "# Test fixturE"}}) {
    const TireDataFile g = parse_tire_data(replace_once(text, from, to), "changed");
    EXPECT_NE(g.basic_sha256, f.basic_sha256) << to;
    EXPECT_FALSE(g.preprocessed_is_current("1")) << to;
  }
}

TEST(TireDataHash, SecondDocumentDoesNotChangeIt) {
  const std::string text = read_text_file(kFull);
  const TireDataFile f = parse_tire_data(text, "full");
  const TireDataFile g =
      parse_tire_data(replace_once(text, "radial_stiffness: 1.2e6", "radial_stiffness: 1.3e6"), "x");
  EXPECT_EQ(g.basic_sha256, f.basic_sha256);
  EXPECT_TRUE(g.preprocessed_is_current("1"));
  EXPECT_EQ(g.preprocessed->internal[0].values[0], 1.3e6);
  // removing the second document keeps it too
  const auto sep = text.find("\n---\n") + 1;
  EXPECT_EQ(parse_tire_data(text.substr(0, sep), "x").basic_sha256, f.basic_sha256);
}

TEST(TireDataHash, PreprocessingVersionMismatchInvalidates) {
  const TireDataFile f = load_tire_data_file(kFull);
  EXPECT_TRUE(f.preprocessed_is_current("1"));
  EXPECT_FALSE(f.preprocessed_is_current("2"));
  EXPECT_FALSE(load_tire_data_file(kMinimal).preprocessed_is_current("1"));  // none at all
}

TEST(TireDataHash, LeadingMarkerAndMissingFinalLineFeed) {
  const std::string body = read_text_file(kMinimal);
  // a leading comment and `---` start marker are part of the first document, not a separator
  const std::string marked = "# c\n---\n" + body;
  const TireDataDocuments d = split_tire_data_documents(marked, "m");
  EXPECT_EQ(d.second_begin, std::string::npos);
  EXPECT_EQ(parse_tire_data(marked, "m").basic_sha256, sha256_hex(marked));
  // without its final line feed a file hashes as with it: appending keeps the hash
  ASSERT_EQ(body.back(), '\n');
  const std::string cut = body.substr(0, body.size() - 1);
  EXPECT_EQ(tire_data_hash(cut), sha256_hex(body));
  const std::string appended = append_preprocessed(cut, sample_internal());
  EXPECT_EQ(appended.substr(0, body.size()), body);
  EXPECT_TRUE(parse_tire_data(appended, "a").preprocessed_is_current("1"));
}

TEST(TireDataHash, AppendPreprocessedKeepsTheFirstDocument) {
  const std::string minimal = read_text_file(kMinimal);
  const std::string once = append_preprocessed(minimal, sample_internal());
  EXPECT_EQ(once.substr(0, minimal.size()), minimal);
  const TireDataFile f = parse_tire_data(once, "once");
  EXPECT_EQ(f.basic_sha256, sha256_hex(minimal));
  EXPECT_TRUE(f.preprocessed_is_current("1"));
  ASSERT_TRUE(f.preprocessed);
  EXPECT_EQ(f.preprocessed->internal, sample_internal().internal);

  // replacing an existing second document: still one second document, first one unchanged
  PreprocessedData other = sample_internal();
  other.preprocessing_version = "2";
  other.hand_parameterized = true;
  other.internal = {};
  const std::string twice = append_preprocessed(once, other);
  EXPECT_EQ(twice.substr(0, minimal.size()), minimal);
  const TireDataFile g = parse_tire_data(twice, "twice");
  EXPECT_EQ(g.basic_sha256, f.basic_sha256);
  EXPECT_TRUE(g.preprocessed->hand_parameterized);
  EXPECT_TRUE(g.preprocessed_is_current("2"));

  // the full fixture, whose first document ends with `...`
  const std::string full = read_text_file(kFull);
  const auto sep = full.find("\n---\n") + 1;
  const std::string replaced = append_preprocessed(full, other);
  EXPECT_EQ(replaced.substr(0, sep), full.substr(0, sep));
  EXPECT_EQ(parse_tire_data(replaced, "r").basic_sha256, load_tire_data_file(kFull).basic_sha256);
}

// --- programmatic data -----------------------------------------------------------------------

TEST(TireData, CheckTireDataAppliesTheLoaderRules) {
  TireData t = load_tire_data_file(kDesign).basic;
  EXPECT_NO_THROW(check_tire_data(t));

  t.mass.total = -1.0;
  try {
    check_tire_data(t);
    FAIL() << "negative mass accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "<data>");
    EXPECT_EQ(e.key_path(), "mass.total");
    EXPECT_EQ(e.expected(), "a mass > 0 kg");
    EXPECT_EQ(e.found(), "-1.0 kg");
  }
  t = load_tire_data_file(kDesign).basic;
  t.geometry.tread_width = 0.3;
  try {
    check_tire_data(t);
    FAIL() << "tread wider than section accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key_path(), "geometry.tread_width");
    EXPECT_NE(e.expected().find("narrower than the section width"), std::string::npos);
  }
  t = load_tire_data_file(kDesign).basic;
  t.modal[0].modes.push_back({"in_plane_rotation", 41.0, 0.05});
  EXPECT_THROW(check_tire_data(t), InputError);  // a mode twice
  t = load_tire_data_file(kDesign).basic;
  t.static_data[0].flat->fz[2] = 1.0;  // decreasing
  EXPECT_THROW(check_tire_data(t), InputError);
  // the writer refuses what the loader would refuse
  TempDir dir;
  EXPECT_THROW(write_tire_data_file(dir.file("bad.yaml"), t, std::nullopt, {}), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.yaml")));
}

TEST(TireData, ModeNames) {
  for (const char* ok : {"in_plane_rotation", "in_plane_translation", "out_of_plane_translation",
                         "out_of_plane_rotation", "in_plane_bending_2", "out_of_plane_bending_12"})
    EXPECT_TRUE(is_valid_mode_name(ok)) << ok;
  for (const char* bad : {"in_plane_bending_1", "in_plane_bending_0", "in_plane_bending_02",
                          "in_plane_bending_", "in_plane_bending_x", "radial", "In_plane_rotation"})
    EXPECT_FALSE(is_valid_mode_name(bad)) << bad;
}

// --- bad files -------------------------------------------------------------------------------

// line numbers of this text are used by the cases below
const std::string kBase =
    "schema_version: 1\n"                             //  1
    "identification:\n"                               //  2
    "  size: 205/55 R16 91V\n"                        //  3
    "geometry:\n"                                     //  4
    "  rolling_circumference: 1.93\n"                 //  5
    "  rim_diameter: 0.4064\n"                        //  6
    "  rim_width: 0.1651\n"                           //  7
    "  tread_width: 0.16\n"                           //  8
    "  tread_depth: 0.008\n"                          //  9
    "  cap_base_height: 0.003\n"                      // 10
    "mass:\n"                                         // 11
    "  total: 8.6\n"                                  // 12
    "tread:\n"                                        // 13
    "  rubber_modulus: 6.0e6\n"                       // 14
    "  net_to_gross: 0.7\n"                           // 15
    "friction:\n"                                     // 16
    "  adhesion: 1.1\n"                               // 17
    "  sliding:\n"                                    // 18
    "    sliding_speed: [0.0, 1.0, 10.0]\n"           // 19
    "    mu: [1.1, 1.0, 0.8]\n"                       // 20
    "operating:\n"                                    // 21
    "  nominal_pressure: 2.5 bar\n"                   // 22
    "  nominal_load: 4500\n";                         // 23

// appended blocks start at line 24
const std::string kModal =
    "modal:\n"                                        // 24
    "  - pressure: 2.5 bar\n"                         // 25
    "    modes:\n"                                    // 26
    "      in_plane_rotation:\n"                      // 27
    "        frequency: 40\n"                         // 28
    "        damping_ratio: 0.05\n";                  // 29
const std::string kStatic =
    "static:\n"                                       // 24
    "  - pressure: 2.5 bar\n"                         // 25
    "    flat:\n"                                     // 26
    "      deflection: [0.01, 0.02, 0.03]\n"          // 27
    "      fz: [2000, 4100, 6300]\n";                 // 28
const std::string kInternal =
    "---\n"                                           // 24
    "preprocessed:\n"                                 // 25
    "  basic_data_sha256: "
    "0000000000000000000000000000000000000000000000000000000000000000\n"  // 26
    "  preprocessing_version: \"1\"\n"                // 27
    "  internal:\n"                                   // 28
    "    radial_stiffness: 1.2e6\n";                  // 29

struct BadFile {
  std::string name;
  std::string text;
  int line;
  std::string key_path;
  std::string expected;  // a part of InputError::expected()
  std::string found;     // a part of InputError::found()
};

void PrintTo(const BadFile& b, std::ostream* os) { *os << b.name; }

std::string edit(const std::string& from, const std::string& to) { return replace_once(kBase, from, to); }

std::vector<BadFile> bad_files() {
  return {
      {"missing_required_key", edit("  rim_width: 0.1651\n", ""), 5, "geometry.rim_width",
       "the required key 'rim_width'", "no such key"},
      {"misspelt_key", edit("rim_width:", "rim_widht:"), 7, "geometry.rim_widht",
       "did you mean 'rim_width'?", "the unknown key 'rim_widht'"},
      {"misspelt_section", kBase + "discretisation:\n  belt_segments: 50\n", 24, "discretisation",
       "did you mean 'discretization'?", "unknown key"},
      {"wrong_unit_dimension", edit("2.5 bar", "2.5 kg"), 22, "operating.nominal_pressure",
       "a pressure", "unit 'kg' of mass where a pressure is wanted"},
      {"unknown_unit", edit("2.5 bar", "2.5 bars"), 22, "operating.nominal_pressure", "a pressure",
       "unknown unit 'bars'"},
      {"negative_mass", edit("total: 8.6", "total: -8.6"), 12, "mass.total", "a mass > 0 kg",
       "'-8.6'"},
      {"nan_value", edit("total: 8.6", "total: nan"), 12, "mass.total", "a finite mass", "'nan'"},
      {"yaml_nan_value", edit("total: 8.6", "total: .nan"), 12, "mass.total", "a finite mass",
       "'.nan'"},
      {"map_where_number_wanted", edit("total: 8.6", "total: {value: 8.6}"), 12, "mass.total",
       "a mass (in kg or with a unit)", "a map"},
      {"duplicate_key", edit("  total: 8.6\n", "  total: 8.6\n  total: 9.0\n"), 13, "mass.total",
       "each key once", "a duplicate key 'total'"},
      {"zero_frequency", kBase + replace_once(kModal, "frequency: 40", "frequency: 0"), 28,
       "modal[0].modes.in_plane_rotation.frequency", "a frequency > 0 Hz", "'0'"},
      {"damping_ratio_one", kBase + replace_once(kModal, "0.05", "1.0"), 29,
       "modal[0].modes.in_plane_rotation.damping_ratio", "a number in [0, 1)", "'1.0'"},
      {"bad_mode_name", kBase + replace_once(kModal, "in_plane_rotation", "in_plane_bending_1"),
       27, "modal[0].modes.in_plane_bending_1", "a mode name", "'in_plane_bending_1'"},
      {"duplicate_mode", kBase + kModal + "      in_plane_rotation: {frequency: 41, damping_ratio: 0.05}\n",
       30, "modal[0].modes.in_plane_rotation", "each key once", "duplicate key"},
      {"deflections_not_increasing", kBase + replace_once(kStatic, "0.02, 0.03", "0.02, 0.02"),
       27, "static[0].flat.deflection[2]", "values strictly increasing (> 0.02 m", "'0.02'"},
      {"forces_decreasing", kBase + replace_once(kStatic, "4100, 6300", "4100, 3900"), 28,
       "static[0].flat.fz[2]", "forces increasing with deflection", "'3900'"},
      {"negative_deflection", kBase + replace_once(kStatic, "[0.01,", "[-0.01,"), 27,
       "static[0].flat.deflection[0]", "a length in (0, 0.11", "'-0.01'"},
      {"table_lengths_differ", edit("mu: [1.1, 1.0, 0.8]", "mu: [1.1, 1.0]"), 20,
       "friction.sliding.mu", "as many values as sliding_speed (3)", "2 values"},
      {"speeds_not_increasing", edit("[0.0, 1.0, 10.0]", "[0.0, 10.0, 1.0]"), 19,
       "friction.sliding.sliding_speed[2]", "strictly increasing", "'1.0'"},
      {"unknown_schema_version", edit("schema_version: 1", "schema_version: 2"), 1,
       "schema_version", "schema version 1", "'2'"},
      {"tread_wider_than_section", edit("tread_width: 0.16", "tread_width: 250 mm"), 8,
       "geometry.tread_width", "narrower than the section width", "'250 mm'"},
      {"rim_not_smaller_than_tire", edit("rim_diameter: 0.4064", "rim_diameter: 0.7"), 6,
       "geometry.rim_diameter", "below the overall diameter", "'0.7'"},
      {"compression_progression_too_large",
       edit("  net_to_gross: 0.7\n", "  net_to_gross: 0.7\n  compression_progression: 7\n"), 16,
       "tread.compression_progression", "a number in [0, 5]", "'7'"},
      {"net_to_gross_zero", edit("net_to_gross: 0.7", "net_to_gross: 0"), 15, "tread.net_to_gross",
       "a number in (0, 1]", "'0'"},
      {"pressure_too_high", edit("2.5 bar", "250 bar"), 22, "operating.nominal_pressure",
       "a pressure in [0, 2e+07) Pa", "'250 bar'"},
      {"bad_size", edit("205/55 R16 91V", "205/55 X16 91V"), 3, "identification.size",
       "at position 8", "X"},
      {"belt_segments_out_of_range", kBase + "discretization:\n  belt_segments: 500\n", 25,
       "discretization.belt_segments", "an integer in [20, 400]", "'500'"},
      {"contact_subpoints_out_of_range", kBase + "discretization:\n  contact_subpoints: 20\n", 25,
       "discretization.contact_subpoints", "an integer in [1, 16]", "'20'"},
      {"placement_not_a_choice", kBase + "discretization:\n  contact_placement: randm\n", 25,
       "discretization.contact_placement", "one of parallel, random", "'randm'"},
      {"camber_too_large",
       kBase + replace_once(kStatic, "    flat:\n",
                            "    camber_flat:\n      camber: 45 deg\n"),
       27, "static[0].camber_flat.camber", "an angle in [-0.5236, 0.5236] rad", "'45 deg'"},
      {"malformed_tab", edit("mass:\n  total", "mass:\n\ttotal"), 12, "", "well-formed YAML",
       "a tab in the indentation"},
      {"malformed_unclosed_bracket", edit("[0.0, 1.0, 10.0]", "[0.0, 1.0, 10.0"), 20, "",
       "well-formed YAML", "end of sequence flow not found"},
      {"three_documents", kBase + kInternal + "---\nmore: 1\n", 30, "", "at most two YAML documents",
       "a third document"},
      {"empty_second_document", kBase + "---\n", 24, "", "the preprocessed data after '---'",
       "an empty document"},
      {"bad_internal_hash", kBase + replace_once(kInternal, "0000000000", "000000000G"), 26,
       "preprocessed.basic_data_sha256", "64 lower-case hexadecimal digits", "000000000G"},
      {"internal_not_a_number", kBase + replace_once(kInternal, "1.2e6", "stiff"), 29,
       "preprocessed.internal.radial_stiffness", "a plain number", "'stiff'"},
      {"bad_date", kBase + "provenance:\n  date: 01.05.2024\n", 25, "provenance.date",
       "an ISO 8601 date", "'01.05.2024'"},
      {"empty_file", "", 1, "", "the basic data", "an empty file"},
      {"not_a_map", "- 1\n- 2\n", 1, "", "the basic data: a map", "a sequence"},
  };
}

class TireDataBadFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(TireDataBadFile, ReportsLineKeyPathAndWording) {
  const BadFile& b = GetParam();
  try {
    parse_tire_data(b.text, "bad.yaml");
    FAIL() << b.name << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "bad.yaml");
    EXPECT_EQ(e.where().line, b.line) << e.what();
    EXPECT_GT(e.where().column, 0) << e.what();
    EXPECT_EQ(e.key_path(), b.key_path) << e.what();
    EXPECT_NE(e.expected().find(b.expected), std::string::npos) << e.what();
    EXPECT_NE(e.found().find(b.found), std::string::npos) << e.what();
    // the message says all of it, starting with file:line:col
    EXPECT_EQ(std::string(e.what()).rfind("bad.yaml:" + std::to_string(b.line) + ":", 0), 0u)
        << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Rules, TireDataBadFile, ::testing::ValuesIn(bad_files()),
                         [](const ::testing::TestParamInfo<BadFile>& info) { return info.param.name; });

TEST(TireData, TheTreadColumnsProgressionIsOptionalAndWrittenWhereUsed) {
  // absent: 0 (the linear column), not listed as defaulted, and not written, so that a file
  // without it keeps its bytes and its hash through a read and a write
  const TireData linear = parse_tire_data(kBase, "base").basic;
  EXPECT_EQ(linear.tread.compression_progression, 0.0);
  EXPECT_EQ(format_basic_data(linear).find("compression_progression"), std::string::npos);
  const TireData p = parse_tire_data(
      replace_once(kBase, "  net_to_gross: 0.7\n", "  net_to_gross: 0.7\n  compression_progression: 1.2\n"),
      "progressive").basic;
  EXPECT_EQ(p.tread.compression_progression, 1.2);
  const std::string text = format_basic_data(p);
  EXPECT_NE(text.find("  compression_progression: 1.2  # -\n"), std::string::npos);
  EXPECT_EQ(parse_tire_data(text, "written").basic, p);
}

TEST(TireData, ContactSubpointsAreOptionalAndWrittenWhereUsed) {
  // absent: 1 (one point per contact element) and not written, so that a file without the key
  // keeps its bytes and hash; set, it is written and read back
  const TireData one = parse_tire_data(kBase, "base").basic;
  EXPECT_EQ(one.discretization.contact_subpoints, 1);
  EXPECT_EQ(format_basic_data(one).find("contact_subpoints"), std::string::npos);
  const TireData eight =
      parse_tire_data(kBase + "discretization:\n  contact_subpoints: 8\n", "eight").basic;
  EXPECT_EQ(eight.discretization.contact_subpoints, 8);
  const std::string text = format_basic_data(eight);
  EXPECT_NE(text.find("  contact_subpoints: 8\n"), std::string::npos);
  EXPECT_EQ(parse_tire_data(text, "written").basic, eight);
}

TEST(TireDataBadFile, BaseTextIsValid) {
  // the cases above differ from a valid file by exactly their one fault
  EXPECT_NO_THROW(parse_tire_data(kBase, "base"));
  EXPECT_NO_THROW(parse_tire_data(kBase + kModal, "base"));
  EXPECT_NO_THROW(parse_tire_data(kBase + kStatic, "base"));
  EXPECT_NO_THROW(parse_tire_data(kBase + kInternal, "base"));
}

}  // namespace
}  // namespace ftire
