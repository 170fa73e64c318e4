# The user documentation's tests: the links of README.md and docs/*.md, the
# examples of docs/*.md read by poecal, and the fleet script of docs/fleet.md.
# Debian's python (package python3), not whichever python3 is first on PATH.
set(POECAL_PYTHON3 /usr/bin/python3 CACHE FILEPATH "Debian's python3, for the documentation tests")

add_test(NAME DocsLinks COMMAND ${POECAL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py ${PROJECT_SOURCE_DIR})
add_test(NAME DocsLinksSelfTest COMMAND ${POECAL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py --self-test)
add_test(NAME DocsExamples
         COMMAND ${POECAL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_examples.py ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:poecal>)
# GNU parallel and jq (Debian packages parallel and jq) run the script.
add_test(NAME DocsFleet
         COMMAND ${POECAL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_fleet.py $<TARGET_FILE:poecal>
                 ${PROJECT_SOURCE_DIR}/examples/fleet/calibrate_fleet.sh)
