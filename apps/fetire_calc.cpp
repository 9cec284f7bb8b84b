// fetire-calc: FETire and FTire/calc. From tire-design data (a design YAML that names a class
// template) it builds the coarse-mesh FE tire, reports what it is made of (`info`), computes its
// vibration modes (`modal`), its static load cases (`static`) and runs the FTire/calc cycle that
// writes a ready FTire data file (`run`).
// The physics lives in libfetire; this file parses, calls, prints and writes.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "app.h"
#include "static_output.h"
#include "fetire/calc_cycle.h"
#include "fetire/fe_model.h"
#include "fetire/inflation.h"
#include "fetire/mesh.h"
#include "fetire/modal_analysis.h"
#include "ftire/preprocess.h"
#include "fetire/static_analysis.h"
#include "fetire/tire_design.h"
#include "fetire/vtk_output.h"
#include "ftire/atomic_file.h"
#include "ftire/csv.h"
#include "ftire/error.h"
#include "ftire/json.h"
#include "ftire/road.h"
#include "ftire/sha256.h"
#include "ftire/tire_data.h"
#include "ftire/version.h"
#include "ftire/units.h"

namespace {

using ftire::Json;
using ftire::format_display;

constexpr double kPaPerBar = 1e5;
using ftire::app::fixed;
using ftire::app::pad_left;
using ftire::app::pad_right;
using ftire::app::parse_option_quantity;
using ftire::app::parse_pressure;
using ftire::app::pressure_text;
using ftire::app::seconds_since;
using ftire::app::today_utc;

// ---- options shared by the subcommands -----------------------------------------------------------

struct DesignOptions {
  std::string design;  // design YAML
  int n_circ = 0;      // mesh override; 0 keeps the design's
  int n_mer = 0;
  std::string json;    // --json FILE
};

void add_design_options(CLI::App* sub, DesignOptions& o) {
  sub->fallthrough();  // --quiet, --threads, ... also after the subcommand's name
  sub->add_option("design", o.design, "Design file (designs/<tire>/design.yaml); its template is read from "
                                      "templates/ next to the designs folder")
      ->required();
  sub->add_option("--n-circ", o.n_circ, "Mesh override: nodes around the circumference (default: the design's)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--n-mer", o.n_mer, "Mesh override: nodes along the meridian, bead to bead (default: the design's)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--json", o.json, "Machine-readable result (JSON, SI units in the key names)");
}

// The checked design, its mesh and the FE model built from them (constant from here on).
struct Problem {
  fetire::TireDesign design;
  fetire::TireMesh mesh;
  std::unique_ptr<fetire::FeModel> model;
  std::vector<std::string> inputs;  // files no output may overwrite
};

Problem build_problem(const ftire::app::CommonOptions& common, const DesignOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Problem p;
  p.design = fetire::load_tire_design(o.design);
  p.inputs = {o.design, p.design.template_file};
  // refuse an output that would overwrite an input before any work is done
  ftire::ensure_not_an_input(o.json, p.inputs);
  fetire::MeshSettings settings = p.design.mesh;
  if (o.n_circ > 0) settings.n_circ = o.n_circ;
  if (o.n_mer > 0) settings.n_mer = o.n_mer;
  p.mesh = fetire::build_mesh(p.design, settings);
  p.model = std::make_unique<fetire::FeModel>(p.design, p.mesh);
  ftire::app::log(common, "fetire-calc: " + p.design.size_text + " (" + p.design.template_name + "), mesh " +
                              std::to_string(p.mesh.n_circ) + " x " + std::to_string(p.mesh.n_mer) + ", " +
                              std::to_string(p.model->dof()) + " DOF, built in " + fixed(seconds_since(t0), 2) +
                              " s");
  return p;
}

Json matrix_json(const Eigen::Matrix3d& m) {
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) rows.push(Json(std::vector<double>{m(r, 0), m(r, 1), m(r, 2)}));
  return rows;
}

// ---- info ---------------------------------------------------------------------------------------

int run_info(const ftire::app::CommonOptions& common, const DesignOptions& o) {
  const Problem p = build_problem(common, o);
  const fetire::TireDesign& design = p.design;
  const fetire::TireMesh& mesh = p.mesh;
  const fetire::FeModel& model = *p.model;
  const fetire::FeModel::Counts counts = model.counts();
  const int n_tread = static_cast<int>(mesh.tread_nodes.size());
  const int n_rim_nodes = mesh.node_count() - mesh.free_shell_node_count();

  // tread nodes per region (each sits on a quad, which has one region)
  std::vector<int> tread_per_region(design.regions.size(), 0);
  double tread_node_mass = 0.0;
  for (const auto& t : mesh.tread_nodes) {
    ++tread_per_region[static_cast<size_t>(mesh.quads[static_cast<size_t>(t.quad)].region)];
    tread_node_mass += t.mass_kg;
  }
  const double volume = model.cavity_volume(model.reference_positions(), nullptr, nullptr);

  // ---- text
  std::ostringstream out;
  out << "fetire-calc info: " << o.design << "\n"
      << "  tire      " << design.size_text << ", template " << design.template_name << ", rim "
      << design.rim.designation << "\n"
      << "  mesh      " << mesh.n_circ << " x " << mesh.n_mer << " (n_circ x n_mer), "
      << (design.mesh.grading ? "graded" : "uniform") << " circumferentially, " << design.mesh.tread_nodes_per_quad
      << " tread nodes per tread quad\n"
      << "  nodes     " << mesh.node_count() << " shell (" << n_rim_nodes << " on the rim, fixed), " << n_tread
      << " tread\n"
      << "  DOF       " << model.dof() << " (3 per free node)\n"
      << "  elements  " << counts.membrane_quads << " membrane quads (assumed strain), " << counts.membrane_triangles
      << " membrane triangles, " << counts.bending_crosses
      << " bending crosses, " << counts.twist_quads << " twist quads, " << counts.tread_couplings
      << " tread couplings, " << counts.cavity_quads << " cavity quads (shell + rim band)\n"
      << "  mass      " << format_display(mesh.total_mass_kg, 5) << " kg in total, of which "
      << format_display(tread_node_mass, 5) << " kg on tread nodes and " << format_display(model.free_mass_kg(), 5)
      << " kg on free nodes (the bead rows' " << format_display(mesh.total_mass_kg - model.free_mass_kg(), 4)
      << " kg ride with the rim)\n"
      << "  cavity    " << format_display(volume, 5) << " m^3 = " << format_display(volume * 1e3, 5)
      << " L at the reference (uninflated), closed by the rim face r = "
      << format_display(mesh.rim.radius_m * 1e3, 5) << " mm, |y| <= " << format_display(mesh.rim.half_width_m * 1e3, 5)
      << " mm\n\n";

  out << "Regions (bead to zenith; counts over both halves):\n"
      << "  " << pad_right("region", 16) << pad_left("nodes", 7) << pad_left("quads", 7) << pad_left("tread", 7)
      << pad_left("area [m^2]", 12) << pad_left("mass [kg]", 11) << pad_left("share", 8) << "\n";
  for (size_t r = 0; r < mesh.regions.size(); ++r) {
    const auto& s = mesh.regions[r];
    out << "  " << pad_right(s.name, 16) << pad_left(std::to_string(s.nodes), 7) << pad_left(std::to_string(s.quads), 7)
        << pad_left(std::to_string(tread_per_region[r]), 7) << pad_left(format_display(s.shell_area_m2, 4), 12)
        << pad_left(format_display(s.mass_kg, 4), 11)
        << pad_left(fixed(100.0 * s.mass_kg / mesh.total_mass_kg, 1) + " %", 8) << "\n";
  }

  out << "\nLaminates about the carcass reference surface (axes 1 = circumferential, 2 = meridional;\n"
         "Voigt [11, 22, 12], engineering shear). The shell elements carry A and the bending stiffness\n"
         "about the laminate's own neutral surface D* = D - B A^-1 B (D*11, D*12, D*22, D*66); B, D16 and\n"
         "D26 are reported but not carried (fetire/shell_elements.h, fetire/laminate.h). Entries below\n"
         "1e-9 of their matrix's largest are shown as 0.\n";
  for (const auto& region : design.regions) {
    const fetire::Laminate& lam = region.laminate;
    out << "\n  " << region.name << ": " << region.plies.size() << " layers, thickness "
        << format_display(lam.thickness_m * 1e3, 4) << " mm (" << format_display(region.outer_thickness_m() * 1e3, 4)
        << " mm outside the reference), " << format_display(lam.mass_per_area_kg_m2, 4) << " kg/m^2\n"
        << "    " << pad_right("A [N/m]", 36) << pad_right("B [N]", 36) << pad_right("D [N m]", 36)
        << "D* [N m] (carried)\n";
    for (int i = 0; i < 3; ++i) {
      std::string line = "   ";
      for (const Eigen::Matrix3d* m : {&lam.a, &lam.b, &lam.d, &lam.d_bending}) {
        // round-off of cos(90 deg) and of the reference offset leaves entries like 1e-14 N/m
        // next to 1e8 N/m; people read those as zeros (the JSON keeps every bit)
        const double noise = 1e-9 * m->cwiseAbs().maxCoeff();
        std::string row;
        for (int j = 0; j < 3; ++j) {
          const double v = (*m)(i, j);
          row += pad_left(std::abs(v) <= noise ? "0" : format_display(v, 4), 11);
        }
        line += pad_right(row, 36);
      }
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out << line << "\n";
    }
  }
  std::fputs(out.str().c_str(), stdout);

  // ---- JSON
  if (!o.json.empty()) {
    Json j = Json::object();
    j.set("design", o.design);
    j.set("size", design.size_text);
    j.set("template", design.template_name);
    j.set("n_circ", mesh.n_circ);
    j.set("n_mer", mesh.n_mer);
    j.set("dof", model.dof());
    j.set("shell_nodes", mesh.node_count());
    j.set("rim_nodes", n_rim_nodes);
    j.set("tread_nodes", n_tread);
    Json el = Json::object();
    el.set("membrane_quads", counts.membrane_quads);
    el.set("membrane_triangles", counts.membrane_triangles);
    el.set("bending_crosses", counts.bending_crosses);
    el.set("twist_quads", counts.twist_quads);
    el.set("tread_couplings", counts.tread_couplings);
    el.set("cavity_quads", counts.cavity_quads);
    j.set("elements", el);
    j.set("mass_kg", mesh.total_mass_kg);
    j.set("tread_node_mass_kg", tread_node_mass);
    j.set("free_mass_kg", model.free_mass_kg());
    j.set("cavity_volume_m3", volume);
    j.set("laminate_terms_not_carried", Json(Json::Array{Json("B"), Json("D16"), Json("D26")}));
    Json regions = Json::array();
    for (size_t r = 0; r < mesh.regions.size(); ++r) {
      const auto& s = mesh.regions[r];
      const fetire::Laminate& lam = design.regions[r].laminate;
      Json reg = Json::object();
      reg.set("name", s.name);
      reg.set("nodes", s.nodes);
      reg.set("quads", s.quads);
      reg.set("tread_nodes", tread_per_region[r]);
      reg.set("shell_area_m2", s.shell_area_m2);
      reg.set("mass_kg", s.mass_kg);
      reg.set("thickness_m", lam.thickness_m);
      reg.set("mass_per_area_kg_m2", lam.mass_per_area_kg_m2);
      reg.set("a_n_per_m", matrix_json(lam.a));
      reg.set("b_n", matrix_json(lam.b));
      reg.set("d_nm", matrix_json(lam.d));
      reg.set("d_bending_nm", matrix_json(lam.d_bending));
      regions.push(reg);
    }
    j.set("regions", regions);
    ftire::app::write_json(o.json, j, p.inputs);
  }
  return 0;
}

// ---- quantities on the command line -----------------------------------------------------------------

// ---- modal --------------------------------------------------------------------------------------

struct ModalCliOptions {
  std::string pressure;  // gauge, SI number or unit string; empty: the design's nominal
  int modes = 30;
  std::string vtk_dir;
  std::string method = "auto";  // auto | cyclic | lanczos
};

// the .vtu of one state: the inflated mesh with per-mode arrays (zero for the inflated state,
// so that every data set of the collection has the same arrays)
std::string vtu_text(const fetire::FeModel& model, const fetire::InflatedState& state, const Eigen::VectorXd& phi,
                     const std::vector<fetire::VtkFieldValue>& fields) {
  const Eigen::VectorXd shape = model.scatter_free(phi);
  double peak = 0.0;
  for (Eigen::Index k = 0; k < shape.size(); k += 3) peak = std::max(peak, shape.segment<3>(k).norm());
  const Eigen::VectorXd unit = peak > 0.0 ? Eigen::VectorXd(shape / peak) : shape;
  std::ostringstream os;
  fetire::write_vtu(os, model, state.u, {{"mode_shape_normalized", unit}, {"mode_shape", shape}}, fields);
  return os.str();
}

// The --vtk folder, created if missing.
std::filesystem::path vtk_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw ftire::InputError("--vtk: cannot create the folder '" + dir + "' (" + ec.message() + ")");
  return std::filesystem::path(dir);
}

void write_vtk(const std::string& dir, const Problem& p, const fetire::InflatedState& state,
               const fetire::ModalAnalysisResult& res) {
  const std::filesystem::path folder = vtk_folder(dir);
  const fetire::FeModel& model = *p.model;
  std::vector<fetire::PvdEntry> entries;

  ftire::write_text_atomic((folder / "inflated.vtu").string(),
                           vtu_text(model, state, Eigen::VectorXd::Zero(model.dof()),
                                    {{"pressure_pa", state.pressure_pa}, {"volume_m3", state.volume_m3}}),
                           p.inputs);
  entries.push_back({"inflated.vtu", 0.0});
  const int width = res.modes.size() >= 100 ? 3 : 2;
  for (const auto& m : res.modes) {
    char name[32];
    std::snprintf(name, sizeof name, "mode_%0*d.vtu", width, m.index);
    ftire::write_text_atomic((folder / name).string(),
                             vtu_text(model, state, m.shape,
                                      {{"index", static_cast<double>(m.index)},
                                       {"frequency_hz", m.frequency_hz},
                                       {"damping_ratio", m.damping_ratio},
                                       {"wave_number", static_cast<double>(m.shape_class.wave_number)},
                                       {"in_plane", m.shape_class.in_plane ? 1.0 : 0.0},
                                       {"multiplicity", static_cast<double>(m.multiplicity)}}),
                             p.inputs);
    entries.push_back({name, static_cast<double>(m.index)});
  }
  // the collection last: it exists only when every file it lists does
  ftire::write_file_atomic((folder / "modes.pvd").string(),
                           [&](std::ostream& os) { fetire::write_pvd(os, entries); }, p.inputs);
}

// Inflation under pressure control with its increments logged on stderr; a failure is a
// numerical error "<what> to <pressure> failed: ...".
fetire::InflationSummary inflate_logged(const ftire::app::CommonOptions& common, const fetire::FeModel& model,
                                        double pressure, const std::string& what, fetire::InflatedState& state,
                                        bool use_symmetry = true) {
  fetire::InflationOptions io;
  io.pressure_pa = pressure;
  io.use_symmetry = use_symmetry;
  if (std::string e = io.Validate(); !e.empty()) throw ftire::InputError("inflation options: " + e);
  ftire::app::log(common, "inflating to " + pressure_text(pressure) + " in " + std::to_string(io.pressure_steps) +
                              " increments (Newton, pressure control)");
  const fetire::InflationSummary inflation = fetire::inflate(model, io, state);
  for (size_t k = 0; k < inflation.steps.size(); ++k)
    ftire::app::log(common, "  increment " + std::to_string(k + 1) + ": p = " +
                                format_display(inflation.steps[k].pressure_pa, 6) + " Pa, " +
                                inflation.steps[k].newton.BriefReport());
  ftire::app::log(common, inflation.BriefReport());
  if (!inflation.converged())
    throw ftire::NumericalError(what + " to " + pressure_text(pressure) + " failed: " + inflation.message);
  return inflation;
}

int run_modal(const ftire::app::CommonOptions& common, const DesignOptions& o, const ModalCliOptions& mo) {
  // check the command line before any long work
  const double pressure_arg = mo.pressure.empty() ? 0.0 : parse_pressure(mo.pressure);
  const Problem p = build_problem(common, o);
  const fetire::FeModel& model = *p.model;
  if (!mo.vtk_dir.empty() && std::filesystem::exists(mo.vtk_dir) && !std::filesystem::is_directory(mo.vtk_dir))
    throw ftire::InputError("--vtk: expected a folder, found the file '" + mo.vtk_dir + "'");
  const double pressure = mo.pressure.empty() ? p.design.operating.pressure_pa : pressure_arg;
  // the Lanczos subspace max(2 modes + 1, modes + 20) must fit in the model
  const int max_modes = std::min((model.dof() - 1) / 2, model.dof() - 20);
  if (mo.modes > max_modes)
    throw ftire::InputError("--modes: expected at most " + std::to_string(std::max(max_modes, 0)) + " for a model of " +
                            std::to_string(model.dof()) + " DOF, found " + std::to_string(mo.modes));

  // 1. inflate under pressure control
  fetire::InflatedState state;
  const bool whole_model = mo.method == "lanczos";
  if (std::string why; mo.method == "cyclic" && !fetire::cyclic_sectors(model, &why))
    throw ftire::InputError("--method cyclic: the mesh of " + o.design + " is not cyclically symmetric: " + why);
  const fetire::InflationSummary inflation =
      inflate_logged(common, model, pressure, "inflation of " + o.design, state, !whole_model);

  // 2. modes of the inflated tire
  fetire::ModalAnalysisOptions ma;
  ma.modes = mo.modes;
  ma.method = whole_model ? fetire::ModalMethod::kLanczos
                          : mo.method == "cyclic" ? fetire::ModalMethod::kCyclic : fetire::ModalMethod::kAuto;
  if (std::string e = ma.Validate(); !e.empty()) throw ftire::InputError("modal options: " + e);
  ftire::app::log(common, "modal: " + std::to_string(mo.modes) +
                              " lowest eigenpairs (stress, pressure and adiabatic gas stiffness), by wave "
                              "numbers on a cyclically symmetric mesh, else by shift-invert Lanczos");
  const fetire::ModalAnalysisResult res = fetire::modal_analysis(model, state, ma);
  if (!res.converged())
    throw ftire::NumericalError("modal analysis of " + o.design + " at " + pressure_text(pressure) +
                                " failed: " + res.message);
  ftire::app::log(common, "modal: " + std::to_string(res.modes.size()) + " distinct modes (pairs merged) in " +
                              fixed(res.solve_time_s, 2) + " s (" + res.method + ")");

  // 3. table on stdout
  std::ostringstream out;
  out << "FETire/modal: " << p.design.size_text << " on a fixed rim, inflated to " << pressure_text(pressure)
      << ", unloaded\n"
      << "  mesh " << p.mesh.n_circ << " x " << p.mesh.n_mer << ", " << res.dof << " DOF; gas kappa "
      << format_display(res.kappa, 3) << " (adiabatic); cavity " << format_display(state.volume_m3 * 1e3, 5)
      << " L inflated\n\n"
      << pad_left("#", 4) << pad_left("f [Hz]", 10) << pad_left("zeta [%]", 10) << pad_left("plane", 7)
      << pad_left("n", 4) << pad_left("mult", 6) << "  " << pad_right("name", 28) << pad_left("plane frac", 11)
      << pad_left("wave frac", 11) << "\n";
  for (const auto& m : res.modes)
    out << pad_left(std::to_string(m.index), 4) << pad_left(fixed(m.frequency_hz, 2), 10)
        << pad_left(fixed(100.0 * m.damping_ratio, 2), 10) << pad_left(m.shape_class.in_plane ? "in" : "out", 7)
        << pad_left(std::to_string(m.shape_class.wave_number), 4) << pad_left(std::to_string(m.multiplicity), 6)
        << "  " << pad_right(m.name.empty() ? "-" : m.name, 28) << pad_left(fixed(m.shape_class.plane_fraction, 3), 11)
        << pad_left(fixed(m.shape_class.wave_fraction, 3), 11) << "\n";
  std::fputs(out.str().c_str(), stdout);

  // 4. files, only after everything succeeded; the JSON last, so that it exists only when the
  // ParaView files do
  if (!mo.vtk_dir.empty()) {
    write_vtk(mo.vtk_dir, p, state, res);
    ftire::app::log(common, "wrote " + std::to_string(res.modes.size() + 1) + " .vtu files and modes.pvd to " +
                                mo.vtk_dir);
  }
  if (!o.json.empty()) {
    Json j = Json::object();
    j.set("dof", res.dof);
    j.set("pressure_pa", res.pressure_pa);
    j.set("gas_kappa", res.kappa);
    Json modes = Json::array();
    for (const auto& m : res.modes) {
      Json jm = Json::object();
      jm.set("index", m.index);
      jm.set("frequency_hz", m.frequency_hz);
      jm.set("damping_ratio", m.damping_ratio);
      jm.set("wave_number", m.shape_class.wave_number);
      jm.set("plane", m.shape_class.in_plane ? "in" : "out");
      jm.set("multiplicity", m.multiplicity);
      jm.set("plane_fraction", m.shape_class.plane_fraction);
      jm.set("wave_fraction", m.shape_class.wave_fraction);
      jm.set("name", m.name.empty() ? Json(nullptr) : Json(m.name));
      modes.push(jm);
    }
    j.set("modes", modes);
    Json infl = Json::object();
    infl.set("newton_iterations", inflation.newton_iterations);
    infl.set("volume_m3", inflation.volume_inflated_m3);
    j.set("inflation", infl);
    j.set("method", res.method);
    j.set("solve_time_s", res.solve_time_s);
    ftire::app::write_json(o.json, j, p.inputs);
  }
  return 0;
}

// ---- static -------------------------------------------------------------------------------------

struct StaticCliOptions {
  std::string load_case;
  std::string pressure;    // gauge; empty: the design's nominal
  std::string deflection;  // final deflection
  std::string load;        // target vertical force; neither: the design's nominal load
  std::string camber;      // camber cases
  std::string cleat;       // cleat cases (SPEC or road file)
  std::string travel;      // tangential cases: road travel (length) or turn (angle, torsion)
  int steps = 10;
  int tangential_steps = 5;
  std::string csv;
  std::string vtk_dir;
};

// default cleat of the cleat cases: a 20 mm wide, 10 mm high rectangular bar (docs/fetire-static.md
// says why not rounded edges by default)
constexpr const char* kDefaultCleat = "20x10";

// the checked options of a static run, from the command line alone (no design needed)
fetire::StaticOptions static_options_from_cli(const StaticCliOptions& so) {
  const ftire::app::StaticCaseChoice ch = ftire::app::parse_static_case_options(
      {so.load_case, so.deflection, so.load, so.camber, so.cleat, so.travel}, kDefaultCleat);
  fetire::StaticOptions o;
  ftire::app::apply_static_case_choice(ch, so.steps, so.tangential_steps, o);
  // the design's nominal load stands in for a missing --deflection/--load later; check the rest now
  fetire::StaticOptions check = o;
  if (!check.deflection_m && !check.load_n) check.load_n = 1.0;
  if (std::string e = check.Validate(); !e.empty()) throw ftire::InputError("static options: " + e);
  return o;
}

struct StaticStepOutput {
  fetire::StaticStepResult result;
  fetire::StaticStepState state;
};

void write_static_vtk(const std::string& dir, const Problem& p, const fetire::InflatedState& inflated,
                      const std::vector<StaticStepOutput>& steps) {
  const std::filesystem::path folder = vtk_folder(dir);
  const fetire::FeModel& model = *p.model;
  std::vector<fetire::PvdEntry> entries;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.reference_positions().size());
  auto write_one = [&](const std::string& name, const Eigen::VectorXd& u, const Eigen::VectorXd& pressure,
                       const Eigen::VectorXd& force, const std::vector<fetire::VtkFieldValue>& fields) {
    std::ostringstream os;
    fetire::write_vtu(os, model, u, {{"contact_pressure_pa", pressure}, {"contact_force_n", force}}, fields);
    ftire::write_text_atomic((folder / name).string(), os.str(), p.inputs);
  };
  write_one("inflated.vtu", inflated.u, zero, zero,
            {{"step", 0.0}, {"pressure_pa", inflated.pressure_pa}, {"volume_m3", inflated.volume_m3}});
  entries.push_back({"inflated.vtu", 0.0});
  const int width = steps.size() >= 100 ? 3 : 2;
  for (size_t k = 0; k < steps.size(); ++k) {
    const auto& r = steps[k].result;
    char name[32];
    std::snprintf(name, sizeof name, "step_%0*zu.vtu", width, k + 1);
    write_one(name, steps[k].state.u, steps[k].state.contact_pressure_pa, steps[k].state.contact_force_n,
              {{"step", static_cast<double>(k + 1)},
               {"deflection_m", r.deflection_m},
               {"displacement_m", r.displacement_m},
               {"rotation_rad", r.rotation_rad},
               {"fx_n", r.force_n.x()},
               {"fy_n", r.force_n.y()},
               {"fz_n", r.force_n.z()},
               {"pressure_pa", r.pressure_pa}});
    entries.push_back({name, static_cast<double>(k + 1)});
  }
  // the collection last: it exists only when every file it lists does
  ftire::write_file_atomic((folder / "static.pvd").string(),
                           [&](std::ostream& os) { fetire::write_pvd(os, entries); }, p.inputs);
}

int run_static(const ftire::app::CommonOptions& common, const DesignOptions& o, const StaticCliOptions& sc) {
  // check the command line before any long work
  const double pressure_arg = sc.pressure.empty() ? 0.0 : parse_pressure(sc.pressure);
  fetire::StaticOptions so = static_options_from_cli(sc);
  const Problem p = build_problem(common, o);
  ftire::ensure_not_an_input(sc.csv, p.inputs);
  if (!sc.vtk_dir.empty() && std::filesystem::exists(sc.vtk_dir) && !std::filesystem::is_directory(sc.vtk_dir))
    throw ftire::InputError("--vtk: expected a folder, found the file '" + sc.vtk_dir + "'");
  const fetire::FeModel& model = *p.model;
  const double pressure = sc.pressure.empty() ? p.design.operating.pressure_pa : pressure_arg;
  if (!so.deflection_m && !so.load_n) so.load_n = p.design.operating.load_n;  // the design's nominal load
  if (std::string e = so.Validate(); !e.empty()) throw ftire::InputError("static options: " + e);
  const std::string case_name = fetire::to_string(so.load_case);

  // 1. inflate under pressure control
  fetire::InflatedState inflated;
  const fetire::InflationSummary inflation =
      inflate_logged(common, model, pressure, "static " + case_name + ": inflation of " + o.design, inflated);

  // 2. the load case, step by step
  const int total_steps = so.steps + (fetire::is_tangential_case(so.load_case) ? so.tangential_steps : 0);
  ftire::app::log(common, "static " + case_name + ": " +
                              (so.load_n ? "load control to Fz = " + format_display(*so.load_n, 6) + " N"
                                         : "deflection control to " + format_display(*so.deflection_m * 1e3, 6) + " mm") +
                              " in " + std::to_string(so.steps) + " steps" +
                              (fetire::is_tangential_case(so.load_case)
                                   ? ", then " + std::to_string(so.tangential_steps) + " tangential steps at mu = " +
                                         format_display(so.high_friction_mu, 3)
                                   : ""));
  std::vector<StaticStepOutput> outputs;
  const bool keep_states = !sc.vtk_dir.empty();
  const fetire::StaticSummary res = fetire::static_load_case(
      p.design, model, inflated, so, [&](const fetire::StaticStepResult& r, const fetire::StaticStepState& st) {
        outputs.push_back({r, keep_states ? st : fetire::StaticStepState{}});
        ftire::app::log(common, "  step " + std::to_string(outputs.size()) + "/" + std::to_string(total_steps) +
                                    ": d = " + fixed(1e3 * r.deflection_m, 3) + " mm, Fz = " + fixed(r.force_n.z(), 1) +
                                    " N, " + std::to_string(r.newton_iterations) + " Newton iterations, " +
                                    std::to_string(r.augmentations) + " Uzawa updates, " + std::to_string(r.cutbacks) +
                                    " cutbacks");
      });
  if (res.invalid_input) throw ftire::InputError("static " + res.message);
  if (!res.converged()) throw ftire::NumericalError("static " + res.message);
  ftire::app::log(common, res.BriefReport());

  // 3. table on stdout
  const bool torsion = so.load_case == fetire::StaticCase::kTorsion;
  std::ostringstream out;
  out << "FETire/static: " << p.design.size_text << ", case " << case_name << ", inflated to " << pressure_text(pressure)
      << " on a fixed rim\n"
      << "  mesh " << p.mesh.n_circ << " x " << p.mesh.n_mer << ", " << model.dof() << " DOF; gas kappa "
      << format_display(res.gas_kappa, 3) << " (isothermal, fixed amount); free radius "
      << format_display(res.free_radius_m * 1e3, 5) << " mm; road at the rim flange at d = "
      << format_display(res.max_deflection_m * 1e3, 4) << " mm";
  if (so.camber_rad != 0.0) out << "; camber " << format_display(so.camber_rad * 180.0 / std::numbers::pi, 4) << " deg";
  if (so.cleat) out << "; cleat " << format_display(so.cleat->cleat.width * 1e3, 4) << " x "
                    << format_display(so.cleat->cleat.height * 1e3, 4) << " mm";
  std::vector<ftire::app::StaticRow> rows;
  for (const auto& r : res.steps)
    rows.push_back({r.tangential, r.deflection_m, r.displacement_m, r.rotation_rad, r.force_n, r.moment_nm,
                    r.contact_area_m2, r.footprint_length_m, r.footprint_width_m, r.peak_pressure_pa,
                    r.newton_iterations});
  out << "\n  forces of the road on the tire and moments about the wheel centre, C-axis system (x forward, y left, z "
         "up)\n\n"
      << ftire::app::static_table(rows, torsion);
  if (const double k = res.vertical_stiffness_n_m(); k > 0.0)
    out << "\n  vertical stiffness dFz/dd over the last vertical step: " << format_display(k * 1e-3, 4) << " N/mm\n";
  std::fputs(out.str().c_str(), stdout);

  // 4. files, only after everything succeeded; the JSON last
  if (!sc.vtk_dir.empty()) {
    write_static_vtk(sc.vtk_dir, p, inflated, outputs);
    ftire::app::log(common, "wrote " + std::to_string(outputs.size() + 1) + " .vtu files and static.pvd to " +
                                sc.vtk_dir);
  }
  if (!sc.csv.empty()) {
    const std::vector<ftire::CsvColumn> cols = ftire::app::static_csv(rows);
    ftire::write_file_atomic(sc.csv, [&](std::ostream& os) { ftire::write_csv(os, cols); }, p.inputs);
  }
  if (!o.json.empty()) {
    Json j = Json::object();
    j.set("case", case_name);
    j.set("dof", model.dof());
    j.set("pressure_pa", pressure);
    j.set("gas_kappa", res.gas_kappa);
    j.set("camber_rad", so.camber_rad);
    j.set("free_radius_m", res.free_radius_m);
    j.set("max_deflection_m", res.max_deflection_m);
    j.set("vertical_stiffness_n_per_m", res.vertical_stiffness_n_m());
    Json steps = Json::array();
    for (size_t k = 0; k < res.steps.size(); ++k) {
      const auto& r = res.steps[k];
      Json js = ftire::app::static_step_json(rows[k], torsion);
      js.set("contact_nodes", r.contact_nodes);
      js.set("gas_pressure_pa", r.pressure_pa);
      js.set("hub_force_n", Json(std::vector<double>{r.hub_force_n.x(), r.hub_force_n.y(), r.hub_force_n.z()}));
      steps.push(js);
    }
    j.set("steps", steps);
    j.set("solve_time_s", res.solve_time_s);
    ftire::app::write_json(o.json, j, p.inputs);
  }
  return 0;
}


// ---- run: the FTire/calc cycle ------------------------------------------------------------------

struct RunCliOptions {
  std::string output;           // -o TIRE.yaml
  std::string report;           // --report F
  std::string second_pressure;  // default: nominal - 0.5 bar
  std::string cleat;            // default 20x20 rectangular
  std::string camber;           // default 6 deg
  int steps = 6;                // vertical steps (curve points) per case
  int modes = 30;
  bool no_preprocess = false;   // --no-preprocess: write the basic data only
  std::string compare_csv;      // --compare-csv F: FETire against FTire, every figure
};

// The FETire -> FTire comparison: every basic-data figure (what FETire computed) beside what the
// preprocessed FTire model gives, fitted targets first (docs/ftire-preprocessing.md).
std::string comparison_text(const ftire::PreprocessSummary& pre) {
  std::ostringstream r;
  r << "FETire -> FTire: the written data file preprocessed (" << pre.BriefReport() << ")\n"
    << "  fitted: the square target set (must match to 0.5 % frequencies, 1 % forces, 2 % damping);\n"
    << "  validation: everything else, which shows how close the ring model comes to the FE tire\n";
  for (int pass = 0; pass < 2; ++pass) {
    r << (pass == 0 ? "\n  fitted\n" : "\n  validation\n") << "  " << pad_right("key", 50)
      << pad_left("FETire", 14) << pad_left("FTire", 14) << pad_left("diff [%]", 10) << "  unit\n";
    for (const ftire::PreprocessTarget& t : pre.targets) {
      if (t.fitted != (pass == 0)) continue;
      r << "  " << pad_right(t.key, 50) << pad_left(format_display(t.target, 6), 14)
        << pad_left(std::isfinite(t.achieved) ? format_display(t.achieved, 6) : "-", 14)
        << pad_left(std::isfinite(t.relative_error) ? fixed(100.0 * t.relative_error, 3) : "-", 10) << "  "
        << t.unit << (t.note.empty() ? "" : "  (" + t.note + ")") << "\n";
    }
  }
  r << "\n  assumed in preprocessing:\n";
  for (const std::string& a : pre.assumed) r << "    " << a << "\n";
  return r.str();
}

Json comparison_json(const ftire::PreprocessSummary& pre) {
  Json j = Json::object();
  j.set("termination", ftire::to_string(pre.termination));
  j.set("preprocess_time_s", pre.time_s);
  // target: the FETire figure (the basic data), achieved: the preprocessed FTire model's
  j.set("figures", ftire::targets_json(pre));
  return j;
}

std::string mm(double m, int decimals = 2) { return fixed(1e3 * m, decimals); }

// a path as the provenance states it: relative to the working directory when it can be
std::string provenance_path(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path rel = std::filesystem::proximate(path, ec);
  return (ec ? std::filesystem::path(path) : rel).lexically_normal().generic_string();
}

std::string calc_report(const Problem& p, const fetire::CalcCycleSummary& s, const ftire::TireData& data,
                        const std::string& output) {
  std::ostringstream out;
  out << "FTire/calc: " << p.design.size_text << " (" << p.design.template_name << "), design " << p.design.file
      << "\n  mesh " << s.n_circ << " x " << s.n_mer << ", " << s.dof << " DOF, FE mass "
      << format_display(s.mass_kg, 5) << " kg; " << s.threads << " threads; cycle wall time "
      << fixed(s.wall_time_s, 1) << " s\n  data file " << output << "\n"
      << "  forces of the road on the tire, C-axis system (x forward, y left, z up); pressures gauge\n";
  for (const auto& inf : s.inflations)
    out << "\ninflation to " << pressure_text(inf.pressure_pa) << ": " << inf.summary.BriefReport() << " ("
        << fixed(inf.wall_time_s, 1) << " s)\n";
  for (const auto& c : s.cases) {
    out << "\ncase " << c.name << " at " << pressure_text(c.pressure_pa) << ": "
        << (c.converged ? "converged" : "FAILED (" + c.message + ")") << (c.required ? "" : " [optional]") << ", "
        << fixed(c.wall_time_s, 1) << " s\n";
    if (!c.converged) continue;
    if (c.modal) {
      out << pad_left("#", 6) << pad_left("f [Hz]", 10) << pad_left("zeta [%]", 10) << pad_left("plane", 7)
          << pad_left("n", 4) << pad_left("mult", 6) << "  name\n";
      for (const auto& m : c.modal_result.modes)
        out << pad_left(std::to_string(m.index), 6) << pad_left(fixed(m.frequency_hz, 2), 10)
            << pad_left(fixed(100.0 * m.damping_ratio, 2), 10) << pad_left(m.shape_class.in_plane ? "in" : "out", 7)
            << pad_left(std::to_string(m.shape_class.wave_number), 4) << pad_left(std::to_string(m.multiplicity), 6)
            << "  " << (m.name.empty() ? "-" : m.name) << "\n";
      continue;
    }
    const bool torsion = c.static_options.load_case == fetire::StaticCase::kTorsion;
    out << pad_left("step", 6) << pad_left("d [mm]", 9) << pad_left("Fx [N]", 10) << pad_left("Fy [N]", 10)
        << pad_left("Fz [N]", 10) << pad_left("Mz [N m]", 10) << pad_left(torsion ? "turn [deg]" : "travel [mm]", 12)
        << pad_left("length [mm]", 12) << pad_left("width [mm]", 11) << "\n";
    for (size_t k = 0; k < c.static_summary.steps.size(); ++k) {
      const auto& r = c.static_summary.steps[k];
      out << pad_left(std::to_string(k + 1), 6) << pad_left(mm(r.deflection_m, 3), 9)
          << pad_left(fixed(r.force_n.x(), 1), 10) << pad_left(fixed(r.force_n.y(), 1), 10)
          << pad_left(fixed(r.force_n.z(), 1), 10) << pad_left(fixed(r.moment_nm.z(), 2), 10)
          << pad_left(torsion ? fixed(r.rotation_rad * 180.0 / std::numbers::pi, 3) : mm(r.displacement_m, 3), 12)
          << pad_left(mm(r.footprint_length_m, 1), 12) << pad_left(mm(r.footprint_width_m, 1), 11) << "\n";
    }
  }
  out << "\nFigures (and the case each comes from):\n";
  for (const auto& inf : s.inflations) {
    const fetire::CalcFigures f = fetire::calc_figures(p.design, s, inf.pressure_pa);
    out << "  at " << pressure_text(inf.pressure_pa) << ":\n"
        << "    deflection at the nominal load " << format_display(p.design.operating.load_n, 6) << " N: "
        << mm(f.nominal_deflection_m) << " mm  (flat)\n"
        << "    vertical stiffness dFz/dd at the nominal load: " << fixed(1e-3 * f.vertical_stiffness_n_m, 1)
        << " N/mm  (flat)\n"
        << "    lateral stiffness: " << fixed(1e-3 * f.lateral_stiffness_n_m, 1) << " N/mm  (lateral)\n"
        << "    longitudinal stiffness: " << fixed(1e-3 * f.longitudinal_stiffness_n_m, 1)
        << " N/mm  (longitudinal)\n"
        << "    torsional stiffness: " << format_display(f.torsional_stiffness_nm_rad * std::numbers::pi / 180.0, 4)
        << " N m/deg = " << format_display(f.torsional_stiffness_nm_rad, 5) << " N m/rad  (torsion)\n"
        << "    footprint at the nominal load: " << mm(f.footprint_length_m, 1) << " mm x "
        << mm(f.footprint_width_m, 1) << " mm  (lateral, end of its vertical stage)\n";
  }
  out << "  rolling circumference " << format_display(data.geometry.rolling_circumference, 5)
      << " m (assumed: 2 pi (R_free - d_nom / 3), flat at the nominal pressure)\n"
      << "  mass " << format_display(data.mass.total, 5) << " kg (FE mesh)\n";
  out << "\nAssumed (not computed by this cycle):";
  for (const auto& a : data.provenance.assumed) out << " " << a;
  out << "\n";
  return out.str();
}

Json calc_json(const Problem& p, const fetire::CalcCycleSummary& s, const ftire::TireData& data,
               const std::string& output) {
  Json j = Json::object();
  j.set("design", p.design.file);
  j.set("template", p.design.template_file);
  j.set("output", output);
  j.set("size", p.design.size_text);
  j.set("n_circ", s.n_circ);
  j.set("n_mer", s.n_mer);
  j.set("dof", s.dof);
  j.set("threads", s.threads);
  j.set("mass_kg", s.mass_kg);
  j.set("nominal_load_n", p.design.operating.load_n);
  Json inflations = Json::array();
  for (const auto& inf : s.inflations) {
    Json ji = Json::object();
    ji.set("pressure_pa", inf.pressure_pa);
    ji.set("newton_iterations", inf.summary.newton_iterations);
    ji.set("volume_m3", inf.summary.volume_inflated_m3);
    ji.set("wall_time_s", inf.wall_time_s);
    inflations.push(ji);
  }
  j.set("inflations", inflations);
  Json cases = Json::array();
  for (const auto& c : s.cases) {
    Json jc = Json::object();
    jc.set("case", c.name);
    jc.set("pressure_pa", c.pressure_pa);
    jc.set("required", c.required);
    jc.set("converged", c.converged);
    jc.set("wall_time_s", c.wall_time_s);
    if (c.modal) {
      Json modes = Json::array();
      for (const auto& m : c.modal_result.modes) {
        Json jm = Json::object();
        jm.set("index", m.index);
        jm.set("frequency_hz", m.frequency_hz);
        jm.set("damping_ratio", m.damping_ratio);
        jm.set("wave_number", m.shape_class.wave_number);
        jm.set("plane", m.shape_class.in_plane ? "in" : "out");
        jm.set("multiplicity", m.multiplicity);
        jm.set("name", m.name.empty() ? Json(nullptr) : Json(m.name));
        modes.push(jm);
      }
      jc.set("modes", modes);
    } else {
      const auto& so = c.static_options;
      jc.set("target_fz_n", so.load_n.value_or(0.0));
      jc.set("camber_rad", so.camber_rad);
      if (so.cleat) {
        Json cl = Json::object();
        cl.set("width_m", so.cleat->cleat.width);
        cl.set("height_m", so.cleat->cleat.height);
        jc.set("cleat", cl);
      }
      if (fetire::is_tangential_case(so.load_case))
        jc.set(so.load_case == fetire::StaticCase::kTorsion ? "turn_rad" : "travel_m", so.travel);
      jc.set("free_radius_m", c.static_summary.free_radius_m);
      Json steps = Json::array();
      for (const auto& r : c.static_summary.steps) {
        Json js = Json::object();
        js.set("stage", r.tangential ? "tangential" : "vertical");
        js.set("deflection_m", r.deflection_m);
        js.set("fx_n", r.force_n.x());
        js.set("fy_n", r.force_n.y());
        js.set("fz_n", r.force_n.z());
        js.set("mz_nm", r.moment_nm.z());
        js.set("displacement_m", r.displacement_m);
        js.set("rotation_rad", r.rotation_rad);
        js.set("footprint_length_m", r.footprint_length_m);
        js.set("footprint_width_m", r.footprint_width_m);
        js.set("newton_iterations", r.newton_iterations);
        steps.push(js);
      }
      jc.set("steps", steps);
    }
    if (!c.converged) jc.set("message", c.message);
    cases.push(jc);
  }
  j.set("cases", cases);
  // every derived figure with the case it came from
  Json figures = Json::array();
  auto figure = [&](const std::string& key, double value, double pressure, const std::string& from) {
    Json f = Json::object();
    f.set("quantity", key);
    f.set("value", value);
    f.set("pressure_pa", pressure);
    f.set("case", from);
    figures.push(f);
  };
  for (const auto& inf : s.inflations) {
    const fetire::CalcFigures f = fetire::calc_figures(p.design, s, inf.pressure_pa);
    figure("nominal_deflection_m", f.nominal_deflection_m, inf.pressure_pa, "flat");
    figure("vertical_stiffness_n_per_m", f.vertical_stiffness_n_m, inf.pressure_pa, "flat");
    figure("lateral_stiffness_n_per_m", f.lateral_stiffness_n_m, inf.pressure_pa, "lateral");
    figure("longitudinal_stiffness_n_per_m", f.longitudinal_stiffness_n_m, inf.pressure_pa, "longitudinal");
    figure("torsional_stiffness_nm_per_rad", f.torsional_stiffness_nm_rad, inf.pressure_pa, "torsion");
    figure("footprint_length_m", f.footprint_length_m, inf.pressure_pa, "lateral");
    figure("footprint_width_m", f.footprint_width_m, inf.pressure_pa, "lateral");
    if (const auto* m = s.find("modal", inf.pressure_pa))
      for (const auto& mode : m->modal_result.modes)
        if (!mode.name.empty()) {
          figure(mode.name + "_frequency_hz", mode.frequency_hz, inf.pressure_pa, "modal");
          figure(mode.name + "_damping_ratio", mode.damping_ratio, inf.pressure_pa, "modal");
        }
  }
  figure("rolling_circumference_m", data.geometry.rolling_circumference, p.design.operating.pressure_pa,
         "flat (assumed formula)");
  j.set("figures", figures);
  Json assumed = Json::array();
  for (const auto& a : data.provenance.assumed) assumed.push(Json(a));
  j.set("assumed", assumed);
  j.set("wall_time_s", s.wall_time_s);
  return j;
}

int run_calc(const ftire::app::CommonOptions& common, const DesignOptions& o, const RunCliOptions& ro) {
  // check the command line before any long work
  if (ro.output.empty()) throw ftire::UsageError("run: -o TIRE.yaml, the data file to write, is required");
  for (const std::string* f : {&ro.report, &o.json})
    if (!f->empty() && std::filesystem::path(*f).lexically_normal() ==
                           std::filesystem::path(ro.output).lexically_normal())
      throw ftire::InputError("--report/--json '" + *f + "' is also the data file -o");
  fetire::CalcCycleOptions co;
  co.threads = common.threads;
  co.vertical_steps = ro.steps;
  co.modes = ro.modes;
  if (!ro.second_pressure.empty()) {
    const ftire::QuantityParse q = ftire::parse_quantity(ro.second_pressure, ftire::Dimension::kPressure);
    if (!q.value_si || !(*q.value_si > 0.0) || !std::isfinite(*q.value_si))
      throw ftire::InputError("--second-pressure: expected a gauge pressure > 0 (a number in Pa or e.g. \"2.0 bar\"), "
                              "found '" + ro.second_pressure + "'");
    co.second_pressure_pa = *q.value_si;
  }
  if (!ro.camber.empty())
    co.camber_rad = parse_option_quantity("--camber", ro.camber, ftire::Dimension::kAngle, "6 deg", true);
  if (!ro.cleat.empty()) {
    const ftire::RoadSpec spec = ftire::read_road_spec_or_file(ro.cleat);
    if (!std::holds_alternative<ftire::CleatSpec>(spec))
      throw ftire::InputError("--cleat: expected a cleat (SPEC or road file of type cleat), found a road of type " + ftire::road_type_name(spec));
    co.cleat = std::get<ftire::CleatSpec>(spec);
  }
  const Problem p = build_problem(common, o);
  for (const std::string& f : {ro.output, ro.report, ro.compare_csv}) ftire::ensure_not_an_input(f, p.inputs);
  co.nominal_pressure_pa = p.design.operating.pressure_pa;
  if (ro.second_pressure.empty())
    co.second_pressure_pa = co.nominal_pressure_pa > 1e5 ? co.nominal_pressure_pa - 0.5e5 : 0.8 * co.nominal_pressure_pa;
  if (std::string e = co.Validate(); !e.empty()) throw ftire::InputError("run: " + e);
  fetire::CalcProvenance prov;
  prov.design_path = provenance_path(o.design);
  prov.design_sha256 = ftire::sha256_hex(ftire::read_text_file(o.design));
  prov.template_path = provenance_path(p.design.template_file);
  prov.template_sha256 = ftire::sha256_hex(ftire::read_text_file(p.design.template_file));
  prov.tool_version = ftire::kVersion;
  prov.date = today_utc();

  ftire::app::log(common, "run: FTire/calc at " + pressure_text(co.nominal_pressure_pa) + " and " +
                              pressure_text(co.second_pressure_pa) + ", " + std::to_string(co.threads) +
                              " threads; cleat " + format_display(co.cleat.cleat.width * 1e3, 4) + " x " +
                              format_display(co.cleat.cleat.height * 1e3, 4) + " mm, camber " +
                              format_display(co.camber_rad * 180.0 / std::numbers::pi, 4) + " deg");
  const fetire::CalcCycleSummary s = fetire::run_calc_cycle(
      p.design, *p.model, co, [&](const fetire::CalcCaseResult& c, int done, int total) {
        ftire::app::log(common, "  case " + std::to_string(done) + "/" + std::to_string(total) + ": " + c.name +
                                    " at " + format_display(c.pressure_pa / kPaPerBar, 4) + " bar " +
                                    (c.converged ? "converged" : "FAILED") + " in " + fixed(c.wall_time_s, 1) + " s" +
                                    (c.converged || c.required ? "" : " (optional: left out)"));
      });
  if (s.invalid_input) throw ftire::InputError("run: " + s.message);
  if (!s.converged()) throw ftire::NumericalError("run: " + s.message + "; no data file written");
  ftire::app::log(common, s.BriefReport());

  const ftire::TireData data = fetire::calc_tire_data(p.design, s, prov);
  std::vector<std::string> inputs = p.inputs;
  // FETire -> FTire: preprocess the data before anything is written; the internal data goes into
  // the file only when every target is met
  std::optional<ftire::PreprocessSummary> pre;
  std::optional<ftire::PreprocessedData> internal;
  if (!ro.no_preprocess) {
    ftire::TireDataFile mem;
    mem.basic = data;
    mem.basic_sha256 = ftire::tire_data_hash(ftire::format_basic_data(data));
    ftire::PreprocessOptions po;
    po.threads = std::max(1, common.threads);
    ftire::app::log(common, "preprocessing the FTire data (FETire -> FTire)");
    try {
      pre = ftire::preprocess_tire_data(mem, ro.output, po);
    } catch (const ftire::InputError& e) {
      // the FE tire's figures are consistent by construction: what preprocessing rejects is
      // outside what the ring model reproduces
      throw ftire::NumericalError(std::string("preprocessing the FETire data: ") + e.what() +
                                  "; no data file written");
    }
    ftire::app::log(common, pre->BriefReport());
    if (pre->ok()) internal = ftire::preprocessed_data_for(mem, *pre);
  }
  ftire::write_tire_data_file(ro.output, data, internal, inputs);
  // the strict loader must accept what was written
  (void)ftire::load_tire_data_file(ro.output);
  inputs.push_back(ro.output);
  if (!ro.report.empty())
    ftire::write_text_atomic(ro.report, calc_report(p, s, data, ro.output) + (pre ? "\n" + comparison_text(*pre) : ""),
                             inputs);
  if (!o.json.empty()) {
    Json j = calc_json(p, s, data, ro.output);
    if (pre) j.set("ftire_comparison", comparison_json(*pre));
    ftire::app::write_json(o.json, j, inputs);
  }
  if (pre && !ro.compare_csv.empty()) {
    ftire::write_file_atomic(ro.compare_csv, [&](std::ostream& os) {
      os << "key,unit,fitted,fetire,ftire,relative_difference\n";
      os.precision(10);
      for (const ftire::PreprocessTarget& x : pre->targets)
        os << x.key << "," << x.unit << "," << (x.fitted ? 1 : 0) << "," << x.target << "," << x.achieved << ","
           << x.relative_error << "\n";
    }, inputs);
  }

  // stdout: the figures a reader looks at first
  std::ostringstream out;
  out << "FTire/calc: " << p.design.size_text << " -> " << ro.output << " (" << s.dof << " DOF, "
      << fixed(s.wall_time_s, 1) << " s)\n";
  for (const auto& inf : s.inflations) {
    const fetire::CalcFigures f = fetire::calc_figures(p.design, s, inf.pressure_pa);
    out << "  " << format_display(inf.pressure_pa / kPaPerBar, 4) << " bar: cz " << fixed(1e-3 * f.vertical_stiffness_n_m, 1)
        << " N/mm, cy " << fixed(1e-3 * f.lateral_stiffness_n_m, 1) << " N/mm, cx "
        << fixed(1e-3 * f.longitudinal_stiffness_n_m, 1) << " N/mm";
    if (const auto* m = s.find("modal", inf.pressure_pa))
      for (const auto& mode : m->modal_result.modes)
        if (mode.name == "in_plane_rotation" || mode.name == "in_plane_translation")
          out << ", " << mode.name << " " << fixed(mode.frequency_hz, 1) << " Hz";
    out << "\n";
  }
  if (pre)
    out << "  FETire -> FTire: " << pre->BriefReport()
        << (pre->ok() ? "; internal data in the file\n" : "; NOT met: basic data only in the file\n");
  std::fputs(out.str().c_str(), stdout);
  if (pre && !pre->ok()) {
    std::ostringstream m;
    m << "run: the FTire model does not reproduce the FETire data (preprocessing: " << pre->message << "):";
    for (const ftire::PreprocessTarget& t : pre->targets) {
      if (!t.fitted || std::abs(t.relative_error) <= t.tolerance) continue;
      m << "\n  " << t.key << ": FETire " << format_display(t.target, 6) << " " << t.unit << ", FTire ";
      if (std::isfinite(t.achieved))  // else the reassessment's static path failed: its note says why
        m << format_display(t.achieved, 6) << " (" << fixed(100.0 * t.relative_error, 3) << " %)";
      else
        m << t.note;
    }
    m << "\nthe data file holds the basic data; the report lists every figure";
    throw ftire::NumericalError(m.str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "fetire-calc: the coarse-mesh FE tire (FETire) and the FTire/calc cycle.\n"
      "Builds the FE tire from a design (designs/<tire>/design.yaml and the class template it\n"
      "names), reports its make-up (info), computes its vibration modes (FETire/modal) and its static load\n"
      "cases (FETire/static), and runs the FTire/calc cycle that writes an FTire data file (run).\n"
      "Units: SI in all outputs (pressures gauge); axes: ISO 8855 / TYDEX C-axis system at the\n"
      "wheel centre, x forward, y left along the spin axis, z up.\n\n"
      "Sample runs:\n"
      "  fetire-calc info designs/205_55R16/design.yaml --json info.json\n"
      "  fetire-calc modal designs/205_55R16/design.yaml --pressure \"2.2 bar\" --json modal.json --vtk out/modal\n"
      "  fetire-calc static designs/205_55R16/design.yaml --case flat --deflection \"20 mm\" --json static.json\n"
      "  fetire-calc run designs/205_55R16/design.yaml -o tire.yaml --report calc.txt --json calc.json",
      "fetire-calc"};
  ftire::app::CommonOptions common;
  ftire::app::add_common_options(app, common);
  app.require_subcommand(1);

  DesignOptions design_opts;
  CLI::App* info = app.add_subcommand(
      "info",
      "Mesh size, DOF, node and element counts, per-region laminate A [N/m], B [N], D [N m], mass split and cavity "
      "volume of a design.\n"
      "Sample run: fetire-calc info designs/205_55R16/design.yaml --json info.json");
  add_design_options(info, design_opts);

  ModalCliOptions modal_opts;
  CLI::App* modal = app.add_subcommand(
      "modal",
      "FETire/modal: vibration modes of the inflated, unloaded tire on a fixed rim.\n"
      "Inflates under pressure control, then solves the lowest eigenpairs of the tangent at the inflated\n"
      "state (stress and pressure stiffness, adiabatic gas kappa = 1.4) with the lumped mass. Each mode is\n"
      "classified in-plane/out-of-plane (mirror symmetry about the centre plane) with its circumferential\n"
      "wave number n (Fourier power), named (in_plane_rotation, in_plane_translation,\n"
      "out_of_plane_translation, out_of_plane_rotation, in/out_of_plane_bending_n) and damped by the modal\n"
      "strain energy method. Degenerate pairs (n >= 1, sine and cosine shapes) are listed once with\n"
      "multiplicity 2, so N eigenpairs give fewer table rows. On a uniform circumferential mesh the\n"
      "unloaded tire is cyclically symmetric and the eigenproblem splits exactly into one small problem\n"
      "per circumferential wave number (--method).\n"
      "Sample run: fetire-calc modal designs/205_55R16/design.yaml --modes 30 --json modal.json");
  add_design_options(modal, design_opts);
  modal->add_option("--pressure", modal_opts.pressure,
                    "Inflation (gauge) pressure: a number in Pa or a unit string such as \"2.2 bar\", \"220 kPa\" "
                    "(default: the design's nominal)");
  modal->add_option("--modes", modal_opts.modes,
                    "Eigenpairs to compute; a degenerate pair counts twice and is listed once with multiplicity 2")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  modal->add_option("--vtk", modal_opts.vtk_dir,
                    "Folder (created if missing) for ParaView files: inflated.vtu, mode_NN.vtu and the collection "
                    "modes.pvd");
  modal->add_option("--method", modal_opts.method,
                    "How the eigenproblem (and the inflation) is solved: 'cyclic' by circumferential wave numbers "
                    "(one sector per wave; exact, needs a uniform circumferential mesh), 'lanczos' shift-invert "
                    "Lanczos with a CHOLMOD solve on the whole model (inflation likewise), 'auto' cyclic where the "
                    "mesh allows it, else Lanczos")
      ->check(CLI::IsMember({"auto", "cyclic", "lanczos"}))
      ->capture_default_str();

  StaticCliOptions static_opts;
  CLI::App* stat = app.add_subcommand(
      "static",
      "FETire/static: a static load case of the standing tire on a fixed rim against a road that is moved.\n"
      "Inflates under pressure control, fixes the gas amount (isothermal, kappa = 1), brings the road into contact\n"
      "and deflects in steps (--deflection: deflection control; --load or neither: load control to that force or to\n"
      "the design's nominal load). lateral, longitudinal and torsion then move the road along y or x, or turn it\n"
      "about its normal, from the loaded state at high friction (mu = 3, sticking). Cases: flat, cleat-transversal,\n"
      "cleat-longitudinal, camber-flat, camber-cleat (need --camber), lateral, longitudinal, torsion. The cleat\n"
      "cases take --cleat SPEC (default \"20x10\", 20 mm wide, 10 mm high; see docs/roads.md). A cleat whose top lies\n"
      "between two rows of tread nodes, which then touch down on its edges (a half cylinder, a steep trapezoid), may\n"
      "end in exit 3: shift it (\":x=3mm\") or refine the mesh (--n-circ); docs/fetire-static.md, \"Cleat edges\".\n"
      "Table per step: deflection, forces of the road on the tire and moments about the wheel centre (C-axis:\n"
      "x forward, y left, z up), road travel, contact area, footprint length and width, peak contact pressure.\n"
      "Sample run: fetire-calc static designs/205_55R16/design.yaml --case flat --deflection \"20 mm\" --json s.json");
  add_design_options(stat, design_opts);
  stat->add_option("--case", static_opts.load_case, "Load case (see above)")->required();
  stat->add_option("--pressure", static_opts.pressure,
                   "Inflation (gauge) pressure: Pa or a unit string such as \"2.2 bar\" (default: the design's nominal)");
  stat->add_option("--deflection", static_opts.deflection,
                   "Final deflection from first contact: m or e.g. \"20 mm\" (deflection control)");
  stat->add_option("--load", static_opts.load,
                   "Final vertical force Fz: N or e.g. \"4000 N\" (load control; default: the design's nominal load)");
  stat->add_option("--camber", static_opts.camber,
                   "Camber (ISO inclination, positive: top of the wheel to the right, -y): rad or e.g. \"4 deg\"");
  stat->add_option("--cleat", static_opts.cleat, "Cleat SPEC (e.g. \"20x10:profile=round:edge=3mm\") or road file");
  stat->add_option("--travel", static_opts.travel,
                   "Road travel of lateral/longitudinal (default \"10 mm\") or turn of torsion (default \"3 deg\")");
  stat->add_option("--steps", static_opts.steps, "Deflection steps")->check(CLI::Range(1, 1000))->capture_default_str();
  stat->add_option("--tangential-steps", static_opts.tangential_steps, "Steps of the tangential stage")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  stat->add_option("--csv", static_opts.csv, "Per-step table as CSV (header with units, SI)");
  stat->add_option("--vtk", static_opts.vtk_dir,
                   "Folder (created if missing) for ParaView files: inflated.vtu, step_NN.vtu with contact pressure "
                   "[Pa] as point data, and static.pvd");

  RunCliOptions run_opts;
  CLI::App* run = app.add_subcommand(
      "run",
      "FTire/calc: the cycle that writes an FTire data file from a design.\n"
      "At the design's nominal pressure and a second one (default nominal - 0.5 bar) it inflates the FE tire,\n"
      "computes its modes (named, with modal damping) and the static load cases: flat and camber-flat to 1.5x the\n"
      "nominal load, transversal and longitudinal cleat and camber-cleat to the nominal load (load control, one curve\n"
      "point per step), lateral, longitudinal and torsion at the nominal load (secant stiffness over 2 mm / 1 deg at\n"
      "mu = 3). The cases run in parallel (--threads, default: the hardware's). It writes the basic data (schema 1,\n"
      "SI) with geometry, mass, rim and tread from the design, modal and static data per pressure, and provenance\n"
      "(design and template sha256, what was assumed). Nothing is written unless every case converged (exit 3).\n"
      "Then it preprocesses that data (docs/ftire-preprocessing.md) and compares, in the report, the JSON\n"
      "(ftire_comparison) and --compare-csv, every FETire figure with the FTire model's: the fitted targets and the\n"
      "validation figures (other curve points, higher modes, tangential stiffnesses, footprint). The internal data\n"
      "is appended to the file when every target is met; otherwise the file holds the basic data and the run\n"
      "exits 3 naming the targets missed. --no-preprocess skips it.\n"
      "Sample run: fetire-calc run designs/205_55R16/design.yaml -o tire.yaml --report calc.txt --json calc.json");
  add_design_options(run, design_opts);
  run->add_option("-o,--output", run_opts.output, "FTire data file to write (YAML, schema version 1)")->required();
  run->add_option("--report", run_opts.report, "Text report: every case, every figure and the case it came from");
  run->add_flag("--no-preprocess", run_opts.no_preprocess,
                "Write the basic data only (default: preprocess it and compare FETire with FTire)");
  run->add_option("--compare-csv", run_opts.compare_csv,
                  "CSV of every figure: FETire (basic data) against the preprocessed FTire model");
  run->add_option("--second-pressure", run_opts.second_pressure,
                  "Second inflation (gauge) pressure: Pa or e.g. \"2.0 bar\" (default: nominal - 0.5 bar)");
  run->add_option("--cleat", run_opts.cleat,
                  "Cleat SPEC or road file of the cleat cases (default \"20x20\": 20 mm wide, 20 mm high, rectangular)");
  run->add_option("--camber", run_opts.camber, "Camber of camber-flat and camber-cleat: rad or e.g. \"6 deg\" (default)");
  run->add_option("--steps", run_opts.steps, "Vertical (load-control) steps per case, one curve point each")
      ->check(CLI::Range(5, 100))
      ->capture_default_str();
  run->add_option("--modes", run_opts.modes, "Eigenpairs of the modal case (pairs count twice)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();

  return ftire::app::run(app, argc, argv, [&]() -> int {
    if (app.got_subcommand(stat)) return run_static(common, design_opts, static_opts);
    if (app.got_subcommand(run)) {
      // --threads not given: every hardware thread
      if (app.get_option("--threads")->count() == 0)
        common.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
      return run_calc(common, design_opts, run_opts);
    }
    if (app.got_subcommand(info)) return run_info(common, design_opts);
    return run_modal(common, design_opts, modal_opts);
  });
}
