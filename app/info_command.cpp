// `campelo info MESH [--json]`: mesh counts and topology.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "render/mesh_io.h"

namespace campelo::cli {

Action AddInfoCommand(CLI::App& app) {
  struct Options {
    std::string mesh;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("info", "Print a mesh's counts, topology and bounding box");
  sub->add_option("MESH", options->mesh, "mesh file (.ply, .obj, .stl)")->required();
  sub->add_flag("--json", options->json, "print JSON");
  return [sub, options]() {
    const Mesh mesh = LoadMesh(options->mesh);
    const MeshStats s = ComputeMeshStats(mesh);
    if (options->json) {
      nlohmann::json j{{"file", options->mesh},
                       {"vertices", s.vertices},
                       {"triangles", s.triangles},
                       {"degenerate_dropped", s.degenerate_dropped},
                       {"edges", s.edges},
                       {"border_edges", s.border_edges},
                       {"non_manifold_edges", s.non_manifold_edges},
                       {"bbox",
                        {{"min", {s.bbox.lo.x, s.bbox.lo.y, s.bbox.lo.z}},
                         {"max", {s.bbox.hi.x, s.bbox.hi.y, s.bbox.hi.z}}}}};
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << options->mesh << "\n"
                << "  vertices            " << s.vertices << "\n"
                << "  triangles           " << s.triangles << "\n"
                << "  degenerate dropped  " << s.degenerate_dropped << "\n"
                << "  edges               " << s.edges << "\n"
                << "  border edges        " << s.border_edges << "\n"
                << "  non-manifold edges  " << s.non_manifold_edges << "\n"
                << "  bbox                [" << s.bbox.lo.x << ", " << s.bbox.lo.y << ", "
                << s.bbox.lo.z << "] .. [" << s.bbox.hi.x << ", " << s.bbox.hi.y << ", "
                << s.bbox.hi.z << "]\n";
    }
    return 0;
  };
}

}  // namespace campelo::cli
