# Tests of the documentation: links that resolve, configuration keys that are documented and,
# with the tool built, the defaults `graphgain explore --print-config` prints.
# tests/scripts/check_docs.py uses Python's standard library only.
set(GG_CHECK_DOCS_ARGS --root ${PROJECT_SOURCE_DIR})
if(GG_BUILD_TOOLS)
  list(APPEND GG_CHECK_DOCS_ARGS --graphgain $<TARGET_FILE:graphgain>)
endif()
add_test(NAME docs_check
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/scripts/check_docs.py ${GG_CHECK_DOCS_ARGS})
set_tests_properties(docs_check PROPERTIES LABELS docs)
