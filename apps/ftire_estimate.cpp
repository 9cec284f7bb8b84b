// ftire-estimate: FTire/estimate. From a well-validated base data file, estimate the data of
// other sizes of the same tire family by customizable scaling formulae (docs/estimate.md).
// Parse, call the library, write the files; no physics here.
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "app.h"
#include "ftire/atomic_file.h"
#include "ftire/estimate.h"
#include "ftire/sha256.h"
#include "ftire/units.h"

namespace {

constexpr const char* kDescription =
    "ftire-estimate: estimate the FTire data of other sizes of a tire family from one validated\n"
    "base data file, by scaling formulae (muparser expressions) that you can inspect and edit.\n"
    "For every basic-data item that changes with size (mass, geometry, tread, modal frequencies\n"
    "and damping, static force-deflection data, stiffnesses, footprint) the target's value is a\n"
    "formula in the base value and the influence ratios target/base (section width, diameter,\n"
    "section height, mass, rated load and speed, pressure, radial stiffness). SI units.\n"
    "\n"
    "Writes one data file per target into the folder OUT, named after the size\n"
    "(\"225/45 R17 94W\" -> OUT/225_45_R17_94W.yaml), without preprocessed data, with provenance\n"
    "(base and formula file sha256, target, estimated items under 'assumed'); a report of every\n"
    "formula applied (--report) and the same as JSON (--json). All or nothing: every target is\n"
    "estimated and checked before any file is written; any failure writes nothing and exits 1.\n"
    "Progress and warnings (extrapolation risks) go to stderr.";

constexpr const char* kSampleRuns =
    "Sample runs:\n"
    "  ftire-estimate designs/205_55R16/ftire.yaml --size \"225/45 R17 94W\" \\\n"
    "      --size \"195/65 R15 91H\" -o out/family --report out/family/report.txt\n"
    "  ftire-estimate designs/205_55R16/ftire.yaml --family family.yaml --pressure \"2.7 bar\" \\\n"
    "      --json out/family.json -o out/family\n"
    "  ftire-estimate formulas > my-formulas.yaml     # the built-in formulas, to edit\n"
    "  ftire-estimate designs/205_55R16/ftire.yaml --size \"215/55 R17 98W XL\" \\\n"
    "      --formulas my-formulas.yaml -o out/xl\n"
    "\n"
    "A family file (YAML) lists targets with optional known values and pinned items:\n"
    "  targets:\n"
    "    - size: 225/45 R17 94W\n"
    "      mass: 9.4 kg\n"
    "      radial_stiffness: 250 N/mm\n"
    "      pin: {\"modal[0].modes.in_plane_rotation.frequency\": 41 Hz}\n"
    "    - {size: 195/65 R15 91H, nominal_pressure: 2.3 bar}\n"
    "or CSV with a header row: size,mass [kg],nominal_pressure [bar]\n"
    "Exit codes: 0 success, 1 invalid input (nothing written), 2 usage error.";

using ftire::app::today_utc;

// folders for the outputs; a path that cannot be a folder is invalid input
void make_parent_folder(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec)
    throw ftire::InputError(ftire::SourceLocation{path, 0, 0}, "", "a writable folder",
                            parent.string() + ": " + ec.message());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "ftire-estimate"};
  app.footer(kSampleRuns);
  ftire::app::CommonOptions common;
  ftire::app::add_common_options(app, common);

  std::string base_path, family_path, formulas_path, pressure_text, out_dir, report_path, json_path;
  std::vector<std::string> sizes;
  app.add_option("BASE", base_path, "Base tire data file (well validated), e.g. designs/205_55R16/ftire.yaml");
  auto* size_opt = app.add_option("--size", sizes, "Target size designation, e.g. \"225/45 R17 94W\" (repeatable)")
                       ->allow_extra_args(false);  // one designation per --size: BASE may follow
  auto* family_opt = app.add_option("--family", family_path,
                                    "Family file of targets: YAML (.yaml) or CSV (.csv), see below");
  size_opt->excludes(family_opt);
  app.add_option("--formulas", formulas_path,
                 "Formula file (YAML); default: the built-in one ('ftire-estimate formulas')");
  app.add_option("--pressure", pressure_text,
                 "Nominal pressure of every target that does not give one, e.g. \"2.7 bar\" "
                 "(default: the formula file's, built-in: the base's)");
  app.add_option("-o,--output", out_dir, "Output folder: one data file per target (created if missing)");
  app.add_option("--report", report_path, "Write the text report of every formula applied");
  app.add_option("--json", json_path, "Write the machine-readable result (JSON)");
  auto* formulas_cmd =
      app.add_subcommand("formulas", "Print the built-in default formula file (YAML) to stdout");
  app.require_subcommand(0, 1);

  return ftire::app::run(app, argc, argv, [&]() -> int {
    if (formulas_cmd->parsed()) {
      std::cout << ftire::default_formula_text();
      return 0;
    }
    if (base_path.empty()) throw ftire::UsageError("a base data file BASE is required");
    if (sizes.empty() && family_path.empty())
      throw ftire::UsageError("no targets: give --size S (repeatable) or --family F");
    if (out_dir.empty()) throw ftire::UsageError("-o OUT, the output folder, is required");

    // inputs: base, formulas, targets
    const std::string base_text = ftire::read_text_file(base_path);
    const ftire::TireDataFile base = ftire::parse_tire_data(base_text, base_path);
    ftire::app::log(common, "ftire-estimate: base " + base.basic.identification.size + " (" + base_path + ")");
    const ftire::FormulaSet formulas = formulas_path.empty()
                                           ? ftire::default_formula_set()
                                           : ftire::load_formula_file(formulas_path);
    ftire::app::log(common, "ftire-estimate: formulas " + formulas.label);
    std::vector<ftire::EstimateTarget> targets;
    ftire::EstimateOptions options;
    options.base_path = base_path;
    options.base_sha256 = ftire::sha256_hex(base_text);
    options.date = today_utc();
    std::vector<std::string> inputs = {base_path};
    if (!formulas_path.empty()) inputs.push_back(formulas_path);
    if (!family_path.empty()) {
      targets = ftire::load_family_file(family_path);
      options.other_inputs.push_back({family_path, ftire::sha256_hex(ftire::read_text_file(family_path))});
      inputs.push_back(family_path);
    } else {
      for (const std::string& s : sizes) targets.push_back(ftire::target_from_size(s));
    }
    if (!pressure_text.empty()) {
      const ftire::QuantityParse q = ftire::parse_quantity(pressure_text, ftire::Dimension::kPressure);
      if (!q.value_si)
        throw ftire::InputError(ftire::SourceLocation{"--pressure", 0, 0}, "",
                                "a pressure such as \"2.5 bar\" or 250000 (Pa)",
                                "'" + pressure_text + "': " + q.error);
      options.nominal_pressure = *q.value_si;
    }

    // every target estimated and checked before anything is written
    ftire::app::log(common, "ftire-estimate: estimating " + std::to_string(targets.size()) +
                                (targets.size() == 1 ? " target" : " targets"));
    const ftire::EstimateSummary summary = ftire::estimate_family(base, formulas, targets, options);
    std::vector<std::string> paths;
    for (const ftire::TargetEstimate& t : summary.targets)
      paths.push_back((std::filesystem::path(out_dir) / t.output_name).string());
    for (const std::string& p : paths) ftire::ensure_not_an_input(p, inputs);
    for (const std::string& p : {report_path, json_path})
      if (!p.empty()) {
        ftire::ensure_not_an_input(p, inputs);
        for (const std::string& d : paths)
          if (std::filesystem::path(p).lexically_normal() == std::filesystem::path(d).lexically_normal())
            throw ftire::UsageError("--report/--json " + p + " is also a target's data file");
      }

    make_parent_folder((std::filesystem::path(out_dir) / "x").string());
    for (std::size_t i = 0; i < summary.targets.size(); ++i) {
      const ftire::TargetEstimate& t = summary.targets[i];
      ftire::write_tire_data_file(paths[i], t.data, std::nullopt, inputs);
      ftire::app::log(common, "ftire-estimate: " + std::to_string(i + 1) + "/" +
                                  std::to_string(summary.targets.size()) + " " + t.size + " -> " + paths[i]);
      for (const std::string& w : t.warnings) ftire::app::log(common, "  warning: " + w);
    }
    if (!report_path.empty()) {
      make_parent_folder(report_path);
      ftire::write_text_atomic(report_path, ftire::format_estimate_report(summary, paths), inputs);
    }
    if (!json_path.empty()) {
      make_parent_folder(json_path);
      ftire::app::write_json(json_path, ftire::estimate_json(summary, paths), inputs);
    }

    // stdout: one line per target, the figures a reader looks at first
    for (std::size_t i = 0; i < summary.targets.size(); ++i) {
      const ftire::TargetEstimate& t = summary.targets[i];
      std::string line = t.size + " -> " + paths[i];
      for (const ftire::InfluenceValue& iv : t.influence)
        if (iv.symbol == "c" || iv.symbol == "m")
          line += "  " + iv.symbol + "_r=" + (std::isfinite(iv.ratio) ? ftire::format_number(std::round(iv.ratio * 1e4) / 1e4) : "unknown");
      line += "  warnings=" + std::to_string(t.warnings.size());
      std::cout << line << "\n";
    }
    ftire::app::log(common, "ftire-estimate: " + summary.BriefReport());
    return 0;
  });
}
