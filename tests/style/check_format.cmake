# The C++ sources of the repository follow its .clang-format:
#   cmake -DCLANG_FORMAT=/usr/bin/clang-format -DSOURCE_DIR=<repo> -P check_format.cmake
# fails naming every file clang-format would change (clang-format --dry-run -Werror).
# To reformat: clang-format -i $(git ls-files '*.cpp' '*.hpp').
foreach(dir codegen examples frameworks tests)
  file(GLOB_RECURSE found "${SOURCE_DIR}/${dir}/*.cpp" "${SOURCE_DIR}/${dir}/*.hpp")
  list(APPEND sources ${found})
endforeach()
list(LENGTH sources count)
if(count EQUAL 0)
  message(FATAL_ERROR "no C++ sources under ${SOURCE_DIR}")
endif()
set(unformatted "")
foreach(f IN LISTS sources)
  execute_process(COMMAND "${CLANG_FORMAT}" --style=file --dry-run -Werror "${f}"
                  RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(NOT status EQUAL 0)
    file(RELATIVE_PATH rel "${SOURCE_DIR}" "${f}")
    list(APPEND unformatted "${rel}")
  endif()
endforeach()
if(unformatted)
  list(LENGTH unformatted bad)
  list(JOIN unformatted "\n  " listing)
  message(FATAL_ERROR "${bad} of ${count} C++ files do not follow .clang-format (clang-format -i FILE):\n  ${listing}")
endif()
message(STATUS "${count} C++ files follow .clang-format")
