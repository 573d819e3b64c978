# Writes OUT (a C++ file defining particula::build_revision()) with the current git revision,
# "-modified" appended when the work tree differs from it. Run at every build; the file is
# rewritten only when its text changes, so an unchanged revision recompiles nothing.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SRC}
  OUTPUT_VARIABLE rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT rev)
  set(rev "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD -- WORKING_DIRECTORY ${SRC} RESULT_VARIABLE dirty ERROR_QUIET)
  if(NOT dirty EQUAL 0)
    set(rev "${rev}-modified")
  endif()
endif()
set(text "// Generated at build time by cmake/revision.cmake.\n#include \"version.hpp\"\nnamespace particula {\nconst char* build_revision() { return \"${rev}\"; }\n}  // namespace particula\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUT} "${text}")
endif()
