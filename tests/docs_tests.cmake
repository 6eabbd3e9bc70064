# Tests of the documentation: links that resolve and configuration keys that are documented.
# tests/scripts/check_docs.py uses Python's standard library only; it reads the source tree, so
# it runs in the build of any configuration.
add_test(NAME docs_check
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/scripts/check_docs.py
                 --root ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_check PROPERTIES LABELS docs)
