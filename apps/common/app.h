#pragma once
// What every command shares: --quiet/--verbose/--threads/--version, progress and log lines on
// stderr, and the one place where failures become exit codes (DESIGN.md section 3):
// 0 success, 1 invalid input, 2 usage error (also: not implemented yet), 3 numerical failure.
#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <string>

#include "ftire/error.h"
#include "ftire/json.h"
#include "ftire/units.h"

namespace ftire::app {

/// Options every command accepts.
struct CommonOptions {
  bool quiet = false;    ///< no progress or log lines
  bool verbose = false;  ///< more log lines
  int threads = 1;       ///< worker threads for commands that parallelize (>= 1)
};

/// Adds --quiet, --verbose, --threads and --version to `app` (subcommands inherit them).
void add_common_options(CLI::App& app, CommonOptions& options);

/// Parses the command line and runs `body`; every exception becomes its exit code with a
/// one-paragraph message on stderr prefixed by the program name.
int run(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

/// Raised by a subcommand that does not exist yet: exit 2 with what is missing.
[[noreturn]] void not_implemented(const std::string& what);

/// A progress or log line on stderr, unless quiet.
void log(const CommonOptions& options, const std::string& line);

/// [s] since t0.
double seconds_since(std::chrono::steady_clock::time_point t0);
/// Today's date in UTC, "YYYY-MM-DD" (provenance).
std::string today_utc();
/// x with `decimals` digits after the point.
std::string fixed(double x, int decimals);
/// s right-aligned (pad_left) or left-aligned (pad_right) in `width` characters.
std::string pad_left(const std::string& s, size_t width);
std::string pad_right(const std::string& s, size_t width);
/// A quantity of dimension d from an option: an SI number or a unit string ("20 mm", "4000 N",
/// "6 deg"); > 0 unless allow_negative. InputError naming the option, expected and found.
double parse_option_quantity(const std::string& option, const std::string& text, Dimension d,
                             const std::string& example, bool allow_negative = false);
/// --pressure: a gauge pressure > 0 [Pa] ("2.5 bar" or Pa).
double parse_pressure(const std::string& text);
/// "2.5 bar (250000 Pa gauge)".
std::string pressure_text(double p_pa);

/// Writes a JSON result atomically (no-op for an empty path).
void write_json(const std::string& path, const Json& json, const std::vector<std::string>& inputs);

}  // namespace ftire::app
