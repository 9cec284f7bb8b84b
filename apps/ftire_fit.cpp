// ftire-fit: FTire/fit. Least-squares identification of FTire basic data from cleat-test
// measurements (TYDEX or CSV), stage by stage as a fit plan says (docs/ftire-fit.md).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "app.h"
#include "ftire/atomic_file.h"
#include "ftire/csv.h"
#include "ftire/error.h"
#include "ftire/fit.h"
#include "ftire/measurement.h"
#include "ftire/preprocess.h"
#include "ftire/sha256.h"
#include "ftire/tire_data.h"
#include "ftire/version.h"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_interrupt(int) { g_stop = true; }

struct FitCli {
  std::string tire, plan, output, report, json, csv_dir;
  std::vector<std::string> measurements;
};

// One CSV per test: time, then measured and simulated of every compared channel (NaN where a
// channel has no sample at that time).
void write_test_csvs(const std::string& dir, const ftire::FitSummary& s, const std::vector<std::string>& inputs) {
  std::filesystem::create_directories(dir);
  for (const ftire::FitTestResult& t : s.tests) {
    std::map<double, std::size_t> rows;
    for (const ftire::FitChannelResult& c : t.channels)
      for (double x : c.time_s) rows.emplace(x, 0);
    std::size_t k = 0;
    for (auto& [time, row] : rows) row = k++;
    std::vector<ftire::CsvColumn> cols;
    ftire::CsvColumn time{"time", "s", {}};
    for (const auto& [x, row] : rows) time.values.push_back(x);
    cols.push_back(std::move(time));
    for (const ftire::FitChannelResult& c : t.channels) {
      const std::string unit = static_cast<int>(c.quantity) < 3 ? "N" : "N m";
      ftire::CsvColumn m{std::string(ftire::to_string(c.quantity)) + "_measured", unit,
                         std::vector<double>(rows.size(), std::nan(""))};
      ftire::CsvColumn si{std::string(ftire::to_string(c.quantity)) + "_simulated", unit,
                          std::vector<double>(rows.size(), std::nan(""))};
      for (std::size_t i = 0; i < c.time_s.size(); ++i) {
        m.values[rows[c.time_s[i]]] = c.measured[i];
        si.values[rows[c.time_s[i]]] = c.simulated[i];
      }
      cols.push_back(std::move(m));
      cols.push_back(std::move(si));
    }
    const std::string path = (std::filesystem::path(dir) / (std::filesystem::path(t.file).stem().string() + ".fit.csv")).string();
    ftire::write_file_atomic(path, [&](std::ostream& os) { ftire::write_csv(os, cols); }, inputs);
  }
}

int run_fit_command(const ftire::app::CommonOptions& common, const FitCli& c) {
  std::vector<std::string> inputs = {c.tire, c.plan};
  for (const std::string& m : c.measurements) inputs.push_back(m);
  for (const std::string& out : {c.output, c.report, c.json})
    if (!out.empty()) ftire::ensure_not_an_input(out, inputs);
  const ftire::TireDataFile base = ftire::load_tire_data_file(c.tire);
  const ftire::FitPlan plan = ftire::load_fit_plan(c.plan, base.basic);
  std::vector<ftire::CleatMeasurement> meas;
  for (const std::string& m : c.measurements) meas.push_back(ftire::load_cleat_measurement(m));
  if (meas.empty()) throw ftire::InputError("--measurements: expected at least one file");

  std::signal(SIGINT, on_interrupt);
  ftire::FitOptions fo;
  fo.threads = common.threads;
  fo.stop = &g_stop;
  if (!common.quiet) fo.progress = [](const std::string& s) { std::cerr << "ftire-fit: " << s << "\n"; };
  const ftire::FitSummary s = ftire::run_fit(base, plan, meas, fo);
  std::signal(SIGINT, SIG_DFL);
  if (!s.ok) throw ftire::NumericalError("ftire-fit: " + s.message);

  // the fitted data file: provenance, then the internal data at the file's own discretization
  ftire::TireData fitted = s.fitted;
  ftire::Provenance& p = fitted.provenance;
  p.tool = "ftire-fit";
  p.version = ftire::kVersion;
  p.date = ftire::app::today_utc();
  // the hashes taken when the files were read (a CSV measurement's covers its sidecar too)
  p.inputs = {{c.tire, ftire::sha256_hex(ftire::read_text_file(c.tire))}, {c.plan, plan.sha256}};
  for (const ftire::CleatMeasurement& m : meas) p.inputs.push_back({m.path, m.sha256});
  std::string notes = std::string(s.complete ? "Fitted" : "INCOMPLETE fit (stopped early; best result so far)") +
                      " by ftire-fit from " + c.tire + " with the plan " + c.plan + " against " +
                      std::to_string(meas.size()) + " cleat tests: cost " + ftire::format_display(s.cost_initial) +
                      " -> " + ftire::format_display(s.cost_final) + " in " + std::to_string(s.evaluations) +
                      " evaluations. Fitted items:";
  for (const ftire::FitParameterResult& r : s.parameters)
    notes += " " + r.key + (r.scale ? " (factor " : " (") + ftire::format_display(r.fitted) + ")";
  notes += ".";
  p.notes = notes;
  ftire::PreprocessOptions po;
  po.threads = common.threads;
  ftire::TireDataFile ff;
  ff.basic = fitted;
  ff.basic_sha256 = ftire::tire_data_hash(ftire::format_basic_data(fitted));
  const ftire::PreprocessSummary ps = ftire::preprocess_tire_data(ff, c.output, po);

  const std::string report = s.Report();
  if (!c.report.empty()) ftire::write_text_atomic(c.report, report, inputs);
  else std::fputs(report.c_str(), stdout);
  if (!c.json.empty()) {
    ftire::Json j = s.ToJson();
    j.set("fitted_file", c.output);
    j.set("plan", c.plan);
    j.set("preprocessing", ftire::to_string(ps.termination));
    ftire::app::write_json(c.json, j, inputs);
  }
  if (!c.csv_dir.empty()) write_test_csvs(c.csv_dir, s, inputs);
  if (!ps.ok()) {
    ftire::write_tire_data_file(c.output, fitted, std::nullopt, inputs);
    throw ftire::NumericalError("ftire-fit: the fitted basic data was written to " + c.output +
                                " without internal data: its preprocessing at the file's discretization did not "
                                "converge (" + ps.message + ")");
  }
  ftire::write_tire_data_file(c.output, fitted, ftire::preprocessed_data_for(ff, ps), inputs);
  ftire::app::log(common, "ftire-fit: wrote " + c.output + (s.complete ? "" : " (INCOMPLETE)"));
  return s.complete ? 0 : 130;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "ftire-fit: FTire/fit. Least-squares identification of FTire basic data (the items a fit plan names:\n"
      "modal frequencies and damping ratios, static force-deflection tables as factors, tread and friction\n"
      "values) from fixed-axle cleat tests. Each evaluation preprocesses the candidate data and simulates\n"
      "every test; residuals are the measured minus simulated channels over the plan's windows with a\n"
      "per-test offset and drift removed, normalized by the measured channel's std. Ceres (LM, dogleg) or\n"
      "NLopt (BOBYQA, Sbplx, CRS2, DIRECT-L, MLSL) per stage. Writes the fitted data file (with provenance\n"
      "and internal data), a report (stdout or --report), JSON, and measured-vs-simulated CSV per test.\n"
      "Ctrl-C stops and writes the best result so far, marked INCOMPLETE (exit code 130).\n"
      "Sample run: ftire-fit designs/205_55R16/measurements/start.yaml --plan designs/205_55R16/fit.yaml\n"
      "  --measurements designs/205_55R16/measurements/*.tdx -o fitted.yaml --json fit.json",
      "ftire-fit"};
  ftire::app::CommonOptions common;
  ftire::app::add_common_options(app, common);
  FitCli c;
  app.add_option("TIRE", c.tire, "Tire data file to start from (its basic data)")->required();
  app.add_option("--plan", c.plan, "Fit plan (YAML, docs/ftire-fit.md)")->required();
  app.add_option("--measurements", c.measurements, "Cleat-test files: TYDEX, or CSV with a YAML sidecar")
      ->required()
      ->expected(1, -1);
  app.add_option("-o,--output", c.output, "Fitted tire data file to write")->required();
  app.add_option("--report", c.report, "Write the text report here (default: stdout)");
  app.add_option("--json", c.json, "Write the JSON summary here");
  app.add_option("--csv", c.csv_dir, "Directory for measured-vs-simulated CSV files, one per test");
  return ftire::app::run(app, argc, argv, [&]() -> int { return run_fit_command(common, c); });
}
