find_package(GTest REQUIRED)

# The tests mirror the code: tests/core/, tests/render/<room>/, tests/calibrate/, tests/evaluate/,
# tests/survey/ (the end-to-end scripts of the executable stay here, beside their helpers).
add_executable(campelo_tests
  test_util.cpp
  core/file_util_test.cpp core/module_loader_test.cpp core/thinning_test.cpp
  render/scene/mesh_io_test.cpp render/scene/weld_crease_test.cpp render/scene/subdivide_test.cpp
  render/scene/gltf_test.cpp
  render/style/style_test.cpp
  render/sheet/paper_texture_test.cpp
  render/lines/object_lines_test.cpp render/lines/pen_strokes_test.cpp
  render/lines/suggestive_contours_test.cpp
  render/media/shadow_test.cpp render/media/hatching_test.cpp render/media/media_test.cpp
  render/media/drawing_hand_test.cpp render/media/dark_accents_test.cpp
  render/media/hatch_patches_test.cpp
  render/exemplar/by_example_test.cpp
  render/reference/reference_frame_test.cpp
  render/frame/passes_test.cpp render/frame/golden_test.cpp render/frame/tiled_render_test.cpp
  render/frame/view_choice_test.cpp render/frame/frame_buffers_test.cpp
  calibrate/calibrate_test.cpp
  evaluate/evaluate_test.cpp evaluate/profile_test.cpp evaluate/style_match_test.cpp
  evaluate/drawing_judge_test.cpp evaluate/evaluate_acceptance_test.cpp
  survey/survey_test.cpp survey/study_order_test.cpp survey/choice_analysis_test.cpp
  survey/study_fields_test.cpp core/jpeg_markers_test.cpp
  ${PROJECT_SOURCE_DIR}/core/large_pages.cpp)
target_link_libraries(campelo_tests PRIVATE campelo_warnings campelo_jobs campelo_render campelo_survey
  campelo_calibrate campelo_evaluate GTest::gtest GTest::gtest_main
  opencv_ximgproc)  # only core/thinning_test.cpp's reference
# The loadable modules the tests open (core/module_loader.h), also when only this target is built
# (scripts/sanitize.sh --unit): the window module otherwise comes with the executable.
add_dependencies(campelo_tests campelo_window)
target_compile_definitions(campelo_tests PRIVATE
  CAMPELO_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  CAMPELO_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  CAMPELO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Labels: `unit` (fast, in-process), `e2e` (the executable end to end), `slow` (reads the
# shared scans or runs external tools). `ctest -L unit -LE slow` is the quick subset.
include(GoogleTest)
gtest_discover_tests(campelo_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Shared*"
  PROPERTIES LABELS unit)
gtest_discover_tests(campelo_tests DISCOVERY_TIMEOUT 60
  TEST_FILTER "*Shared*:-ForcedChoiceShared.*:DeceptionShared.*" PROPERTIES LABELS "unit;slow")
# The benchmarks of the judge (a few hundred profiles and thousands of patches each): not
# `unit`, so the sanitizer run (-L unit) leaves them to the plain build; the code they run is
# the unit-tested DrawingFeatures and DrawingJudge.
gtest_discover_tests(campelo_tests DISCOVERY_TIMEOUT 60
  TEST_FILTER "ForcedChoiceShared.*:DeceptionShared.*" PROPERTIES LABELS "slow")

# The README's library example, built against the public face only.
add_executable(api_example api_example.cpp)
target_link_libraries(api_example PRIVATE campelo::campelo campelo_warnings)
add_test(NAME api_example COMMAND api_example)
set_tests_properties(api_example PROPERTIES LABELS unit)

# Output safety: report folders, device nodes, full disks, standard output, signals.
add_test(NAME output_safety
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/output_safety_test.sh $<TARGET_FILE:campelo> ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(output_safety PROPERTIES LABELS e2e)

# The scorer's forced choice with renders among the candidates (bench/forced_choice.sh).
add_test(NAME forced_choice_acceptance
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/forced_choice_acceptance.sh $<TARGET_FILE:campelo> ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(forced_choice_acceptance PROPERTIES SKIP_RETURN_CODE 77 LABELS "e2e;slow")

# The floor plan: includes and links run downward only (and the checker notices when not).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layers_run_downward
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers_checker_self_test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --self-test)
set_tests_properties(layers_run_downward layers_checker_self_test PROPERTIES LABELS unit)

# End-to-end checks of the executable: exit codes, messages, no partial output.
add_test(NAME cli_end_to_end
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:campelo> ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(cli_end_to_end PROPERTIES LABELS "e2e;slow")

# A JSON type error in every kind of input file: exit 2, the file and the dotted key named.
add_test(NAME bad_json_inputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_json_test.sh $<TARGET_FILE:campelo>)
set_tests_properties(bad_json_inputs PROPERTIES LABELS e2e)

# Reruns R (psych) on the shared votes when Rscript is installed and compares with the committed
# golden JSON; skipped (exit 77) otherwise.
add_test(NAME survey_r_golden
  COMMAND bash -c "command -v Rscript >/dev/null || exit 77; Rscript -e 'library(psych)' >/dev/null 2>&1 || exit 77; \
    Rscript ${CMAKE_CURRENT_SOURCE_DIR}/survey_golden.R ${PROJECT_SOURCE_DIR}/../shared/data/survey/votes.csv | \
    diff - ${CMAKE_CURRENT_SOURCE_DIR}/golden/survey_r.json")
set_tests_properties(survey_r_golden PROPERTIES SKIP_RETURN_CODE 77 LABELS "e2e;slow")

# The tuning window under Xvfb (skipped without xvfb-run).
add_test(NAME tune_script COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tune_test.sh $<TARGET_FILE:campelo>)
set_tests_properties(tune_script PROPERTIES LABELS e2e)

# Report folders exported as notebooks, validated and re-executed (skipped without Jupyter).
add_test(NAME notebooks_execute
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/notebook_test.sh $<TARGET_FILE:campelo> ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(notebooks_execute PROPERTIES SKIP_RETURN_CODE 77 LABELS "e2e;slow")

# The drawing media on Igea, Nefertiti and the bunny at 512² and 1024²: each statistic of the
# default render's figure (mask eroded 2 px, paper = the background) inside the drawings' range,
# measured with `campelo evaluate profile` (skipped without ../shared).
add_test(NAME media_statistics_in_drawings_range
  COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/media_profile.py $<TARGET_FILE:campelo>
    ${PROJECT_SOURCE_DIR}/../shared --check)
set_tests_properties(media_statistics_in_drawings_range PROPERTIES SKIP_RETURN_CODE 77 LABELS "e2e;slow")
# The pen strokes' line statistics that the default render meets (at a 450 px head height):
# stroke length p90 <= 250 px and end/middle width <= 0.8. The stroke ends per 100 px and the
# core tone are reported by `media_profile.py --lines` and not held here: README, Pen strokes.
add_test(NAME pen_line_statistics_in_drawings_range
  COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/media_profile.py $<TARGET_FILE:campelo>
    ${PROJECT_SOURCE_DIR}/../shared --lines --only dark_stroke_length_p90,dark_taper --check)
set_tests_properties(pen_line_statistics_in_drawings_range PROPERTIES SKIP_RETURN_CODE 77 LABELS "e2e;slow")
add_test(NAME readme_outputs_ignored COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_outputs_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(readme_outputs_ignored PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME input_schemas COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/schemas_test.py $<TARGET_FILE:campelo> ${PROJECT_SOURCE_DIR})
set_tests_properties(input_schemas PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME setup_script_generator COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup_script_test.sh ${PROJECT_SOURCE_DIR})
# `cmake --install` + find_package(campelo CONFIG) from a project outside the tree.
add_test(NAME install_and_find_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_and_find_package PROPERTIES LABELS "e2e;slow")
# The Python module (python/) with pytest, from the build tree.
if(CAMPELO_PYTHON)
  add_test(NAME python_module
    COMMAND ${CAMPELO_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_module PROPERTIES LABELS e2e ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CAMPELO=$<TARGET_FILE:campelo>;CAMPELO_SHARED=${PROJECT_SOURCE_DIR}/../shared")
endif()
# `campelo batch`: a manifest whole, sharded and merged, resumed, and refused when bad.
add_test(NAME batch_manifest_shards_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_test.sh $<TARGET_FILE:campelo>)
set_tests_properties(batch_manifest_shards_resume PROPERTIES LABELS e2e)
# scripts/slurm/ on a one-node Slurm cluster started by the test (skipped without root or Slurm).
add_test(NAME slurm_job_array
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:campelo> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_job_array PROPERTIES SKIP_RETURN_CODE 77 LABELS "e2e;slow" TIMEOUT 600)
# The Slurm script's task command quoted word by word, SHARDS a number (no Slurm needed).
add_test(NAME sbatch_quoting COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sbatch_quoting_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(sbatch_quoting PROPERTIES LABELS e2e TIMEOUT 60)
# survey serve + export over HTTP: a subject, 20 at once, bad requests, a SIGKILL and restart.
add_test(NAME study_server
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_server_test.py $<TARGET_FILE:campelo>
    ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(study_server PROPERTIES LABELS e2e TIMEOUT 300)
# survey serve in headless chromium through selenium (skipped without them); its screenshot of a
# question page is the README's: `tests/study_browser_test.py build/campelo ../shared
# docs/gallery/study_question.png` regenerates it.
add_test(NAME study_in_a_browser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_browser_test.py $<TARGET_FILE:campelo>
    ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(study_in_a_browser PROPERTIES SKIP_RETURN_CODE 77 LABELS "e2e;slow" TIMEOUT 300)
# A forced-choice study with consent and demographics, 12 simulated subjects in headless chromium.
add_test(NAME choice_study_in_a_browser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study_choice_browser_test.py $<TARGET_FILE:campelo>)
set_tests_properties(choice_study_in_a_browser PROPERTIES SKIP_RETURN_CODE 77 LABELS "e2e;slow" TIMEOUT 300)

# Every number the README quotes: the evaluate example and the gallery's counts as the commands
# print them today, the benchmark tables from bench/results/; and the README stays ≤ 400 lines.
add_test(NAME readme_numbers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_numbers_test.sh $<TARGET_FILE:campelo> ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/../shared)
set_tests_properties(readme_numbers PROPERTIES LABELS e2e)
