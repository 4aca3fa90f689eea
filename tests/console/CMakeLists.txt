fictel_add_test(test_console_unit SOURCES queues_test.cpp console_input_test.cpp
                console_operator_test.cpp LIBS fictel_test_alloc_counter LABELS unit)
# Over the loopback: real sockets, the server's thread, a client that stops reading.
find_package(Boost 1.74 REQUIRED)
fictel_add_test(test_console_server SOURCES console_server_test.cpp LIBS Boost::headers
                LABELS unit TIMEOUT 120)
set_source_files_properties(console_server_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

# The page in a real browser (Playwright driving Debian's chromium-headless-shell) against the
# built binary: web/tests/console.test.mjs (helpers.mjs shared). Screenshots go to console-artifacts/ in the build tree.
find_program(FICTEL_NODE node)
find_program(FICTEL_CHROMIUM chromium-headless-shell)
if(FICTEL_NODE AND FICTEL_CHROMIUM AND EXISTS ${CMAKE_SOURCE_DIR}/web/node_modules/playwright-core)
  add_test(NAME console_browser
           COMMAND ${FICTEL_NODE} --test --test-reporter=spec
                   ${CMAKE_SOURCE_DIR}/web/tests/console.test.mjs)
  # The two-arm console (bimanual-teleop): web/tests/console_two_arm.test.mjs.
  add_test(NAME console_browser_two_arm
           COMMAND ${FICTEL_NODE} --test --test-reporter=spec
                   ${CMAKE_SOURCE_DIR}/web/tests/console_two_arm.test.mjs)
  # Alone: a browser rendering in software beside the wall-clock network tests would disturb them.
  set_tests_properties(console_browser console_browser_two_arm PROPERTIES LABELS console TIMEOUT 300
    RUN_SERIAL TRUE ENVIRONMENT
    "FICTEL_CLI=$<TARGET_FILE:fictel_cli>;CHROMIUM=${FICTEL_CHROMIUM};FICTEL_CONSOLE_ARTIFACTS=${CMAKE_BINARY_DIR}/console-artifacts")
else()
  message(WARNING "console_browser test off: needs node, chromium-headless-shell and "
                  "web/node_modules (scripts/setup.sh installs them)")
endif()
# A recorded console session replayed through the closed loop (the contact scene, 2 × 6 s).
fictel_add_test(test_console_replay SOURCES session_recorder_test.cpp LABELS integration
                TIMEOUT 300)
fictel_add_test(test_console_rig_view SOURCES rig_view_test.cpp LIBS fictel_test_alloc_counter
                LABELS integration)
# The space mouse against a stand-in spacenavd on a scratch UNIX socket (libspnav's protocol).
fictel_add_test(test_console_space_mouse SOURCES space_mouse_test.cpp LABELS unit TIMEOUT 60)
# The console on the two-arm rig: both arms in the frame, the arm selection, coordination, stop.
fictel_add_test(test_console_two_arm SOURCES two_arm_rig_view_test.cpp
                LIBS fictel_test_alloc_counter LABELS integration TIMEOUT 300)
# A two-arm console session recorded and replayed (selections, coordination, STOP) on the rig.
fictel_add_test(test_console_two_arm_replay SOURCES two_arm_replay_test.cpp LABELS integration
                TIMEOUT 300)
