# Run at every build (target mh_git_commit): writes OUT, a header defining
# MHBENCH_GIT_COMMIT as the checked-out commit ("-dirty" when the working tree
# has uncommitted changes to tracked files), touching OUT only when the value
# changes, so a new commit recompiles build_info.cpp alone.
execute_process(COMMAND git describe --always --abbrev=12 --dirty
  WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT commit)
  set(commit "unknown")
endif()
set(text "#define MHBENCH_GIT_COMMIT \"${commit}\"\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
