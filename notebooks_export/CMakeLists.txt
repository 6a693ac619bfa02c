# notebooks_export/: report folders as Jupyter notebooks (nbformat 4) that run.
add_library(campelo_notebooks_export notebook_export.cpp)
target_include_directories(campelo_notebooks_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(campelo_notebooks_export PUBLIC campelo_render nlohmann_json::nlohmann_json)
