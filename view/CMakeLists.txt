# The live view (marsim-view, docs/view.md) needs no build; its test runs a
# flight through scripts/run.sh --view and watches it in headless Chromium.
add_test(NAME view.browser COMMAND bash ${MARSIM_SOURCE_DIR}/tests/view_browser.sh)
set_tests_properties(view.browser PROPERTIES COST 102
  ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR};MARSIM_PYTHON_DIR=${MARSIM_PYTHON_DIR}"
  TIMEOUT 360 LABELS system SKIP_RETURN_CODE 77)  # two runs watched: TSI, then RKF78
# Without a browser: the relay out of a run's namespace and the log replay.
add_test(NAME view.relay_and_replay COMMAND bash ${MARSIM_SOURCE_DIR}/tests/view_relay.sh)
set_tests_properties(view.relay_and_replay PROPERTIES
  ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR};MARSIM_PYTHON_DIR=${MARSIM_PYTHON_DIR}"
  TIMEOUT 120 LABELS system)
# Forged packets and connections: bounded memory and threads, the real run kept.
add_test(NAME view.hostile COMMAND bash ${MARSIM_SOURCE_DIR}/tests/view_hostile.sh)
set_tests_properties(view.hostile PROPERTIES COST 15
  ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR};MARSIM_PYTHON_DIR=${MARSIM_PYTHON_DIR}"
  TIMEOUT 120 LABELS system)
# run.sh --view with the view held: the results are final and printed while it serves.
add_test(NAME view.result_while_held COMMAND bash ${MARSIM_SOURCE_DIR}/tests/view_result.sh)
set_tests_properties(view.result_while_held PROPERTIES
  ENVIRONMENT "BUILD_DIR=${CMAKE_BINARY_DIR};MARSIM_PYTHON_DIR=${MARSIM_PYTHON_DIR}"
  TIMEOUT 120 LABELS system)
