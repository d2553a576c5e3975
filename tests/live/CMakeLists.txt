# The live page in a real browser (tests/live/browser): Debian's chromium driven by
# puppeteer-core, installed by run_browser_test.sh from the committed lockfile into
# tests/live/browser/node_modules (ignored). Screenshots: build/tests/live/screenshots.
# A missing chromium fails the test (never a skip): .ci/install-deps.sh installs it.
if(TARGET mindgraph)
  add_test(NAME live_browser
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_browser_test.sh $<TARGET_FILE:mindgraph>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
  set_tests_properties(live_browser PROPERTIES TIMEOUT 600 LABELS "live;browser")
  # The arena on the live page and in `mindgraph view` (arena_page.test.js).
  add_test(NAME live_browser_arena
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_browser_test.sh $<TARGET_FILE:mindgraph>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/screenshots arena_page.test.js)
  set_tests_properties(live_browser_arena PROPERTIES TIMEOUT 600 LABELS "live;browser")
endif()
