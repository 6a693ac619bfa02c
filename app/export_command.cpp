// `campelo export notebook DIR -o OUT.ipynb`.
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "notebooks_export/notebook_export.h"

namespace campelo::cli {

Action AddExportCommand(CLI::App& app) {
  struct Flags {
    std::string dir, out;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* exp = app.add_subcommand("export", "Export results");
  exp->require_subcommand(1);
  CLI::App* nb = exp->add_subcommand("notebook", "A report folder as a Jupyter notebook that runs");
  nb->add_option("DIR", f->dir,
                 "a folder written by survey report --out, calibrate --report or evaluate --out")
      ->required();
  nb->add_option("-o,--output", f->out, "the notebook (.ipynb)")->required();
  return [f]() {
    ExportNotebook(f->dir, f->out);
    std::cout << "wrote " << f->out << "\n";
    return 0;
  };
}

}  // namespace campelo::cli
