# notebooks_export/: report folders as Jupyter notebooks (nbformat 4) that run.
# The Python code cells live in snippets/*.py and are compiled in as string literals.
file(GLOB snippet_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/snippets/*.py)
set(snippets_inc "")
foreach(file ${snippet_files})
  get_filename_component(name ${file} NAME_WE)
  file(READ ${file} text)
  string(APPEND snippets_inc "{\"${name}\", R\"campelo_py(${text})campelo_py\"},\n")
endforeach()
# Written through a copy so that an unchanged snippet set does not rebuild the library.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/snippets.inc.new "${snippets_inc}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/snippets.inc.new
  ${PROJECT_BINARY_DIR}/generated/notebooks_export/snippets.inc COPYONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${snippet_files})

add_library(campelo_notebooks_export notebook_export.cpp notebook_cells.cpp survey_notebook.cpp
  calibration_notebook.cpp evaluation_notebook.cpp)
target_link_libraries(campelo_notebooks_export PUBLIC campelo_core PRIVATE campelo_warnings)
