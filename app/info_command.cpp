// `campelo info MESH [--json]`: mesh counts and topology.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "render/scene/mesh_io.h"

namespace campelo::cli {

Action AddInfoCommand(CLI::App& app) {
  struct Options {
    std::string mesh;
    bool json = false;
    float weld = 1e-6f;
  };
  auto options = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("info", "Print a mesh's counts, topology and bounding box");
  sub->add_option("MESH", options->mesh, "mesh file (.ply, .obj, .stl, .gltf, .glb)")->required();
  sub->add_flag("--json", options->json, "print JSON");
  sub->add_option("--weld", options->weld,
                  "weld vertices closer than this fraction of the mesh's size (0: exact "
                  "duplicates only, -1: none)")
      ->capture_default_str();
  return [sub, options]() {
    MeshLoadOptions load;
    load.weld_tolerance = options->weld;
    const Mesh mesh = LoadMesh(options->mesh, load);
    const MeshStats s = ComputeMeshStats(mesh);
    if (options->json) {
      nlohmann::json j{{"file", options->mesh},
                       {"vertices", s.vertices},
                       {"triangles", s.triangles},
                       {"degenerate_dropped", s.degenerate_dropped},
                       {"welded_vertices", s.welded_vertices},
                       {"unreferenced_dropped", s.unreferenced_dropped},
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
                << "  welded vertices     " << s.welded_vertices << "\n"
                << "  unreferenced dropped " << s.unreferenced_dropped << "\n"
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
