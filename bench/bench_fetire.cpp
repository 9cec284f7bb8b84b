// FETire benchmarks (DESIGN.md section 10; figures in docs/PERFORMANCE.md): inflation to the
// design pressure, the first 30 modes of the inflated tire, and one tangent assembly, each on
// the default design (designs/205_55R16) at three mesh sizes so that the growth of the cost
// with the DOF count shows.
//
// Sample run:
//   ./build/bench/bench_fetire --benchmark_filter=BM_Modal30 --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <stdexcept>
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

// models and inflated states are built once per mesh size and shared between benchmarks
struct Fixture {
  std::unique_ptr<fetire::FeModel> model;
  fetire::InflatedState inflated;
  fetire::InflationOptions inflation;
};

Fixture& fixture(int n_circ, int n_mer) {
  static std::map<std::pair<int, int>, Fixture> cache;
  Fixture& f = cache[{n_circ, n_mer}];
  if (!f.model) {
    const fetire::TireDesign& design = default_design();
    fetire::MeshSettings settings = design.mesh;
    settings.n_circ = n_circ;
    settings.n_mer = n_mer;
    f.model = std::make_unique<fetire::FeModel>(design, fetire::build_mesh(design, settings));
    f.inflation.pressure_pa = design.operating.pressure_pa;
    const auto s = fetire::inflate(*f.model, f.inflation, f.inflated);
    if (!s.converged()) throw std::runtime_error("benchmark fixture: " + s.BriefReport());
  }
  return f;
}

// the mesh sizes: coarse, the design's default 72 x 25, and fine (about 20000 DOF)
void mesh_sizes(benchmark::internal::Benchmark* b) {
  b->Args({48, 17})->Args({72, 25})->Args({88, 31});
  b->ArgNames({"n_circ", "n_mer"});
  b->Unit(benchmark::kMillisecond);
}

// the same three DOF counts by circumferential refinement alone (the cross-section's 25 rows
// kept): a tire mesh is refined around to resolve the contact patch and higher wave numbers
void circumferential_sizes(benchmark::internal::Benchmark* b) {
  b->Args({36, 25})->Args({72, 25})->Args({120, 25});
  b->ArgNames({"n_circ", "n_mer"});
  b->Unit(benchmark::kMillisecond);
}

// inflation from the reference to the design pressure (Newton with pressure increments)
void BM_Inflate(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
  fetire::InflationSummary s;
  for (auto _ : st) {
    fetire::InflatedState state;
    s = fetire::inflate(*f.model, f.inflation, state);
    benchmark::DoNotOptimize(state.volume_m3);
  }
  if (!s.converged()) st.SkipWithError(s.BriefReport().c_str());
  st.counters["DOF"] = f.model->dof();
  st.counters["increments"] = static_cast<double>(s.steps.size());
  st.counters["newton_iterations"] = s.newton_iterations;
  st.counters["factorizations"] = s.factorizations;
}
BENCHMARK(BM_Inflate)->Apply(mesh_sizes)->Apply(circumferential_sizes);

// the first 30 eigenpairs at the inflated state by `method`: tangent, eigensolution,
// classification and modal damping
void modal30(benchmark::State& st, fetire::ModalMethod method) {
  Fixture& f = fixture(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
  fetire::ModalAnalysisOptions opt;
  opt.modes = 30;
  opt.method = method;
  fetire::ModalAnalysisResult r;
  for (auto _ : st) {
    r = fetire::modal_analysis(*f.model, f.inflated, opt);
    benchmark::DoNotOptimize(r.modes.data());
  }
  if (!r.converged()) st.SkipWithError(r.message.c_str());
  st.counters["DOF"] = f.model->dof();
  st.counters["f1_hz"] = r.modes.empty() ? 0.0 : r.modes.front().frequency_hz;
}

// the default choice: the wave-number reduction (these meshes are cyclically symmetric)
void BM_Modal30(benchmark::State& st) { modal30(st, fetire::ModalMethod::kAuto); }
BENCHMARK(BM_Modal30)->Apply(mesh_sizes)->Apply(circumferential_sizes);

// shift-invert Lanczos on the whole model (the path of a graded mesh, and the method before
// the wave-number reduction)
void BM_Modal30Lanczos(benchmark::State& st) { modal30(st, fetire::ModalMethod::kLanczos); }
BENCHMARK(BM_Modal30Lanczos)->Apply(mesh_sizes)->Apply(circumferential_sizes);

// one evaluation of internal force and tangent at the inflated state, as triplets made into a
// sparse matrix
void BM_AssembleTangent(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
  const Eigen::VectorXd x = f.model->positions(f.inflated.u);
  fetire::InternalEvaluation ev;
  fetire::SparseMatrix K(f.model->dof(), f.model->dof());
  for (auto _ : st) {
    f.model->evaluate_internal(x, true, ev);
    K.setFromTriplets(ev.tangent.begin(), ev.tangent.end());
    benchmark::DoNotOptimize(K.valuePtr());
  }
  st.counters["DOF"] = f.model->dof();
  st.counters["nnz_lower"] = static_cast<double>(K.nonZeros());
}
BENCHMARK(BM_AssembleTangent)->Apply(mesh_sizes);

// the same tangent written into the model's fixed pattern (what the Newton and modal solvers use)
void BM_AssembleTangentFixedPattern(benchmark::State& st) {
  Fixture& f = fixture(static_cast<int>(st.range(0)), static_cast<int>(st.range(1)));
  const Eigen::VectorXd x = f.model->positions(f.inflated.u);
  fetire::InternalEvaluation ev;
  fetire::SparseMatrix K;
  for (auto _ : st) {
    f.model->assemble_tangent(x, K, &ev);
    benchmark::DoNotOptimize(K.valuePtr());
  }
  st.counters["DOF"] = f.model->dof();
  st.counters["nnz_lower"] = static_cast<double>(K.nonZeros());
}
BENCHMARK(BM_AssembleTangentFixedPattern)->Apply(mesh_sizes);

}  // namespace

BENCHMARK_MAIN();
