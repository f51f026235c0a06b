# The code blocks of README.md and docs/*.md, run as a reader would type them (run_blocks.py): one ctest
# test per markdown file, so that they run in parallel, each in a scratch folder of its own.
file(GLOB SEAHOP_DOCS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(doc ${PROJECT_SOURCE_DIR}/README.md ${SEAHOP_DOCS})
  get_filename_component(name ${doc} NAME_WE)
  if(doc STREQUAL ${PROJECT_SOURCE_DIR}/README.md)
    set(name top_README)  # docs/README.md is docs_README
  endif()
  add_test(NAME docs_${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_blocks.py ${doc}
                   --seahop $<TARGET_FILE:seahop> --pythonpath ${PROJECT_BINARY_DIR}/python
                   --python ${Python3_EXECUTABLE})
  # COST: started among the first on a clean tree (no timings yet), as the README's takes tens of seconds
  set_tests_properties(docs_${name} PROPERTIES TIMEOUT 600 LABELS docs COST 60)
endforeach()
