// The subcommands of the paprsek executable. Each adds itself to the CLI11 app and returns the
// function that runs it; apps/ is the only code that prints and exits.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace paprsek {

using Command = std::function<int()>;

Command addRenderCommand(CLI::App& app);
Command addInfoCommand(CLI::App& app);
Command addGenerateCommand(CLI::App& app);
Command addViewCommand(CLI::App& app);
Command addSweepCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addReportCommand(CLI::App& app);
Command addCompletionCommand(CLI::App& app);

// `paprsek generate terrain`: a rolling terrain of about `triangles` triangles as a binary PLY at
// `out` (the bench's large-mesh scene).
int generateTerrain(long long triangles, const std::string& out);

// Exit codes shared by all subcommands.
constexpr int kExitOk = 0;
constexpr int kExitError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitCompareFailed = 3;

}  // namespace paprsek
