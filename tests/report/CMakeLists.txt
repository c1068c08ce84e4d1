# Tests for report/: the text, JSON and SARIF printers.
biimaps_test(report_unit_test
  SOURCES diagnostic_printer_test.cc json_output_test.cc sarif_output_test.cc
    source_cache_test.cc
  LIBS biimaps_report)
target_compile_definitions(report_unit_test PRIVATE
  BIIMAPS_DOCS_URL="${BIIMAPS_DOCS_URL}")
