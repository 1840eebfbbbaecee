# libFuzzer targets (preset "fuzz": clang, ASan + UBSan). Each runs as a CTest test for a bounded
# time on a seed corpus of real files, label "fuzz". A fuzz_<name>.cpp here becomes fuzz_<name>;
# its seeds are the files listed in fuzz_<name>_SEEDS below (relative to ../shared/data).
get_filename_component(shared_data "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(SCANTAG_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under CTest")

set(fuzz_ply_SEEDS clouds/pdal-edgecases/simple_binary.ply clouds/pdal-edgecases/simple_text.ply
    clouds/pdal-edgecases/mesh.ply clouds/pdal-edgecases/text_extradim.ply)
set(fuzz_ptx_SEEDS ptx/pdal/1.2-with-color.ptx ptx/pdal/no-color.ptx ptx/pdal/multiple-and-transform.ptx)
set(fuzz_e57_SEEDS e57/cry-inc/tinyCartesianFloatRgb.e57 e57/cry-inc/tiny_spherical.e57 e57/libe57format-testdata/bunnyInt32.e57)
set(fuzz_las_SEEDS las/laspy/simple1_1.las las/laspy/simple1_4.las las/laspy/1_4_w_evlr.las)
set(fuzz_pcd_SEEDS clouds/pdal-edgecases/utm17_space.pcd clouds/pdal-edgecases/autzen-utm.pcd clouds/pcl-room-scans/room_scan1.pcd)
set(fuzz_ascii_SEEDS clouds/pdal-edgecases/test.pts clouds/pdal-edgecases/crlf_test.txt clouds/pdal-edgecases/quoted.txt)
set(fuzz_riglog_SEEDS)
# RFID (h-rfid): the payload decoder, the canonical tag table, reader CSVs and LLRP captures. The
# tag-table and reader-CSV seeds come from the shared data and from docs/formats/samples.
set(fuzz_tag_payload_SEEDS)
set(fuzz_tag_table_SEEDS)
set(fuzz_reader_csv_SEEDS rfid/llrp-captures/ro_access_report_stream_45msgs.decoded.csv
    rfid/epc-tds-vectors/real_observed_epcs_decoded.csv)
set(fuzz_llrp_SEEDS rfid/llrp-captures/ro_access_report_stream_45msgs.bin
    rfid/llrp-captures/get_reader_config_response_impinj.bin rfid/llrp-captures/reader_event_notification_captured.bin)
set(fuzz_tag_payload_SAMPLES tag_payload_wall.bin)
set(fuzz_tag_table_SAMPLES tags_sample.csv)
set(fuzz_reader_csv_SAMPLES reader_export_sample.csv user_memory_log_sample.csv)
set(fuzz_project_SEEDS) # builds its own template project; inputs are patches to it

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE scantag::core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  file(MAKE_DIRECTORY ${corpus})
  foreach(seed ${${name}_SEEDS})
    if(EXISTS ${shared_data}/${seed})
      file(COPY ${shared_data}/${seed} DESTINATION ${corpus})
    endif()
  endforeach()
  foreach(sample ${${name}_SAMPLES})
    file(COPY ${PROJECT_SOURCE_DIR}/docs/formats/samples/${sample} DESTINATION ${corpus})
  endforeach()
  add_test(NAME ${name}
           COMMAND ${name} -max_total_time=${SCANTAG_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=4096
                   -max_len=262144 -print_final_stats=1 ${corpus})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
