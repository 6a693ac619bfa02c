// 1-to-4 midpoint subdivision for the scaling meshes of `campelo bench` (Igea once → 1,074,744
// triangles). Positions only: the surface does not change, so renders stay comparable across
// levels.
#pragma once

#include "render/scene/mesh.h"

namespace campelo {

// Each triangle becomes four; each edge's midpoint is shared by its two triangles, so the
// result stays watertight where the input was.
Mesh SubdivideMidpoint(const Mesh& mesh);

}  // namespace campelo
