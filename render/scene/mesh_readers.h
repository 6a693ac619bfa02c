// The per-format mesh readers behind LoadMesh (render/scene/mesh_io.h). Each throws InputError with
// the file name and the place (line or byte offset) of the problem.
#pragma once

#include <string>

#include "render/scene/mesh.h"

namespace campelo {

Mesh ReadPly(const std::string& path);
Mesh ReadObj(const std::string& path);
Mesh ReadStl(const std::string& path);
Mesh ReadGltf(const std::string& path);  // .gltf and .glb

}  // namespace campelo
