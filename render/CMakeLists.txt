# render/: the paper's §3 renderer (lines §3.3, shading §3.4, shadows §3.5, composition §3.6).
add_library(campelo_render
  bench.cpp camera.cpp composite.cpp csv.cpp file_util.cpp gbuffer.cpp image.cpp image_lines.cpp mesh.cpp
  mesh_builder.cpp mesh_io.cpp obj_reader.cpp object_lines.cpp ply_reader.cpp plot_canvas.cpp procedural.cpp
  ray_scene.cpp render_job.cpp renderer.cpp shading.cpp shadow_map.cpp stl_reader.cpp style.cpp
  provenance.cpp subdivide.cpp svg_writer.cpp tune_session.cpp)
target_include_directories(campelo_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(campelo_render
  PUBLIC glm::glm nlohmann_json::nlohmann_json
  PRIVATE embree OpenImageIO::OpenImageIO TBB::tbb ${OpenCV_LIBS})
