// `campelo evaluate PAIRS.json [--out DIR] [--json]` and
// `campelo evaluate profile IMAGE [--rect x,y,w,h] [--polygon x,y,…] [--paper x,y,w,h|LUMA]`.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/parse.h"
#include "core/provenance.h"
#include "evaluate/deception.h"
#include "evaluate/evaluate_job.h"
#include "evaluate/forced_choice.h"

namespace campelo::cli {

Action AddEvaluateCommand(CLI::App& app, CommandLine command_line) {
  struct Flags {
    std::string out, output, image, rect, polygon, polygon_frac, paper, mask, strokes;
    int height = 256, erode = 0;
    bool json = false;
    // One render against one drawing, without a pairs file.
    std::vector<std::string> inputs;
    std::string drawing_rect, drawing_polygon, drawing_polygon_frac, drawing_paper, render_mask,
        characteristic = "both";
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand(
      "evaluate", "Score renders against crops of drawings by their style profiles (paper §3.2)");
  sub->add_option("PAIRS", f->inputs,
                  "pairs .json: {\"pairs\": [{\"name\", \"characteristic\", \"render\": SIDE, "
                  "\"drawing\": SIDE}]}, SIDE {\"image\", \"rect\", \"polygon\", \"mask\", "
                  "\"paper\"} (README: Input formats, docs/schemas/pairs.schema.json); or "
                  "RENDER DRAWING: one pair, the drawing's crop given by --rect etc.")
      ->expected(1, 2);
  sub->add_option("--rect", f->drawing_rect,
                  "RENDER DRAWING: the drawing's crop x,y,w,h (default: the whole image)");
  sub->add_option("--polygon", f->drawing_polygon,
                  "RENDER DRAWING: the drawing's figure x1,y1,x2,y2,... in image pixels");
  sub->add_option("--polygon-frac", f->drawing_polygon_frac,
                  "RENDER DRAWING: the figure as fractions of the crop (heads.json's convention)");
  sub->add_option("--paper", f->drawing_paper,
                  "RENDER DRAWING: blank paper x,y,w,h on the drawing's sheet, or its luma");
  sub->add_option("--render-mask", f->render_mask,
                  "RENDER DRAWING: the render's figure as a mask (its mask.png pass); its paper "
                  "is then the sheet outside it");
  sub->add_option("--characteristic", f->characteristic, "RENDER DRAWING: what the pair judges")
      ->check(CLI::IsMember({"lines", "illumination", "texture", "both"}))
      ->capture_default_str();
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

  struct BenchFlags {
    std::string drawings, renders, output, format = "md";
    int height = 256;
    unsigned seed = 1;
  };
  auto b = std::make_shared<BenchFlags>();
  CLI::App* bench = sub->add_subcommand(
      "benchmark",
      "The scorer's forced-choice benchmark, leave-one-sheet-out: drawings against renders "
      "and controls, beside a naive baseline");
  bench
      ->add_option("--drawings", b->drawings,
                   "the drawing crops (../shared/data/drawings/heads.json's format)")
      ->required();
  bench->add_option("--renders", b->renders,
                    "renders as candidates: {\"renders\": [{\"name\", \"image\", \"mask\", "
                    "\"manner\"}]} (manner campelo, phong, toon, lines, paper)");
  bench->add_option("--height", b->height, "profile scale: crop height in pixels")
      ->capture_default_str();
  bench->add_option("--seed", b->seed, "the noise controls' seed")
      ->check(SeedRange(UINT32_MAX))
      ->capture_default_str();
  bench->add_option("--format", b->format, "md (the table) or json (every score, every reason)")
      ->check(CLI::IsMember({"md", "json"}))
      ->capture_default_str();
  bench->add_option("-o,--output", b->output, "write to this file instead of printing");
  CLI::App* train = sub->add_subcommand(
      "train-judge",
      "Train the drawing judge on every crop and its controls (what the library ships: "
      "evaluate/drawing_judge_model.json)");
  train->add_option("--drawings", b->drawings, "the drawing crops")->required();
  train->add_option("--height", b->height, "profile scale")->capture_default_str();
  train->add_option("--seed", b->seed, "the noise controls' seed")
      ->check(SeedRange(UINT32_MAX))
      ->capture_default_str();
  train->add_option("-o,--output", b->output, "the model .json")->required();
  auto d = std::make_shared<DeceptionOptions>();
  auto d_json = std::make_shared<bool>(false);
  CLI::App* deception = sub->add_subcommand(
      "deception",
      "The deception rate (after Sanakoyeu et al., ECCV 2018): the share of a render's patches "
      "a classifier of drawing patches takes for a drawing, with its held-out accuracy");
  deception->add_option("--drawings", d->crops_path, "the drawing crops")->required();
  deception->add_option("--render", d->renders, "render images (repeat)");
  deception->add_option("--mask", d->masks, "their figure masks, one per --render (mask.png)");
  deception->add_option("--patch", d->patch_px, "patch side at the profile scale, pixels")
      ->capture_default_str();
  deception->add_option("--seed", d->seed, "the noise controls' seed")
      ->check(SeedRange(UINT32_MAX))
      ->capture_default_str();
  deception->add_flag("--json", *d_json, "print JSON");
  return [f, b, d, d_json, command_line, profile, bench, train, deception]() {
    if (deception->parsed()) {
      const DeceptionSummary s = MeasureDeception(*d);
      std::cout << (*d_json ? DeceptionToJson(s).dump(2) + "\n" : DeceptionMarkdown(s));
      return 0;
    }
    if (bench->parsed()) {
      if (!b->output.empty()) CheckMainOutputFile(b->output);
      ForcedChoiceOptions o;
      o.crops_path = b->drawings;
      if (!b->renders.empty()) o.renders = LoadRenderCandidates(b->renders);
      o.profile_height = b->height;
      o.seed = b->seed;
      const ForcedChoiceSummary s = RunForcedChoice(o);
      const std::string text =
          b->format == "json" ? ForcedChoiceToJson(s).dump(2) + "\n" : ForcedChoiceMarkdown(s);
      if (b->output.empty())
        std::cout << text;
      else
        WriteTextAtomically(b->output, text);
      return 0;
    }
    if (train->parsed()) {
      CheckMainOutputFile(b->output);
      const DrawingJudge j = TrainJudgeOnCrops(b->drawings, b->height, b->seed);
      WriteTextAtomically(b->output, j.ToJson().dump(1) + "\n");
      std::cout << "wrote " << b->output << ": " << j.training_drawings << " drawings, "
                << j.training_controls << " controls from " << j.training_groups
                << " sheets; training accuracy " << j.training_accuracy << "\n";
      return 0;
    }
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
    if (f->inputs.empty())
      throw InputError("evaluate needs PAIRS.json or RENDER DRAWING (or: evaluate profile)");
    const bool one_pair = f->inputs.size() == 2;
    if (!one_pair &&
        (!f->drawing_rect.empty() || !f->drawing_polygon.empty() ||
         !f->drawing_polygon_frac.empty() || !f->drawing_paper.empty() || !f->render_mask.empty()))
      throw InputError(
          "--rect, --polygon, --polygon-frac, --paper and --render-mask describe RENDER DRAWING; "
          "a pairs file gives each pair's own");
    // What messages and provenance name as the source: the pairs file, or the command itself.
    const std::string source = one_pair ? std::string("evaluate") : f->inputs[0];
    if (!f->out.empty()) CheckOutputDir(f->out), CheckReplaceableReportDir(f->out, "evaluate");
    if (!f->output.empty()) CheckMainOutputFile(f->output);
    std::vector<EvaluationPair> pairs;
    if (one_pair) {
      EvaluationPair pair;
      pair.name = std::filesystem::path(f->inputs[0]).stem().string() + " vs " +
                  std::filesystem::path(f->inputs[1]).stem().string();
      pair.characteristic = f->characteristic;
      pair.render.image = f->inputs[0];
      pair.render.mask = f->render_mask;
      pair.render.region.paper_outside_figure = !f->render_mask.empty();
      pair.drawing.image = f->inputs[1];
      pair.drawing.region = ParseProfileRegion(f->drawing_rect, f->drawing_polygon,
                                               f->drawing_polygon_frac, f->drawing_paper);
      for (const std::string& image : f->inputs) CheckReadableFile(image);
      pairs.push_back(pair);
    } else {
      pairs = LoadPairs(source);
    }
    const std::vector<PairResult> results = EvaluatePairs(pairs, source);
    if (!f->out.empty()) {
      FolderTransaction report(f->out, "evaluate");
      WriteEvaluationDir(results, report.path());
      std::vector<std::string> inputs;
      if (!one_pair) inputs.push_back(source);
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
