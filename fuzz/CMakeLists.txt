# fuzz/: libFuzzer harnesses for every reader of user files (`-DCAMPELO_FUZZ=ON` with clang;
# scripts/fuzz.sh builds and runs them). The libraries are built with the same sanitizers.
set(CAMPELO_FUZZERS mesh_ply mesh_obj mesh_stl mesh_glb style_json guides_json guides_csv guides_svg
  pairs_json regions_json votes_csv published_csv published_subjects_csv image_png image_ppm
  survey_report_json evaluation_report_json calibration_report_json tune_script)
foreach(name ${CAMPELO_FUZZERS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE campelo_core campelo_render campelo_calibrate
    campelo_evaluate campelo_survey campelo_notebooks_export campelo_jobs campelo_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
