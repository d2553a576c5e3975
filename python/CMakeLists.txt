# The Python front end (docs/python.md): a pybind11 extension `_mindgraph` over the
# experiment library, and the pure-Python package `mindgraph` around it. Built into
# build/python/mindgraph (PYTHONPATH=build/python), installed under
# <prefix>/lib/python3/dist-packages/mindgraph (Debian's layout for /usr/bin/python3).
file(GLOB MINDGRAPH_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# Link-time optimisation through CMake's IPO (-flto=auto, parallel) rather than pybind11's
# own plain -flto, whose serial LTRANS step prints a warning at every link; Release only.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_mindgraph ${MINDGRAPH_PY_SOURCES})
set_target_properties(_mindgraph PROPERTIES INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
target_link_libraries(_mindgraph PRIVATE mindgraph::grid_protocols Threads::Threads)
set(MINDGRAPH_PY_DIR ${PROJECT_BINARY_DIR}/python/mindgraph)
set(MINDGRAPH_PY_INSTALL_DIR lib/python3/dist-packages/mindgraph)
set_target_properties(_mindgraph PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${MINDGRAPH_PY_DIR}
  # From <prefix>/lib/python3/dist-packages/mindgraph to <prefix>/<libdir>.
  INSTALL_RPATH "$ORIGIN/../../../../${CMAKE_INSTALL_LIBDIR}")
if(MINDGRAPH_PYTHON_WHEEL)  # setup.py: the libraries sit beside the module
  set_target_properties(_mindgraph PROPERTIES INSTALL_RPATH "$ORIGIN")
endif()
# The pure-Python files are copied next to the extension at build time (not configure
# time), so editing one and rebuilding is enough.
file(GLOB MINDGRAPH_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mindgraph/*.py)
set(MINDGRAPH_PY_COPIES)
foreach(f ${MINDGRAPH_PY_FILES})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${MINDGRAPH_PY_DIR}/${n}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${MINDGRAPH_PY_DIR}/${n}
    DEPENDS ${f})
  list(APPEND MINDGRAPH_PY_COPIES ${MINDGRAPH_PY_DIR}/${n})
endforeach()
add_custom_target(mindgraph_python_package ALL DEPENDS ${MINDGRAPH_PY_COPIES})
add_dependencies(_mindgraph mindgraph_python_package)
install(TARGETS _mindgraph LIBRARY DESTINATION ${MINDGRAPH_PY_INSTALL_DIR})
install(FILES ${MINDGRAPH_PY_FILES} DESTINATION ${MINDGRAPH_PY_INSTALL_DIR})
