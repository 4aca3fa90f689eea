# Writes OUTPUT (a C++ source) with the project version and the git revision of SOURCE_DIR, run at
# every build (cmake -P) so a commit after configuring is still named right. configure_file only
# rewrites the file when its text changes: an unchanged revision recompiles nothing.
#   -DSOURCE_DIR=... -DOUTPUT=... -DVERSION=... -DTEMPLATE=...
set(FICTEL_GIT_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE _rev OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _rev_result ERROR_QUIET)
  if(_rev_result EQUAL 0 AND NOT _rev STREQUAL "")
    set(FICTEL_GIT_REVISION "${_rev}")
    # Uncommitted changes to tracked files: the revision alone would not rebuild this binary.
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} status --porcelain
                            --untracked-files=no
                    OUTPUT_VARIABLE _status RESULT_VARIABLE _status_result ERROR_QUIET)
    if(_status_result EQUAL 0 AND NOT _status STREQUAL "")
      string(APPEND FICTEL_GIT_REVISION "-dirty")
    endif()
  endif()
endif()
set(FICTEL_VERSION "${VERSION}")
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
