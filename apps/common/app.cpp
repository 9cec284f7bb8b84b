#include "app.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>

#include <glog/logging.h>

#include "ftire/atomic_file.h"
#include "ftire/version.h"

namespace ftire::app {

namespace {
class NotImplemented : public UsageError {
 public:
  using UsageError::UsageError;
};
}  // namespace

void add_common_options(CLI::App& app, CommonOptions& options) {
  app.set_version_flag("--version", std::string(app.get_name()) + " " + kVersion);
  app.add_flag("-q,--quiet", options.quiet, "No progress or log lines on stderr");
  app.add_flag("-v,--verbose", options.verbose, "More log lines on stderr");
  app.add_option("--threads", options.threads, "Worker threads for work that parallelizes")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
}

void not_implemented(const std::string& what) {
  throw NotImplemented(what + " is not implemented yet");
}

void log(const CommonOptions& options, const std::string& line) {
  if (!options.quiet) std::cerr << line << "\n";
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string today_utc() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[16];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
  return buf;
}

std::string fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

std::string pad_left(const std::string& s, size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}
std::string pad_right(const std::string& s, size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

double parse_option_quantity(const std::string& option, const std::string& text, Dimension d,
                             const std::string& example, bool allow_negative) {
  const QuantityParse q = parse_quantity(text, d);
  if (!q.value_si)
    throw InputError(option + ": expected a " + dimension_name(d) + " (a number in " + si_unit(d) +
                     " or e.g. \"" + example + "\"), found '" + text + "' (" + q.error + ")");
  const double v = *q.value_si;
  if (!std::isfinite(v) || (allow_negative ? false : !(v > 0.0)))
    throw InputError(option + ": expected a " + std::string(dimension_name(d)) + " > 0, found '" +
                     text + "'");
  return v;
}

double parse_pressure(const std::string& text) {
  const QuantityParse q = parse_quantity(text, Dimension::kPressure);
  if (!q.value_si)
    throw InputError("--pressure: expected a gauge pressure (a number in Pa or e.g. \"2.5 bar\"), found '" +
                     text + "' (" + q.error + ")");
  if (!(*q.value_si > 0.0) || !std::isfinite(*q.value_si))
    throw InputError("--pressure: expected a gauge pressure > 0, found '" + text + "'");
  return *q.value_si;
}

std::string pressure_text(double p_pa) {
  return format_display(p_pa / 1e5, 4) + " bar (" + format_display(p_pa, 6) + " Pa gauge)";
}

void write_json(const std::string& path, const Json& json, const std::vector<std::string>& inputs) {
  if (path.empty()) return;
  write_text_atomic(path, json.dump(), inputs);
}

int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  const std::string name = app.get_name();
  // Ceres logs through glog to stderr ("Terminating: Residual and Jacobian evaluation failed"
  // when a preprocessing or fit step is rejected); every caller reports the solver's
  // termination itself, in words, so glog stays silent below FATAL
  FLAGS_minloglevel = google::GLOG_FATAL;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << name << ": usage error: " << e.what() << "\n"
              << "Run '" << name << " --help' for the commands and options.\n";
    return static_cast<int>(ExitCode::kUsage);
  }
  try {
    return body();
  } catch (const NotImplemented& e) {
    std::cerr << name << ": " << e.what() << " (exit 2)\n";
    return static_cast<int>(ExitCode::kUsage);
  } catch (const UsageError& e) {
    std::cerr << name << ": usage error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kUsage);
  } catch (const InputError& e) {
    std::cerr << name << ": invalid input: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kInvalidInput);
  } catch (const NumericalError& e) {
    std::cerr << name << ": numerical failure: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kNumerical);
  } catch (const std::exception& e) {
    // anything else is a defect of ours, not of the input: say so plainly
    std::cerr << name << ": internal error: " << e.what() << "\n";
    return 4;
  }
}

}  // namespace ftire::app
