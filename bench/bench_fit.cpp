// FTire/fit benchmark (issue: ftire-fit; figures in docs/PERFORMANCE.md).
// Target: the shipped fit (designs/205_55R16/fit.yaml: 8 cleat tests) in at most 10 min on
// 2 cores, multi-starts included. The seed: at least 100 min for 1000 evaluations x 10 tests.
//   Evaluation: one objective evaluation of the shipped data (the start point: preprocessing
//               kept from the start file's internal data, 8 cleat tests in parallel on
//               2 threads), run as a fit of one item limited to one evaluation, which also
//               computes the initial and final report evaluations and a 1-column Jacobian;
//               the counter `per_evaluation_s` is wall time / evaluations.
//   ShippedFit: the whole shipped plan (minutes; run it on purpose).
//
// Sample run:
//   ./build/bench/bench_fit --benchmark_filter=Evaluation
#include <benchmark/benchmark.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "ftire/atomic_file.h"
#include "ftire/fit.h"
#include "ftire/measurement.h"
#include "ftire/tire_data.h"

namespace {

const std::string kDir = std::string(FTIRE_SOURCE_DIR) + "/designs/205_55R16/";

std::vector<ftire::CleatMeasurement> measurements() {
  std::vector<ftire::CleatMeasurement> m;
  for (const auto& e : std::filesystem::directory_iterator(kDir + "measurements"))
    if (e.path().extension() == ".tdx") m.push_back(ftire::load_cleat_measurement(e.path().string()));
  return m;
}

void run(benchmark::State& st, const std::string& plan_path) {
  const ftire::TireDataFile start = ftire::load_tire_data_file(kDir + "measurements/start.yaml");
  const ftire::FitPlan plan = ftire::load_fit_plan(plan_path, start.basic);
  const auto meas = measurements();
  ftire::FitOptions o;
  o.threads = 2;
  ftire::FitSummary s;
  for (auto _ : st) {
    s = ftire::run_fit(start, plan, meas, o);
    if (!s.ok) throw std::runtime_error(s.message);
  }
  st.counters["evaluations"] = s.evaluations;
  st.counters["per_evaluation_s"] = s.evaluations ? s.wall_time_s / s.evaluations : 0.0;
  st.counters["preprocess_thread_s"] = s.preprocess_time_s;
  st.counters["simulation_thread_s"] = s.simulation_time_s;
  st.counters["cost_final"] = s.cost_final;
}

void BM_FitEvaluation(benchmark::State& st) {
  const std::string plan = (std::filesystem::temp_directory_path() / "bench_fit_one.yaml").string();
  ftire::write_text_atomic(plan,
                           "fit_plan: 1\nchannels: {fx: 1, fz: 1}\nwindow: {from: -20 ms, to: 110 ms}\n"
                           "stages:\n  - max_evaluations: 1\n    parameters:\n"
                           "      - {key: 'modal[0].modes.in_plane_rotation.frequency', bounds: [32 Hz, 50 Hz]}\n");
  run(st, plan);
}

void BM_ShippedFit(benchmark::State& st) { run(st, kDir + "fit.yaml"); }

}  // namespace

BENCHMARK(BM_FitEvaluation)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_ShippedFit)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
