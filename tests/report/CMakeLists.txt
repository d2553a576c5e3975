# Python tests of the report generator (cli/report/): the files it writes
# (test_report.py), the checks of the paper's findings (test_findings.py), the figure
# set (test_figures.py) and the episodic protocol's folders, any world (test_episodic.py).
# Self-contained: tests/CMakeLists.txt only needs `add_subdirectory(report)`. They run with Debian's interpreter, which has python3-numpy,
# python3-matplotlib and python3-yaml (not a pyenv/venv python from PATH); they are
# unittest files (pytest runs them too, where it is installed). Each takes seconds.
get_filename_component(MINDGRAPH_REPORT_DIR
  "${CMAKE_CURRENT_SOURCE_DIR}/../../cli/report" ABSOLUTE)

if(EXISTS /usr/bin/python3)
  set(report_env
    "MINDGRAPH_REPORT_SCRIPT=${MINDGRAPH_REPORT_DIR}/mindgraph_report.py"
    "MINDGRAPH_FAKE_RUN_SCRIPT=${MINDGRAPH_REPORT_DIR}/make_fake_run.py"
    "MINDGRAPH_FAKE_EPISODIC_SCRIPT=${MINDGRAPH_REPORT_DIR}/make_fake_episodic_run.py"
    "MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mplconfig")
  if(TARGET mindgraph)  # the architecture graphs are drawn by the program
    list(APPEND report_env "MINDGRAPH_BIN=$<TARGET_FILE:mindgraph>")
  endif()
  foreach(name files findings figures multi_agent episodic results arena)
    set(script ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
    if(name STREQUAL "files")
      set(script ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py)
    endif()
    add_test(NAME report.${name} COMMAND /usr/bin/python3 ${script})
    set_tests_properties(report.${name} PROPERTIES
      ENVIRONMENT "${report_env}"
      SKIP_RETURN_CODE 77    # numpy or matplotlib missing
      TIMEOUT 600
      LABELS "report;python")
  endforeach()
else()
  message(STATUS "report tests not registered: /usr/bin/python3 not found")
endif()

# cli/report/mgreport/variants.py (a sweep's runs by grid variant): pytest, with Debian's interpreter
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
