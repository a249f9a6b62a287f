# Every `$ ` example of README.md and docs/*.md run in a scratch folder and its output compared with the
# page (tests/docs/doc_examples_test.py says what it runs and which markers it accepts).
add_test(NAME doc_examples
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_examples_test.py --tracer $<TARGET_FILE:tracer>
                 --root ${PROJECT_SOURCE_DIR})
set_tests_properties(doc_examples PROPERTIES TIMEOUT 300)
