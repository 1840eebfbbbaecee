# libFuzzer targets (preset "fuzz": clang, ASan + UBSan, core instrumented for coverage). A
# fuzz_<name>.cpp here becomes fuzz_<name>, with three CTest tests (label "fuzz"):
#   fuzz_<name>              a bounded run from the stored corpus corpus/fuzz_<name>.tar.gz (kept in
#                            the repository, minimised by installer/run-fuzz.sh; extracted here
#                            at configure time into stored/fuzz_<name>/) plus the real files
#                            listed in fuzz_<name>_SEEDS (relative to ../shared/data), with the
#                            dictionary dict/fuzz_<name>.dict when there is one;
#   fuzz_<name>_coverage     fails when the binary has fewer coverage counters, or the stored corpus
#                            reaches fewer edges, than coverage-floors.txt says (check-coverage.sh);
#   fuzz_<name>_regressions  every input in regressions/fuzz_<name>/ (each once a crash) runs clean.
get_filename_component(shared_data "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(SCANTAG_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under CTest")

# Every real file of the target's kinds up to 256 KiB seeds it (globs relative to ../shared/data).
set(fuzz_ply_SEEDS clouds/*.ply)
set(fuzz_ptx_SEEDS ptx/*.ptx)
set(fuzz_e57_SEEDS e57/*.e57)
set(fuzz_las_SEEDS las/*.las las/*.laz)
set(fuzz_pcd_SEEDS clouds/*.pcd)
set(fuzz_ascii_SEEDS clouds/*.pts clouds/*.txt clouds/*.xyz lidar2d/*.csv)
set(fuzz_riglog_SEEDS lidar2d/*.csv lidar2d/*.txt)
# RFID (h-rfid): the payload decoder, the canonical tag table, reader CSVs and LLRP captures. The
# tag-table and reader-CSV seeds come from the shared data and from docs/formats/samples.
set(fuzz_tag_payload_SEEDS)
set(fuzz_tag_table_SEEDS)
set(fuzz_reader_csv_SEEDS rfid/*.csv)
set(fuzz_llrp_SEEDS rfid/*.bin)
set(fuzz_tag_payload_SAMPLES tag_payload_wall.bin)
set(fuzz_tag_table_SAMPLES tags_sample.csv)
set(fuzz_reader_csv_SAMPLES reader_export_sample.csv user_memory_log_sample.csv)
set(fuzz_project_SEEDS) # builds its own template project; inputs are patches to it

set(fuzz_riglog_SAMPLES rig_rotating_sample.csv rig_trolley_sample.csv)
set(fuzz_corrections_SAMPLES corrections_sample.json)
# model.json, poses.json, picks, robot inputs, parameter JSON and detection scenes start from their
# stored corpora alone (written from the formats' documents and the simulator's output).

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE scantag::core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  if(name STREQUAL "fuzz_corrections")
    target_compile_definitions(${name} PRIVATE SCANTAG_FUZZ_SAMPLE_MODEL="${CMAKE_CURRENT_SOURCE_DIR}/data/sample_model.json")
  endif()
  # The first corpus folder is where libFuzzer writes what it finds; the stored one stays as it is.
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  # One archive per target keeps thousands of small inputs out of the tree (1.2 MB for all).
  set(stored ${CMAKE_CURRENT_BINARY_DIR}/stored/${name})
  set(archive ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}.tar.gz)
  file(REMOVE_RECURSE ${stored})
  file(MAKE_DIRECTORY ${corpus} ${stored})
  if(EXISTS ${archive})
    file(ARCHIVE_EXTRACT INPUT ${archive} DESTINATION ${stored})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${archive})
  endif()
  foreach(glob ${${name}_SEEDS})
    file(GLOB_RECURSE seeds ${shared_data}/${glob})
    foreach(seed ${seeds})
      file(SIZE ${seed} bytes)
      if(bytes LESS_EQUAL 262144)
        file(COPY ${seed} DESTINATION ${corpus})
      endif()
    endforeach()
  endforeach()
  foreach(sample ${${name}_SAMPLES})
    if(EXISTS ${PROJECT_SOURCE_DIR}/docs/formats/samples/${sample})
      file(COPY ${PROJECT_SOURCE_DIR}/docs/formats/samples/${sample} DESTINATION ${corpus})
    endif()
  endforeach()
  set(dict_arg)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
    set(dict_arg -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
  endif()
  add_test(NAME ${name}
           COMMAND ${name} -max_total_time=${SCANTAG_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=4096
                   -max_len=262144 -print_final_stats=1 ${dict_arg} ${corpus} ${stored})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  add_test(NAME ${name}_coverage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-coverage.sh $<TARGET_FILE:${name}> ${stored}
                   ${CMAKE_CURRENT_SOURCE_DIR}/coverage-floors.txt ${name})
  set_tests_properties(${name}_coverage PROPERTIES LABELS fuzz TIMEOUT 300)
  file(GLOB regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  if(regressions)
    add_test(NAME ${name}_regressions COMMAND ${name} -timeout=10 -rss_limit_mb=4096 ${regressions})
    set_tests_properties(${name}_regressions PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endforeach()
