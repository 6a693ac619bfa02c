# Placeholder target: the notebooks_export library is specified by its own issue and builds on render/.
add_library(campelo_notebooks_export INTERFACE)
target_link_libraries(campelo_notebooks_export INTERFACE campelo_render)
