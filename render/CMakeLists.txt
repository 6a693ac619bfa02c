# render/: the paper's §3 renderer (lines §3.3, shading §3.4, shadows §3.5, composition §3.6),
# in rooms in the order a frame is made (docs/design/render_rooms.md; tests/check_layers.py holds
# the order): a room includes only the rooms before it, and lines/ and media/ never each other.
add_library(campelo_render
  # scene/
  scene/crease_normals.cpp scene/gltf_reader.cpp scene/mesh.cpp scene/mesh_builder.cpp
  scene/mesh_io.cpp scene/mesh_weld.cpp scene/mesh_writers.cpp scene/obj_reader.cpp
  scene/ply_reader.cpp scene/procedural.cpp scene/stl_reader.cpp scene/subdivide.cpp
  # style/
  style/style.cpp style/style_schema.cpp
  # view/
  view/camera.cpp view/view.cpp
  # sheet/
  sheet/paper_texture.cpp sheet/stroke_raster.cpp
  # gbuffer/
  gbuffer/gbuffer.cpp gbuffer/ray_scene.cpp
  # lines/
  lines/image_lines.cpp lines/object_lines.cpp lines/pen_strokes.cpp lines/suggestive_contours.cpp
  # media/
  media/hatch_patches.cpp media/hatching.cpp media/heightening.cpp media/shading.cpp media/shadow_map.cpp
  media/tone_table.cpp media/wash.cpp
  # composite/
  composite/composite.cpp
  # output/
  output/svg_writer.cpp
  # exemplar/
  exemplar/by_example.cpp exemplar/exemplar_guides.cpp exemplar/patch_synthesis.cpp
  # reference/
  reference/plain_stages.cpp reference/reference_frame.cpp
  # frame/
  frame/render_api.cpp frame/renderer.cpp frame/tiled_render.cpp frame/view_choice.cpp)
target_link_libraries(campelo_render
  PUBLIC campelo_core
  PRIVATE campelo_warnings embree TBB::tbb TinyGLTF::TinyGLTF opencv_core opencv_imgproc)
