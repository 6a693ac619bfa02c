// Subcommand registration: each adds its flags to the CLI11 app and returns the action to run.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>

namespace campelo::cli {

using Action = std::function<int()>;
// The command line as typed, filled in by main after parsing; report folders record it.
using CommandLine = std::shared_ptr<const std::string>;

Action AddInfoCommand(CLI::App& app);
Action AddRenderCommand(CLI::App& app);
Action AddStyleCommand(CLI::App& app);
Action AddSurveyCommand(CLI::App& app, CommandLine command_line);
Action AddBenchCommand(CLI::App& app);
Action AddMeshCommand(CLI::App& app);
Action AddCalibrateCommand(CLI::App& app, CommandLine command_line);
Action AddEvaluateCommand(CLI::App& app, CommandLine command_line);
Action AddTuneCommand(CLI::App& app);
Action AddExportCommand(CLI::App& app);
Action AddBatchCommand(CLI::App& app);
// survey serve and survey export, under `survey`.
Action AddStudyCommands(CLI::App* survey);
Action AddStudyBuildCommand(CLI::App& app);

}  // namespace campelo::cli
