// FETire/static benchmark (DESIGN.md section 10; figures in docs/PERFORMANCE.md): one flat load
// case of the default design (designs/205_55R16) on its default 72 x 25 mesh, from the reference
// state: inflation to the design pressure, then 10 deflection steps to 20 mm (Newton with the
// Uzawa contact loop). Target: 3 s on one core. The model is built once, outside the timing.
// Counters: Newton iterations of the load case, DOF.
//
// Sample run:
//   ./build/bench/bench_fetire_static --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "fetire/fe_model.h"
#include "fetire/inflation.h"
#include "fetire/mesh.h"
#include "fetire/static_analysis.h"
#include "fetire/tire_design.h"

namespace {

void BM_StaticFlat10Steps(benchmark::State& st) {
  static const fetire::TireDesign design =
      fetire::load_tire_design(std::string(FTIRE_SOURCE_DIR) + "/designs/205_55R16/design.yaml");
  static const fetire::FeModel model(design, fetire::build_mesh(design));
  fetire::StaticOptions o;
  o.load_case = fetire::StaticCase::kFlat;
  o.deflection_m = 0.020;
  o.steps = 10;
  o.inflation.pressure_pa = design.operating.pressure_pa;
  int iterations = 0, factorizations = 0, cg = 0;
  for (auto _ : st) {
    const fetire::StaticSummary s = fetire::static_analysis(design, model, o);
    if (!s.converged()) throw std::runtime_error("benchmark: " + s.BriefReport());
    iterations = s.newton_iterations + s.inflation.newton_iterations;
    factorizations = s.factorizations + s.inflation.factorizations;
    cg = s.cg_iterations;
    benchmark::DoNotOptimize(s.steps.back().force_n);
  }
  st.counters["newton_iterations"] = iterations;
  st.counters["factorizations"] = factorizations;
  st.counters["cg_iterations"] = cg;
  st.counters["dof"] = model.dof();
}
BENCHMARK(BM_StaticFlat10Steps)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
