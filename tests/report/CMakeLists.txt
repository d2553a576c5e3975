# Python test of the report generator (cli/report/mindgraph_report.py).
# Self-contained: tests/CMakeLists.txt only needs `add_subdirectory(report)`.
# The report runs with Debian's interpreter, which has python3-numpy and
# python3-matplotlib (not a pyenv/venv python from PATH).
get_filename_component(MINDGRAPH_REPORT_DIR
  "${CMAKE_CURRENT_SOURCE_DIR}/../../cli/report" ABSOLUTE)

if(EXISTS /usr/bin/python3)
  add_test(NAME report.python
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py
            --report ${MINDGRAPH_REPORT_DIR}/mindgraph_report.py)
  set_tests_properties(report.python PROPERTIES
    ENVIRONMENT "MINDGRAPH_REPORT_SCRIPT=${MINDGRAPH_REPORT_DIR}/mindgraph_report.py;MINDGRAPH_FAKE_RUN_SCRIPT=${MINDGRAPH_REPORT_DIR}/make_fake_run.py;MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mplconfig"
    SKIP_RETURN_CODE 77    # numpy or matplotlib missing
    TIMEOUT 600
    LABELS "report;python")
else()
  message(STATUS "report.python test not registered: /usr/bin/python3 not found")
endif()

# cli/report/variants.py (a sweep's runs by grid variant): pytest, with Debian's interpreter
# (python3-pytest; .ci/install-deps.sh installs it).
if(EXISTS /usr/bin/python3)
  add_test(NAME report.variants
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_variants.py)
  set_tests_properties(report.variants PROPERTIES
    ENVIRONMENT "MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mplconfig"
    TIMEOUT 600
    LABELS "report;python")
endif()
