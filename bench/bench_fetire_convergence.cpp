// FETire mesh convergence of the modal frequencies (docs/fetire-model.md, "Meridional
// discretization"): the default design (designs/205_55R16) inflated to its nominal pressure on
// a fixed rim, 30 eigenpairs, the first 8 named mode families on a ladder of meshes. Each mesh
// is one benchmark (inflation + modal solve, timed once); the frequencies are counters, and
// after the runs a table gives each mesh's frequencies and their change against the design's
// default mesh and the mesh twice as fine in both directions (the criterion: < 2 %).
//
// Sample run (about 6 s on 2 cores since the modes by wave number; the 144 x 97 mesh the longest):
//   ./build/bench/bench_fetire_convergence
//   ./build/bench/bench_fetire_convergence --benchmark_filter='/72/'
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "fetire/fe_model.h"
#include "fetire/inflation.h"
#include "fetire/mesh.h"
#include "fetire/modal_analysis.h"
#include "fetire/tire_design.h"

namespace {

const fetire::TireDesign& default_design() {
  static const fetire::TireDesign design =
      fetire::load_tire_design(std::string(FTIRE_SOURCE_DIR) + "/designs/205_55R16/design.yaml");
  return design;
}

// the first 8 mode families of the default design, lowest first
constexpr const char* kModes[] = {"out_of_plane_translation", "out_of_plane_rotation", "in_plane_rotation",
                                  "in_plane_translation",     "out_of_plane_bending_2", "in_plane_bending_2",
                                  "in_plane_bending_3",       "out_of_plane_bending_3"};

struct Row {
  int dof = 0;
  double inflate_s = 0.0, modal_s = 0.0;
  std::map<std::string, double> hz;  // first mode of each name
};
std::map<std::pair<int, int>, Row>& rows() {
  static std::map<std::pair<int, int>, Row> r;
  return r;
}

void BM_ModalConvergence(benchmark::State& st) {
  const fetire::TireDesign& design = default_design();
  fetire::MeshSettings settings = design.mesh;
  settings.n_circ = static_cast<int>(st.range(0));
  settings.n_mer = static_cast<int>(st.range(1));
  Row row;
  for (auto _ : st) {
    using clock = std::chrono::steady_clock;
    const fetire::FeModel model(design, fetire::build_mesh(design, settings));
    fetire::InflationOptions io;
    io.pressure_pa = design.operating.pressure_pa;
    fetire::InflatedState inflated;
    const auto t0 = clock::now();
    const auto s = fetire::inflate(model, io, inflated);
    const auto t1 = clock::now();
    if (!s.converged()) throw std::runtime_error("inflation: " + s.BriefReport());
    fetire::ModalAnalysisOptions mo;
    mo.modes = 30;
    const auto r = fetire::modal_analysis(model, inflated, mo);
    const auto t2 = clock::now();
    if (!r.converged()) throw std::runtime_error("modal: " + r.message);
    row.dof = model.dof();
    row.inflate_s = std::chrono::duration<double>(t1 - t0).count();
    row.modal_s = std::chrono::duration<double>(t2 - t1).count();
    for (const auto& m : r.modes)
      if (!m.name.empty()) row.hz.emplace(m.name, m.frequency_hz);
  }
  st.counters["dof"] = row.dof;
  st.counters["inflate_s"] = row.inflate_s;
  st.counters["modal_s"] = row.modal_s;
  rows()[{settings.n_circ, settings.n_mer}] = row;
}

// the default 72 x 25 with its meridional, circumferential and double refinements, the
// candidate defaults 72 x 33 and 72 x 37 with theirs, and 144 x 97 (both doubled twice)
BENCHMARK(BM_ModalConvergence)
    ->ArgNames({"n_circ", "n_mer"})
    ->Args({72, 25})
    ->Args({72, 49})
    ->Args({144, 25})
    ->Args({144, 49})
    ->Args({72, 33})
    ->Args({144, 65})
    ->Args({72, 37})
    ->Args({144, 73})
    ->Args({144, 97})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

double frequency(const Row& r, const char* name) {
  const auto it = r.hz.find(name);
  return it == r.hz.end() ? std::nan("") : it->second;
}

void print_table() {
  const auto& all = rows();
  if (all.empty()) return;
  std::printf("\nnamed-mode frequencies [Hz] (205/55 R16, nominal pressure, fixed rim, 30 eigenpairs)\n");
  std::printf("%-26s", "mesh (n_circ x n_mer)");
  for (const auto& [mesh, row] : all) std::printf(" %9s", (std::to_string(mesh.first) + "x" + std::to_string(mesh.second)).c_str());
  std::printf("\n%-26s", "DOF");
  for (const auto& [mesh, row] : all) std::printf(" %9d", row.dof);
  std::printf("\n%-26s", "inflation + modal [s]");
  for (const auto& [mesh, row] : all) std::printf(" %9.1f", row.inflate_s + row.modal_s);
  std::printf("\n");
  for (const char* name : kModes) {
    std::printf("%-26s", name);
    for (const auto& [mesh, row] : all) std::printf(" %9.2f", frequency(row, name));
    std::printf("\n");
  }
  // the criterion: each mesh against the one twice as fine in both directions, where present
  std::printf("\nchange to the mesh twice as fine in both directions [%%]\n");
  for (const auto& [mesh, row] : all) {
    const auto fine = all.find({2 * mesh.first, 2 * mesh.second - 1});
    if (fine == all.end()) continue;
    double worst = 0.0;
    std::printf("%3dx%-3d -> %3dx%-3d:", mesh.first, mesh.second, fine->first.first, fine->first.second);
    for (const char* name : kModes) {
      const double c = 100.0 * (frequency(fine->second, name) / frequency(row, name) - 1.0);
      worst = std::max(worst, std::abs(c));
      std::printf(" %+6.2f", c);
    }
    std::printf("   max |change| %.2f %%\n", worst);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_table();
  return 0;
}
