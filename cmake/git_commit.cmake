# Run at every build (target mh_git_commit): writes OUT, a header defining
# MHBENCH_GIT_COMMIT as the checked-out commit, with "-dirty" when the working
# tree has uncommitted changes to tracked files or untracked (not ignored)
# files under the source folders, and MHBENCH_UNTRACKED_SOURCES, those
# untracked files separated by '\n'. OUT is touched only when a value changes,
# so a new commit recompiles build_info.cpp alone.
execute_process(COMMAND git describe --always --abbrev=12 --dirty
  WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT commit)
  set(commit "unknown")
endif()
set(untracked "")
if(NOT commit STREQUAL "unknown")
  execute_process(COMMAND git status --porcelain --untracked-files=all --
                          optimizers cec2022 planning experiments tools tests benchmarks python cmake CMakeLists.txt
    WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE status ERROR_QUIET)
  string(REPLACE "\n" ";" lines "${status}")
  foreach(line IN LISTS lines)
    if(line MATCHES "^\\?\\? (.+)$")
      string(REGEX REPLACE "[\"\\\\]" "_" file "${CMAKE_MATCH_1}")
      string(APPEND untracked "${file}\\n")
    endif()
  endforeach()
  if(untracked AND NOT commit MATCHES "-dirty$")
    string(APPEND commit "-dirty")
  endif()
endif()
set(text "#define MHBENCH_GIT_COMMIT \"${commit}\"\n#define MHBENCH_UNTRACKED_SOURCES \"${untracked}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
