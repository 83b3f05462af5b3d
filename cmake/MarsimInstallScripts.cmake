# What cmake --install puts beside the compiled tools (docs/install.md):
#   P/bin/marsim-run     scripts/run.sh, the launcher: the tools of P/bin, no setup
#   P/bin/marsim-spy     scripts/spy.sh: lcm-spy with P/share/java/marsim_types.jar
#   P/bin/marsim-view    a link to P/share/marsim/view/marsim-view, beside its page
#                        and three.js (when view/node_modules has it, scripts/setup.sh)
#   P/share/marsim/python  the Python message types (marsim/) and marsim_log.py:
#                        PYTHONPATH=P/share/marsim/python
# The installed scripts know they are installed by P/share/marsim/VERSION
# (they expect the default layout: bin/ and share/ side by side).
set(share ${MARSIM_INSTALL_DATA_DIR})
install(PROGRAMS ${CMAKE_SOURCE_DIR}/scripts/run.sh DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME marsim-run)
install(PROGRAMS ${CMAKE_SOURCE_DIR}/scripts/spy.sh DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME marsim-spy)
install(FILES ${CMAKE_SOURCE_DIR}/scripts/tool_info.sh DESTINATION ${share}/scripts)

install(PROGRAMS ${CMAKE_SOURCE_DIR}/view/marsim-view DESTINATION ${share}/view)
install(FILES ${CMAKE_SOURCE_DIR}/view/run_view.sh DESTINATION ${share}/view)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/view/web/ DESTINATION ${share}/view/web)
file(RELATIVE_PATH view_link /P/${CMAKE_INSTALL_BINDIR} /P/${share}/view/marsim-view)
install(CODE "file(CREATE_LINK ${view_link}
                \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/marsim-view\" SYMBOLIC)
              message(STATUS \"Installing: \${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/marsim-view -> ${view_link}\")")
# Of three.js (MIT, its LICENSE with it), only what the page loads (view/web/index.html's import map).
set(three ${CMAKE_SOURCE_DIR}/view/node_modules/three)
set(three_dest ${share}/view/node_modules/three)
install(FILES ${three}/LICENSE ${three}/package.json DESTINATION ${three_dest} OPTIONAL)
install(FILES ${three}/build/three.module.js ${three}/build/three.core.js DESTINATION ${three_dest}/build OPTIONAL)
install(FILES ${three}/examples/jsm/controls/OrbitControls.js DESTINATION ${three_dest}/examples/jsm/controls OPTIONAL)
set(three_lines Line2 LineGeometry LineMaterial LineSegments2 LineSegmentsGeometry)
list(TRANSFORM three_lines PREPEND ${three}/examples/jsm/lines/)
list(TRANSFORM three_lines APPEND .js)
install(FILES ${three_lines} DESTINATION ${three_dest}/examples/jsm/lines OPTIONAL)

install(DIRECTORY ${MARSIM_PYTHON_DIR}/marsim DESTINATION ${share}/python FILES_MATCHING PATTERN "*.py"
        PATTERN __pycache__ EXCLUDE)
install(FILES ${MARSIM_PYTHON_DIR}/marsim_log.py DESTINATION ${share}/python)
