// campelo: 3D sculpture scans drawn in the manner of António Campelo's "Alegoria à Prudência".
// Subcommands parse flags and call one library function each; errors in the user's input are
// reported in one line with exit code 2.
#include <campelo/version.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/temp_cleanup.h"

int main(int argc, char** argv) {
  CLI::App app{
      "campelo — scans of sculptures drawn as quill pen, sepia wash and white gouache on blue "
      "paper"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("campelo ") + campelo::kCampeloVersion);
  campelo::Limits limits;
  app.add_option("--max-image-mpx", limits.max_image_mpx,
                 "the largest image any command reads, in millions of pixels")
      ->check(CLI::Range(0.001, 100000.0))
      ->capture_default_str();
  app.add_option("--max-render-mpx", limits.max_render_mpx,
                 "the largest picture any command renders, in millions of pixels (about 180 "
                 "bytes a pixel)")
      ->check(CLI::Range(0.001, 268.5))
      ->capture_default_str();
  app.add_option("--max-mesh-mtri", limits.max_mesh_mtri,
                 "the most triangles a mesh may hold, in millions (a glTF's instances counted)")
      ->check(CLI::Range(0.001, 4000.0))
      ->capture_default_str();
  auto command_line = std::make_shared<std::string>();
  for (int i = 0; i < argc; ++i) *command_line += (i ? " " : "") + std::string(argv[i]);
  std::map<std::string, campelo::cli::Action> actions;
  actions["info"] = campelo::cli::AddInfoCommand(app);
  actions["render"] = campelo::cli::AddRenderCommand(app);
  actions["style"] = campelo::cli::AddStyleCommand(app);
  actions["survey"] = campelo::cli::AddSurveyCommand(app, command_line);
  actions["bench"] = campelo::cli::AddBenchCommand(app);
  actions["mesh"] = campelo::cli::AddMeshCommand(app);
  actions["calibrate"] = campelo::cli::AddCalibrateCommand(app, command_line);
  actions["evaluate"] = campelo::cli::AddEvaluateCommand(app, command_line);
  actions["tune"] = campelo::cli::AddTuneCommand(app);
  actions["export"] = campelo::cli::AddExportCommand(app);
  actions["batch"] = campelo::cli::AddBatchCommand(app);
  actions["study"] = campelo::cli::AddStudyBuildCommand(app);
  campelo::cli::OneValuePerUse(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are successes; any other command-line mistake is bad input (exit 2),
    // reported like every other.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "campelo: error: " << e.what() << "\n(run with --help for the usage)\n";
    return 2;
  }
  // CLI11's Range lets NaN through (every comparison with it is false): a NaN limit would
  // switch the limit off.
  for (const auto& [flag, value] : {std::pair{"--max-image-mpx", limits.max_image_mpx},
                                    std::pair{"--max-render-mpx", limits.max_render_mpx},
                                    std::pair{"--max-mesh-mtri", limits.max_mesh_mtri}})
    if (!std::isfinite(value)) {
      std::cerr << "campelo: error: " << flag << ": must be a finite number\n";
      return 2;
    }
  campelo::SetLimits(limits);
  // An interrupted command removes its temporary files and folders (core/temp_cleanup.h).
  campelo::InstallTempCleanupHandlers();
  int code = 0;
  try {
    for (CLI::App* sub : app.get_subcommands()) code = actions.at(sub->get_name())();
  } catch (...) {
    // Library messages name fields; the user typed flags.
    code = campelo::ExitCodeForCurrentException(std::cerr, campelo::cli::NameFlags);
  }
  // What went to standard output must have arrived (a full disk, a closed pipe's reader):
  // a command whose output was lost has not succeeded.
  errno = 0;
  std::cout.flush();
  const bool flushed = std::fflush(stdout) == 0;
  const int reason = errno;
  if (!flushed || std::ferror(stdout) || !std::cout) {
    std::cerr << "campelo: error: could not write to standard output ("
              << std::strerror(reason ? reason : EIO) << ")\n";
    return code ? code : 1;
  }
  return code;
}
