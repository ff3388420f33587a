#pragma once
// One function per `f2s` subcommand: each registers its options on the
// CLI11 app and returns the callback's exit code through `*exit_code`.
// Exit codes: 0 ok, 1 constraints not met, 2 bad input or usage.
#include <CLI/CLI.hpp>

namespace f2s::cli {

constexpr int kExitOk = 0;
constexpr int kExitUnmet = 1;
constexpr int kExitBadInput = 2;

void RegisterValidate(CLI::App& app, int* exit_code);
void RegisterCheck(CLI::App& app, int* exit_code);
void RegisterTool(CLI::App& app, int* exit_code);
void RegisterSolve(CLI::App& app, int* exit_code);
void RegisterParse(CLI::App& app, int* exit_code);
void RegisterRender(CLI::App& app, int* exit_code);
void RegisterRoom(CLI::App& app, int* exit_code);
void RegisterGenerate(CLI::App& app, int* exit_code);
void RegisterRepair(CLI::App& app, int* exit_code);
void RegisterCompare(CLI::App& app, int* exit_code);
void RegisterDesign(CLI::App& app, int* exit_code);
void RegisterMetrics(CLI::App& app, int* exit_code);

}  // namespace f2s::cli
