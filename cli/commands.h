#pragma once
// The `vic` subcommands. Each Register* function adds its subcommand to the
// app; its callback runs the command and stores the process exit code in
// ExitCode() (0 by default). Bad input is thrown as vic::io::InputError and
// turned into exit code 2 by main().

#include <CLI/CLI.hpp>

namespace vic::cli {

/// Exit codes shared by every command.
enum Exit : int {
  kOk = 0,            ///< success (verify: certified)
  kViolated = 1,      ///< verify: a condition is violated; design: infeasible
  kBadInput = 2,      ///< bad input (file, field, value), or a failed run
  kInconclusive = 3,  ///< verify: a condition is inconclusive
};

/// The exit code the command that ran asked for.
int& ExitCode();

void RegisterModelCommand(CLI::App& app);
void RegisterSimulateCommand(CLI::App& app);
void RegisterVerifyCommand(CLI::App& app);
void RegisterDesignCommand(CLI::App& app);
void RegisterExportCommand(CLI::App& app);

}  // namespace vic::cli
