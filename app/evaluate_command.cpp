// `campelo evaluate PAIRS.json [--out DIR] [--json]` and
// `campelo evaluate profile IMAGE [--rect x,y,w,h] [--polygon x,y,…] [--paper x,y,w,h|LUMA]`.
#include <algorithm>
#include <iostream>
#include <memory>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/parse.h"
#include "core/provenance.h"
#include "evaluate/evaluate_job.h"

namespace campelo::cli {

Action AddEvaluateCommand(CLI::App& app, CommandLine command_line) {
  struct Flags {
    std::string pairs, out, output, image, rect, polygon, polygon_frac, paper, mask, strokes;
    int height = 256, erode = 0;
    bool json = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand(
      "evaluate", "Score renders against crops of drawings by their style profiles (paper §3.2)");
  sub->add_option("PAIRS", f->pairs,
                  "pairs .json: {\"pairs\": [{\"name\", \"characteristic\", \"render\": SIDE, "
                  "\"drawing\": SIDE}]}, SIDE {\"image\", \"rect\", \"polygon\", \"mask\", "
                  "\"paper\"} (README: Input formats, docs/schemas/pairs.schema.json)");
  AddReportOption(sub, &f->out, "results.json, scores.csv/.md and contact_sheet.png");
  sub->add_option("-o,--output", f->output,
                  "write the scores to this file instead of printing them (.json: JSON, else "
                  "Markdown)");
  sub->add_flag("--json", f->json, "print JSON");
  CLI::App* profile = sub->add_subcommand(
      "profile", "The style profile of a region: tone, wash, strokes, heightening, paper");
  profile->add_option("IMAGE", f->image, "a drawing scan or a render")->required();
  profile->add_option("--rect", f->rect, "the crop x,y,w,h in pixels (default: the whole image)");
  profile->add_option("--polygon", f->polygon, "the figure x1,y1,x2,y2,... in image pixels");
  profile->add_option("--polygon-frac", f->polygon_frac,
                      "the figure as fractions of the crop (heads.json's convention)");
  profile->add_option("--mask", f->mask,
                      "the figure as a mask image of the same size (white = figure; a render's "
                      "mask.png pass)");
  profile->add_option("--erode", f->erode, "erode the mask by this many pixels first")
      ->check(CLI::Range(0, 64));
  profile->add_option("--paper", f->paper,
                      "blank paper x,y,w,h on the same sheet, its luma, or 'outside' (the sheet "
                      "outside --mask: a render's background); default: estimated");
  profile->add_option("--height", f->height, "profile scale: crop height in pixels")
      ->capture_default_str();
  profile->add_option("--strokes", f->strokes,
                      "also write what the stroke statistics saw, at the profile scale, to this "
                      "image (dark strokes brown, white strokes blue)");
  profile->add_flag("--json", f->json, "print JSON");
  return [f, command_line, profile]() {
    if (profile->parsed()) {
      ProfileRegion region = ParseProfileRegion(f->rect, f->polygon, f->polygon_frac,
                                                f->paper == "outside" ? "" : f->paper);
      if (f->paper == "outside") {
        if (f->mask.empty()) throw InputError("--paper outside needs --mask");
        region.paper_outside_figure = true;
      }
      ProfileOptions options;
      options.height_px = f->height;
      if (!f->strokes.empty()) CheckOutputFile(f->strokes);
      const StyleProfile p = ProfileImage(f->image, region, options, f->mask, f->erode);
      if (!f->strokes.empty()) WriteStrokeMap(p, f->strokes);
      if (f->json)
        std::cout << ProfileToJson(p).dump(2) << "\n";
      else
        std::cout << ProfileToMarkdown(p);
      return 0;
    }
    if (f->pairs.empty()) throw InputError("evaluate needs PAIRS.json (or: evaluate profile)");
    if (!f->out.empty()) CheckOutputDir(f->out), CheckReplaceableReportDir(f->out, "evaluate");
    if (!f->output.empty()) CheckMainOutputFile(f->output);
    const std::vector<EvaluationPair> pairs = LoadPairs(f->pairs);
    const std::vector<PairResult> results = EvaluatePairs(pairs, f->pairs);
    if (!f->out.empty()) {
      FolderTransaction report(f->out, "evaluate");
      WriteEvaluationDir(results, report.path());
      std::vector<std::string> inputs = {f->pairs};
      for (const EvaluationPair& p : pairs)
        inputs.push_back(p.render.image), inputs.push_back(p.drawing.image);
      std::sort(inputs.begin(), inputs.end());
      inputs.erase(std::unique(inputs.begin(), inputs.end()), inputs.end());
      WriteProvenance(report.path(), "evaluate", *command_line, inputs);
      report.Commit();
    }
    const bool json = f->output.empty() ? f->json : LowerExtension(f->output) == ".json";
    const std::string text =
        json ? EvaluationToJson(results).dump(2) + "\n" : EvaluationToMarkdown(results);
    if (f->output.empty()) {
      std::cout << text;
    } else {
      WriteTextAtomically(f->output, text);
      std::cout << "wrote " << f->output << " (" << results.size() << " pairs)\n";
    }
    return 0;
  };
}

}  // namespace campelo::cli
