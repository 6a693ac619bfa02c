// `campelo evaluate PAIRS.json [--out DIR] [--json]`.
#include <algorithm>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "core/provenance.h"
#include "evaluate/evaluate_job.h"

namespace campelo::cli {

Action AddEvaluateCommand(CLI::App& app, CommandLine command_line) {
  struct Flags {
    std::string pairs, out;
    bool json = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub =
      app.add_subcommand("evaluate", "Score renders against crops of drawings (paper §3.2, §3.6)");
  sub->add_option("PAIRS", f->pairs, "pairs .json")->required();
  sub->add_option("--out", f->out, "folder for results.json, scores.csv/.md and contact_sheet.png");
  sub->add_flag("--json", f->json, "print JSON");
  return [f, command_line]() {
    const std::vector<EvaluationPair> pairs = LoadPairs(f->pairs);
    const std::vector<PairResult> results = EvaluatePairs(pairs, f->pairs);
    if (!f->out.empty()) {
      WriteEvaluationDir(results, f->out);
      std::vector<std::string> inputs = {f->pairs};
      for (const EvaluationPair& p : pairs)
        inputs.push_back(p.render.image), inputs.push_back(p.drawing.image);
      std::sort(inputs.begin(), inputs.end());
      inputs.erase(std::unique(inputs.begin(), inputs.end()), inputs.end());
      WriteProvenance(f->out, *command_line, inputs);
    }
    if (f->json)
      std::cout << EvaluationToJson(results).dump(2) << "\n";
    else
      std::cout << EvaluationToMarkdown(results);
    return 0;
  };
}

}  // namespace campelo::cli
