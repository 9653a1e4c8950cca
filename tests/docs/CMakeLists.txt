# Every relative link and repository path named in README.md, docs/*.md and bench/README.md
# exists (check_links.py says what it checks); and the checker finds each kind of broken
# reference in a document made for it (data/broken.md: 4 broken, 5 fine).
set(check ${SURGE_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/../scripts/check_output.py)
add_test(NAME docs.links
         COMMAND ${check} --stdout-has " 0 missing"
                 -- ${SURGE_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py ${PROJECT_SOURCE_DIR})
# And every document the code cites (docs/design.md §3 in the solver's headers, ...) exists.
add_test(NAME docs.links.sources
         COMMAND ${check} --stdout-has "documents cited in the code, 0 missing"
                 -- ${SURGE_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py ${PROJECT_SOURCE_DIR} --sources)
add_test(NAME docs.links.finds_broken
         COMMAND ${check} --rc 1
                 --stdout-has "broken.md:6: link to ../../../docs/no_such_page.md: no such file"
                 --stdout-has "broken.md:7: link to ../../../docs/running.md#no-such-section: no heading '#no-such-section'"
                 --stdout-has "broken.md:7: examples/no_such_case.xml: no such file or folder"
                 --stdout-has "broken.md:8: solver/no_such_header.hpp: no such file or folder"
                 --stdout-has "4 missing"
                 -- ${SURGE_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/broken.md)

# docs/user_guide.md, every command in order in a fresh copy of the repository: with this
# build and simulated times capped at 0.2 s in the default suite; exactly as written, setup
# and build included, in the validation suite.
add_test(NAME docs.user_guide
         COMMAND ${SURGE_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_user_guide.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/guide --build ${CMAKE_BINARY_DIR} --cap 0.2)
set_tests_properties(docs.user_guide PROPERTIES TIMEOUT 900 RESOURCE_LOCK xvfb)
add_test(NAME docs.user_guide.full
         COMMAND ${SURGE_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_user_guide.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/guide_full --full)
set_tests_properties(docs.user_guide.full PROPERTIES TIMEOUT 5400 LABELS validation RESOURCE_LOCK xvfb)
