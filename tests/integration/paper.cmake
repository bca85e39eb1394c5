# The paper's studies (docs/model.md section 11, docs/paper_studies.md): launch_scripts/paper_figures.sh
# regenerates figs 4-9 from config/scenarios/paper/ and the script asserts the paper's trends on
# them. Included by tests/integration/CMakeLists.txt.
leanguard_script_test(paper_trends ${CMAKE_CURRENT_SOURCE_DIR}/paper_trends.sh TIMEOUT 600)
