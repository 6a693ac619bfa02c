# render/: the paper's §3 renderer (lines §3.3, shading §3.4, shadows §3.5, composition §3.6).
add_library(campelo_render
  camera.cpp composite.cpp gbuffer.cpp gltf_reader.cpp hatching.cpp heightening.cpp image_lines.cpp mesh.cpp mesh_builder.cpp crease_normals.cpp view_choice.cpp mesh_io.cpp mesh_weld.cpp mesh_writers.cpp
  obj_reader.cpp object_lines.cpp paper_texture.cpp pen_strokes.cpp ply_reader.cpp procedural.cpp ray_scene.cpp renderer.cpp
  shading.cpp shadow_map.cpp stl_reader.cpp stroke_raster.cpp style.cpp style_schema.cpp
  subdivide.cpp suggestive_contours.cpp svg_writer.cpp tiled_render.cpp tone_table.cpp view.cpp wash.cpp)
target_link_libraries(campelo_render
  PUBLIC campelo_core
  PRIVATE campelo_warnings embree TBB::tbb TinyGLTF::TinyGLTF opencv_core opencv_imgproc)
