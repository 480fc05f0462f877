// `vic`: the command line, a thin layer over the library.
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.h"
#include "vic/check.h"
#include "vic/internal_error.h"
#include "vic/io/input_error.h"
#include "vic/io/yaml_util.h"
#include "vic/output/interrupt.h"

// CMake defines VIC_VERSION (the project's version) for this target; a build
// outside it still compiles.
#ifndef VIC_VERSION
#define VIC_VERSION "unknown"
#endif

namespace vic::cli {
int& ExitCode() {
  static int code = io::kExitOk;
  return code;
}

std::string ToolVersion() { return std::string("vic ") + VIC_VERSION; }
}  // namespace vic::cli

namespace {

// CLI11 reads integers with strtoull/strtoll in base 0: `--seed -1` wraps to
// 18446744073709551615 and `--seed 010` is 8 (octal). Every integer option
// of every command takes plain decimal digits instead (a sign only where
// the type is signed), checked here once for all of them.
void RequireDecimalIntegers(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();
    const bool is_unsigned = type == "UINT";
    if (!is_unsigned && type != "INT") continue;
    option->check(CLI::Validator(
        [is_unsigned](std::string& value) -> std::string {
          const std::size_t first = (!is_unsigned && !value.empty() && value[0] == '-') ? 1 : 0;
          bool ok = first < value.size();
          for (std::size_t i = first; i < value.size(); ++i) {
            ok = ok && value[i] >= '0' && value[i] <= '9';
          }
          // A leading 0 would make the rest octal (010 = 8).
          ok = ok && (value[first] != '0' || value.size() == first + 1);
          // Beyond 64 bits strtoull clamps (99999999999999999999 became
          // 18446744073709551615): refuse instead.
          errno = 0;
          if (ok)
            is_unsigned ? (void)std::strtoull(value.c_str(), nullptr, 10)
                        : (void)std::strtoll(value.c_str(), nullptr, 10);
          if (ok && errno == ERANGE) return "'" + value + "' is out of the range of the option";
          if (ok) return "";
          return std::string("expected ") +
                 (is_unsigned ? "a whole number >= 0" : "a whole number") +
                 " in decimal digits without leading zeros, got '" + value + "'";
        },
        "", "decimal integer"));
  }
  for (CLI::App* sub : app.get_subcommands({})) RequireDecimalIntegers(*sub);
}

// An empty text option or argument (`--out ''`) was taken for the default:
// every text value of every command must be non-empty.
void RequireNonEmptyText(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_name() != "TEXT") continue;
    option->check(CLI::Validator(
        [](std::string& value) -> std::string {
          return value.empty() ? "an empty file name or value, never taken for the default" : "";
        },
        "", "non-empty"));
  }
  for (CLI::App* sub : app.get_subcommands({})) RequireNonEmptyText(*sub);
}

// "vic: error: ..." for a missing or unknown command, with the closest name.
// Returns true if it reported one.
bool ReportBadCommand(CLI::App& app, int argc, char** argv) {
  std::vector<std::string> names;
  for (CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  if (argc < 2) {
    std::cerr << "vic: error: a command is required: " << list << " (vic --help)\n";
    return true;
  }
  const std::string given = argv[1];
  if (given.empty() || given[0] == '-' ||
      std::find(names.begin(), names.end(), given) != names.end())
    return false;
  std::string closest = names.front();
  for (const std::string& n : names) {
    if (vic::io::EditDistance(given, n) < vic::io::EditDistance(given, closest)) closest = n;
  }
  std::cerr << "vic: error: unknown command '" << given << "'";
  if (vic::io::EditDistance(given, closest) <= std::max<std::size_t>(2, closest.size() / 2)) {
    std::cerr << "; did you mean '" << closest << "'?";
  } else {
    std::cerr << "; the commands are " << list;
  }
  std::cerr << " (vic --help)\n";
  return true;
}

// What an internal error prints (internal_error.h); returns its exit code.
int ReportInternalError(const std::string& what) {
  std::cerr << "vic: internal error: " << what << "\nplease report, with the command\n";
  return vic::io::kExitInternal;
}

// Each way of failing by a bug, on demand, for the tests of the
// internal-error exit code (cli_test): no input can reach one otherwise.
// VIC_TEST_INTERNAL_ERROR=precondition fails a VIC_THROW_UNLESS,
// =exception throws a std::exception no check foresaw, any other value
// fails a VIC_DEMAND.
void FailOnRequestForTests() {
  const char* const request = std::getenv("VIC_TEST_INTERNAL_ERROR");
  if (request == nullptr) return;
  const std::string kind = request;
  VIC_THROW_UNLESS(kind != "precondition", "VIC_TEST_INTERNAL_ERROR=" << kind);
  if (kind == "exception") throw std::runtime_error("VIC_TEST_INTERNAL_ERROR=exception");
  VIC_DEMAND(false, "VIC_TEST_INTERNAL_ERROR is set");
}

}  // namespace

int main(int argc, char** argv) {
  // Ctrl-C, SIGTERM or a closed terminal: no staging folder, no gnuplot
  // left behind, and the run ends as killed by the signal (output/interrupt.h).
  vic::output::InstallInterruptHandlers();
  CLI::App app{
      "VIC Designer: design, certify, simulate and export variable impedance gain "
      "schedules for robot legs"};
  app.set_version_flag("--version", vic::cli::ToolVersion());
  // Errors of the command line read as every other error of vic does.
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    return "vic: error: " + CLI::FailureMessage::simple(a, e);
  });
  app.require_subcommand(1);
  vic::cli::RegisterModelCommand(app);
  vic::cli::RegisterSimulateCommand(app);
  vic::cli::RegisterVerifyCommand(app);
  vic::cli::RegisterDesignCommand(app);
  vic::cli::RegisterExportCommand(app);
  RequireDecimalIntegers(app);
  RequireNonEmptyText(app);
  app.footer(
      "Exit code 70 on an internal error (a bug of vic, not of its input): please report it, "
      "with the command.");
  if (ReportBadCommand(app, argc, argv)) return vic::io::kExitBadInput;
  try {
    FailOnRequestForTests();
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : vic::io::kExitBadInput;
  } catch (const vic::io::FileExistsError& e) {
    std::cerr << "vic: error: " << e.what() << "; pass --force to overwrite it\n";
    return vic::io::kExitBadInput;
  } catch (const vic::io::InputError& e) {
    std::cerr << "vic: error: " << e.what() << "\n";
    return vic::io::kExitBadInput;
  } catch (const vic::InternalError& e) {
    return ReportInternalError(e.what());
  } catch (const vic::PreconditionError& e) {
    return ReportInternalError(e.what());
  } catch (const std::exception& e) {
    // Every input is checked where it enters and fails as an InputError; any
    // other exception is one that no check foresaw: a bug, not bad input.
    return ReportInternalError(std::string("unexpected exception: ") + e.what());
  }
  return vic::cli::ExitCode();
}
