# The Python front end's tests (pytest, Debian's python3-pytest), when the module is built.
# Not in sanitizer builds: the extension would need the sanitizer's runtime loaded before
# the interpreter starts (the lead's ASan/TSan builds test the C++ parts).
if(TARGET _mindgraph AND NOT MINDGRAPH_SANITIZE)
  add_test(NAME python
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python PROPERTIES
    ENVIRONMENT "MINDGRAPH_BUILD_DIR=${PROJECT_BINARY_DIR};PYTHONPATH=${PROJECT_BINARY_DIR}/python"
    TIMEOUT 900)
elseif(TARGET _mindgraph)
  message(STATUS "MINDGRAPH_SANITIZE is set: the Python tests are not registered")
endif()
# pip install . into a fresh venv, offline (pip_install.sh): builds the module's part of the
# tree again in a copy (through ccache when there is one), so it takes minutes; label slow.
if(TARGET _mindgraph AND NOT MINDGRAPH_SANITIZE)
  find_program(MINDGRAPH_BASH bash)
  if(MINDGRAPH_BASH)
    add_test(NAME python_pip_install
      COMMAND ${MINDGRAPH_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/pip_install.sh ${PROJECT_SOURCE_DIR}
              ${CMAKE_CURRENT_BINARY_DIR}/pip_install)
    set_tests_properties(python_pip_install PROPERTIES TIMEOUT 1200 LABELS "python;slow")
  endif()
endif()
