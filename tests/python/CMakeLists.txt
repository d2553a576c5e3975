# The Python front end's tests (pytest, Debian's python3-pytest), when the module is built.
if(TARGET _mindgraph)
  add_test(NAME python
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python PROPERTIES
    ENVIRONMENT "MINDGRAPH_BUILD_DIR=${PROJECT_BINARY_DIR};PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    TIMEOUT 900)
endif()
