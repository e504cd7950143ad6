# The style test (style.clang_format): every C++ source under src/ and tests/
# is as .clang-format formats it. Run by ctest with -DCLANG_FORMAT and -DSOURCE_DIR.
file(GLOB_RECURSE sources "${SOURCE_DIR}/src/*.cpp" "${SOURCE_DIR}/src/*.h"
     "${SOURCE_DIR}/tests/*.cpp" "${SOURCE_DIR}/tests/*.h")
list(LENGTH sources count)
execute_process(COMMAND "${CLANG_FORMAT}" --dry-run --Werror ${sources}
                WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  string(REGEX MATCHALL "[^\n]*: error: code should be clang-formatted[^\n]*" lines "${out}")
  list(LENGTH lines n)
  list(SUBLIST lines 0 20 first)
  string(REPLACE ";" "\n" first "${first}")
  message(FATAL_ERROR "${n} place(s) not formatted as .clang-format says "
                      "(run: clang-format -i FILE, or git clang-format):\n${first}")
endif()
message(STATUS "${count} sources formatted as .clang-format says")
