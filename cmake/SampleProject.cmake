# The sample project: a furnished room simulated with a fixed seed, registered from its picks and
# its structure detected by scantag-cli, so `scantag build/<preset>/sample/model.json` opens a
# registered room with its walls and openings.
set(SCANTAG_SAMPLE_DIR ${CMAKE_BINARY_DIR}/sample)
set(sample_scans ${SCANTAG_SAMPLE_DIR}/scan_00.ply ${SCANTAG_SAMPLE_DIR}/scan_01.ply ${SCANTAG_SAMPLE_DIR}/scan_02.ply)
add_custom_command(
  OUTPUT ${SCANTAG_SAMPLE_DIR}/model.json ${sample_scans}
  COMMAND scantag-sim --out ${SCANTAG_SAMPLE_DIR} --seed 2012 --layout L --scans 3 --step-deg 0.2 --formats ply
  COMMAND scantag-cli run ${sample_scans} --picks ${SCANTAG_SAMPLE_DIR}/picks.csv
          --tags ${SCANTAG_SAMPLE_DIR}/tags.csv --detect --out ${SCANTAG_SAMPLE_DIR}
  DEPENDS scantag-sim scantag-cli
  COMMENT "Simulating, registering and detecting the structure of the sample room"
  VERBATIM)
add_custom_target(sample ALL DEPENDS ${SCANTAG_SAMPLE_DIR}/model.json)
install(DIRECTORY ${SCANTAG_SAMPLE_DIR}/ DESTINATION share/scantag/sample)
