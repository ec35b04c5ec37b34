# Run at every build (host/CMakeLists.txt): writes OUT, a C++ file that defines the git
# commit of the source tree (SRC), with "-modified" when its files differ from it, or
# "unknown" outside a git checkout. The file is rewritten only when that changes, so a
# build recompiles one small file after a commit and nothing otherwise.
execute_process(COMMAND git -C "${SRC}" rev-parse --short=12 HEAD
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR commit STREQUAL "")
  set(commit "unknown")
else()
  execute_process(COMMAND git -C "${SRC}" status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT changes STREQUAL "")
    string(APPEND commit "-modified")
  endif()
endif()
set(text "// Written by cmake/source_commit.cmake at build time.\nnamespace vn::host {\nconst char* source_commit() { return \"${commit}\"; }\n}  // namespace vn::host\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
