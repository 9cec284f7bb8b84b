// FTire cleat benchmark (issue: FTire performance; figures in docs/PERFORMANCE.md): the default
// tire (designs/205_55R16/ftire.yaml, hand-parameterized internal data) preloaded to 4000 N,
// axle held, rolling at 60 km/h over a 20 x 20 mm rectangular cleat on a flat road, 0.5 ms steps
// with the 1 deg substep rule (2 substeps per step at this speed), every substep counted.
// Arguments: belt segments, circumferential contact spacing [0.1 mm], 10 contact lines across
// the tread. The timed part is the rolling run of 50 ms (the static preload is outside); the
// real-time factor is CPU time / simulated time (seed: about 3 at 80 segments, 1 mm; target 0.5).
//
// Sample run:
//   ./build/bench/bench_ftire_cleat --benchmark_filter='/80/10'
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>

#include "ftire/ftire_rigs.h"
#include "ftire/tire_data.h"

namespace {

void BM_Cleat60(benchmark::State& st) {
  ftire::TireDataFile file =
      ftire::load_tire_data_file(std::string(FTIRE_SOURCE_DIR) + "/designs/205_55R16/ftire.yaml");
  file.basic.discretization.belt_segments = static_cast<int>(st.range(0));
  file.basic.discretization.contact_spacing = 1e-4 * static_cast<double>(st.range(1));
  file.basic.discretization.contact_lines = 10;
  const auto model = ftire::load_ftire_model(file, "bench");
  ftire::CleatTestOptions o;
  o.speed = 60.0 / 3.6;
  o.load_n = 4000.0;
  o.cleat = ftire::parse_cleat_spec("20x20");
  o.pressure = file.basic.operating.nominal_pressure;
  o.rolling_radius_m = file.basic.geometry.rolling_circumference / (2.0 * 3.14159265358979323846);
  // the cleat is reached after 0.25 m (15 ms); 50 ms covers the impact and the first decay
  o.lead_in_m = 0.25;
  o.duration_s = 0.05;
  double rtf = 0.0;
  long substeps = 0;
  for (auto _ : st) {
    const ftire::CleatTestResult r = ftire::run_cleat_test(*model, o);
    if (!r.converged) throw std::runtime_error("benchmark: " + r.message);
    rtf = r.real_time_factor();
    substeps = r.substeps;
    st.SetIterationTime(r.cpu_time_s);
  }
  st.counters["real_time_factor"] = rtf;
  st.counters["substeps"] = static_cast<double>(substeps);
  st.counters["contact_elements"] = model->tread().element_count();
}
BENCHMARK(BM_Cleat60)
    ->ArgsProduct({{80, 120, 200}, {40, 20, 10}})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
