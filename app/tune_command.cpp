// `campelo tune MESH [--style S.json] [--scan SCAN] [--script FILE]`: flags → a TuneSession
// (app/jobs/tune_session.h) shown in a TuneWindow (app/tune_window.h).
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "app/tune_window.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/parse.h"

namespace campelo::cli {
namespace {

bool Set(const char* name) {
  const char* v = std::getenv(name);
  return v && *v;
}

// A script needs no screen: it runs on Qt's offscreen platform unless the user chose one, with
// Qt's own chatter about the platform silenced. Without a script, the window needs a display.
void PrepareDisplay(bool scripted) {
  if (Set("QT_QPA_PLATFORM")) return;
  if (scripted) {
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
    if (!Set("QT_LOGGING_RULES"))
      setenv("QT_LOGGING_RULES", "*.debug=false;*.info=false;*.warning=false", 1);
    return;
  }
  if (!Set("DISPLAY") && !Set("WAYLAND_DISPLAY"))
    throw InputError(
        "tune: no display (DISPLAY and WAYLAND_DISPLAY are unset); run it on a desktop, or give "
        "--script FILE to run headless");
}

}  // namespace

Action AddTuneCommand(CLI::App& app) {
  struct Flags {
    std::string mesh, style, scan, script, preset,
        model_up = "+y", save_style = "campelo_tune_style.json", save_png = "campelo_tune.png";
    std::string size = "768x768";
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("tune", "The live tuning window (paper Fig. 17)");
  sub->add_option("MESH", f->mesh, "mesh file; none: the built-in scene");
  sub->add_option("--style", f->style, "style JSON to start from");
  AddPresetOption(sub, &f->preset, "preset to start from");
  sub->add_option("--scan", f->scan,
                  "a drawing to show beside the render, with the live crop score");
  sub->add_option(
      "--script", f->script,
      "commands to run instead of waiting for keys (orbit, set, save, screenshot, quit, ...)");
  sub->add_option("--model-up", f->model_up, "the model's up axis")->capture_default_str();
  sub->add_option("--size", f->size, "WIDTHxHEIGHT, or N for N×N (16..4096)")
      ->capture_default_str();
  sub->add_option("--save-style", f->save_style, "where 's' saves the style")
      ->capture_default_str();
  sub->add_option("--save-png", f->save_png, "where 'p' saves the image")->capture_default_str();
  return [f]() {
    View view;
    const ImageSize size = ParseSize("--size", f->size, 16, 4096);
    view.width = size.width, view.height = size.height;
    view.model_up = ParseModelUp(f->model_up);
    TuneSession session(f->mesh, ResolveStyle(f->style, f->preset), view);
    std::vector<std::string> script;
    if (!f->script.empty()) {
      // Read before the window opens: an empty script must not fall back to waiting for keys.
      std::istringstream in(ReadWholeFile(f->script));
      for (std::string line; std::getline(in, line);)
        if (line.find_first_not_of(" \t\r") != std::string::npos) script.push_back(line);
      if (script.empty()) throw FileError(f->script, "the script has no commands");
      session.CheckScript(script);
    }
    PrepareDisplay(!script.empty());
    TuneWindowOptions options;
    options.start_style = f->style;
    options.scan_path = f->scan;
    options.save_style = f->save_style;
    options.save_png = f->save_png;
    TuneWindow window(&session, options);
    return window.Run(script);
  };
}

}  // namespace campelo::cli
