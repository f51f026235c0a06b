# Every example program is run once into a scratch folder and must exit 0 and write something.
foreach(example ${SEAHOP_EXAMPLES})
  add_test(NAME ${example}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${example}>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${example}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)
  set_tests_properties(${example} PROPERTIES TIMEOUT 300)
endforeach()
