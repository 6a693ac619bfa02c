// Subdivision for the scaling benchmark: four triangles per triangle, watertightness
// kept, the surface unchanged (so renders stay comparable), and the bench runs end to end.
#include "render/scene/subdivide.h"

#include <gtest/gtest.h>

#include "app/jobs/bench.h"
#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"

namespace campelo {
namespace {

TEST(Subdivide, FourTrianglesEachAndWatertight) {
  const Mesh sphere = MakeSphere(glm::vec3(0.0f), 1.0f, 12, 24);
  const Mesh once = SubdivideMidpoint(sphere);
  EXPECT_EQ(once.triangles.size(), 4 * sphere.triangles.size());
  EXPECT_EQ(once.positions.size(), sphere.positions.size() + sphere.Edges().edges.size());
  const MeshStats stats = ComputeMeshStats(once);
  EXPECT_EQ(stats.border_edges, 0u);
  EXPECT_EQ(stats.non_manifold_edges, 0u);
  EXPECT_EQ(stats.bbox.lo, sphere.Bounds().lo);
  EXPECT_EQ(stats.bbox.hi, sphere.Bounds().hi);
  // Same winding: every child's normal agrees with its parent's.
  for (size_t f = 0; f < sphere.triangles.size(); ++f) {
    for (int k = 0; k < 4; ++k) {
      EXPECT_GT(glm::dot(once.FaceNormals()[4 * f + k], sphere.FaceNormals()[f]), 0.999f);
    }
  }
}

TEST(Subdivide, OpenSquareKeepsItsBorder) {
  const Mesh square = MakeGroundSquare(0.0f, 1.0f, 2);
  EXPECT_EQ(ComputeMeshStats(SubdivideMidpoint(square)).border_edges,
            2 * square.Edges().border_edges);
}

TEST(Bench, RunsAndReportsEveryStage) {
  BenchOptions options;
  options.view.width = options.view.height = 64;
  options.frames = 3;
  const BenchResult r = RunBench(options);
  EXPECT_EQ(r.frames, 3);
  EXPECT_GT(r.triangles, 0u);
  EXPECT_GT(r.frame.median, 0.0);
  EXPECT_LE(r.frame.min, r.frame.median);
  EXPECT_LE(r.frame.median, r.frame.max);
  for (const char* stage :
       {"gbuffer", "shadow_map", "pcf", "shading", "object_lines", "image_lines", "composite"}) {
    EXPECT_TRUE(r.stages.count(stage)) << stage;
  }
  EXPECT_GT(r.peak_rss_mb, 0.0);
}

}  // namespace
}  // namespace campelo
