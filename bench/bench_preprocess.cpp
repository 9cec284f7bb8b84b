// FTire preprocessing benchmark (issue: FTire preprocessing; figures in docs/PERFORMANCE.md).
// Target: at most 2 s cold and 0.3 s warm-started from a nearby parameter set for the default
// tire; the seed says "some seconds". Data: tests/data/ftire/model_205_55R16.yaml (basic data the
// model reproduces exactly, two pressures; 100 belt segments, 10 contact lines, 2 mm spacing),
// preprocessed without the validation figures (as in a fit's inner loop), 2 threads for the
// Jacobian columns (wall time is the figure; CPU time counts both threads' work).
//   Cold:      from the closed-form ring estimates.
//   WarmNear:  from the internal data of a neighbour (the same tire 3 % stiffer radially, 5 %
//              stiffer in bending), the situation of one fit step; jacobians:1 also with its
//              Jacobians; reassess:1 with the targets evaluated again on the written data.
//   WarmSame:  from its own solution (a cached-hash miss after an unrelated edit).
//
// Sample run:
//   ./build/bench/bench_preprocess --benchmark_filter=Cold
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "ftire/preprocess.h"
#include "ftire/tire_data.h"

namespace {

const std::string kData = std::string(FTIRE_SOURCE_DIR) + "/tests/data/ftire/model_205_55R16.yaml";

// as a fit's inner loop sets them: no validation figures, the fitted targets reported from the
// solver's own evaluations (reassess = false, tested equal to the reassessment); reassess
// (argument `reassess`) adds one static evaluation per pressure
ftire::PreprocessOptions options(bool reassess = false) {
  ftire::PreprocessOptions o;
  o.validate = false;
  o.reassess = reassess;
  o.threads = 2;
  return o;
}

void run(benchmark::State& st, const ftire::TireDataFile& file, const ftire::PreprocessOptions& o) {
  int evaluations = 0, iterations = 0;
  for (auto _ : st) {
    const ftire::PreprocessSummary s = ftire::preprocess_tire_data(file, "bench", o);
    if (!s.ok()) throw std::runtime_error(s.BriefReport());
    evaluations = s.evaluations;
    iterations = s.iterations;
  }
  st.counters["evaluations"] = evaluations;
  st.counters["iterations"] = iterations;
}

void BM_PreprocessCold(benchmark::State& st) {
  run(st, ftire::load_tire_data_file(kData), options(st.range(0) == 1));
}

// the neighbour: scale the vertical forces and frequencies of the data by what 3 % more radial
// stiffness gives (computed once by the model), preprocessed from the original's solution
void BM_PreprocessWarmNear(benchmark::State& st) {
  const ftire::TireDataFile file = ftire::load_tire_data_file(kData);
  const ftire::PreprocessSummary first = ftire::preprocess_tire_data(file, "bench", options());
  ftire::TireDataFile truth2 = file;
  truth2.preprocessed = ftire::preprocessed_data_for(file, first);
  for (ftire::InternalValue& v : truth2.preprocessed->internal) {
    if (v.name == "belt_radial_stiffness_n_m2") v.values[0] *= 1.03;
    if (v.name == "belt_in_plane_bending_stiffness_n_m2") v.values[0] *= 1.05;
  }
  ftire::ModelDataRequest rq;
  rq.pressures = {2.5e5, 2.0e5};
  rq.deflections = file.basic.static_data[0].flat->deflection;
  ftire::TireDataFile near;
  near.basic = ftire::model_basic_data(truth2, "bench", rq);
  ftire::PreprocessOptions o = options(st.range(1) == 1);
  o.warm_start = first.internal;
  if (st.range(0) == 1) o.warm_jacobians = first.jacobians;
  run(st, near, o);
}

void BM_PreprocessWarmSame(benchmark::State& st) {
  const ftire::TireDataFile file = ftire::load_tire_data_file(kData);
  ftire::PreprocessOptions o = options();
  o.warm_start = ftire::preprocess_tire_data(file, "bench", options()).internal;
  run(st, file, o);
}

}  // namespace

BENCHMARK(BM_PreprocessCold)->ArgName("reassess")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
// jacobians 1: also the first solve's Jacobians (PreprocessOptions::warm_jacobians)
BENCHMARK(BM_PreprocessWarmNear)
    ->ArgNames({"jacobians", "reassess"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK(BM_PreprocessWarmSame)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

BENCHMARK_MAIN();
