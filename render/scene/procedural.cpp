#include "render/scene/procedural.h"

#include <cmath>

namespace campelo {

Mesh MakeBox(const glm::vec3& lo, const glm::vec3& hi) {
  Mesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.positions.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  }
  // Each face as two counter-clockwise triangles seen from outside.
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    mesh.triangles.emplace_back(q[0], q[1], q[2]);
    mesh.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return mesh;
}

Mesh MakeSphere(const glm::vec3& center, float radius, int rings, int segments) {
  Mesh mesh;
  const float pi = 3.14159265358979f;
  mesh.positions.push_back(center + glm::vec3(0, radius, 0));
  for (int r = 1; r < rings; ++r) {
    const float theta = pi * float(r) / float(rings);
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.0f * pi * float(s) / float(segments);
      mesh.positions.push_back(center + radius * glm::vec3(std::sin(theta) * std::cos(phi),
                                                           std::cos(theta),
                                                           -std::sin(theta) * std::sin(phi)));
    }
  }
  mesh.positions.push_back(center - glm::vec3(0, radius, 0));
  const uint32_t south = uint32_t(mesh.positions.size() - 1);
  auto ring_vertex = [&](int r, int s) {
    return uint32_t(1 + (r - 1) * segments + (s % segments));
  };
  for (int s = 0; s < segments; ++s)
    mesh.triangles.emplace_back(0, ring_vertex(1, s), ring_vertex(1, s + 1));
  for (int r = 1; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      mesh.triangles.emplace_back(ring_vertex(r, s), ring_vertex(r + 1, s),
                                  ring_vertex(r + 1, s + 1));
      mesh.triangles.emplace_back(ring_vertex(r, s), ring_vertex(r + 1, s + 1),
                                  ring_vertex(r, s + 1));
    }
  }
  for (int s = 0; s < segments; ++s) {
    mesh.triangles.emplace_back(south, ring_vertex(rings - 1, s + 1), ring_vertex(rings - 1, s));
  }
  return mesh;
}

Mesh MakeGroundSquare(float height, float half_size, int cells) {
  Mesh mesh;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      mesh.positions.emplace_back(-half_size + 2.0f * half_size * float(i) / float(cells), height,
                                  -half_size + 2.0f * half_size * float(j) / float(cells));
    }
  }
  auto v = [&](int i, int j) { return uint32_t(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      // Counter-clockwise seen from +y.
      mesh.triangles.emplace_back(v(i, j), v(i, j + 1), v(i + 1, j + 1));
      mesh.triangles.emplace_back(v(i, j), v(i + 1, j + 1), v(i + 1, j));
    }
  }
  return mesh;
}

Mesh MakeDefaultScene() {
  Mesh scene = MakeGroundSquare(0.0f, 2.2f, 8);
  AppendMesh(scene, MakeBox(glm::vec3(-1.35f, 0.0f, -0.6f), glm::vec3(-0.25f, 1.1f, 0.5f)));
  AppendMesh(scene, MakeSphere(glm::vec3(0.85f, 0.7f, 0.2f), 0.7f, 48, 96));
  return scene;
}

}  // namespace campelo
