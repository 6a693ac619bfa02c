// The view (include/campelo/view.h) read from files and given a mesh: the model-up key of a
// JSON file, the mesh or the built-in scene a view looks at. One View is shared by render, tune
// and bench; app/ maps the fields named in messages to flags.
#pragma once

#include <campelo/view.h>

#include <string>

#include "core/json_reader.h"
#include "render/scene/mesh.h"
#include "render/scene/mesh_io.h"
#include "render/view/camera.h"

namespace campelo {

// A model-up axis ("+y", "-z", …) read from a JSON file's key; false when absent.
bool ReadModelUp(JsonReader& reader, const char* key, glm::vec3* up);

// The mesh at `path`, or the built-in scene (render/scene/procedural.h) when the path is empty; the
// built-in scene is looked at from kDefaultSceneElevationDeg, which goes into *view. Throws
// InputError naming the file.
Mesh LoadMeshForView(const std::string& path, View* view, const MeshLoadOptions& load = {});
std::string MeshDescription(const std::string& path);

}  // namespace campelo
