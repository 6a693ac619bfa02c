// Subcommand registration: each adds its flags to the CLI11 app and returns the action to run.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace campelo::cli {

using Action = std::function<int()>;

Action AddInfoCommand(CLI::App& app);
Action AddRenderCommand(CLI::App& app);
Action AddStyleCommand(CLI::App& app);
Action AddSurveyCommand(CLI::App& app);
Action AddBenchCommand(CLI::App& app);
Action AddMeshCommand(CLI::App& app);
Action AddCalibrateCommand(CLI::App& app);
Action AddEvaluateCommand(CLI::App& app);
Action AddTuneCommand(CLI::App& app);

}  // namespace campelo::cli
