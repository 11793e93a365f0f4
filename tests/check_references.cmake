# SPDX-License-Identifier: MIT
# The repository stands alone: every reference in it resolves inside it.
#   cmake -DROOT=<fixshade> -P check_references.cmake
# Fails, listing file:line, on
#   - a pointer into the issue tracker ("[i]ssue 4", "[I]ssue 6's targets"; bracketed here so as not to match);
#   - a pointer to course material (a talk or its numbered slides);
#   - a path into the workplace's shared folder, which is not part of the repository;
#   - a relative Markdown link whose target does not exist or lies outside the repository.
# Every tracked text file is read (git ls-files; without git, every file but build output),
# except fuzz/corpus/: the fuzzers' inputs are mutated bytes, data rather than prose.
cmake_minimum_required(VERSION 3.20)
# The bracketed letters keep this file from matching its own patterns.
set(patterns "\\bissues? #?[0-9]+" "\\b[l]ecture" "\\bslides? [0-9]+" "\\.\\./[s]hared\\b" "\\b[s]hared/reference")
list(JOIN patterns "|" pattern)

find_program(GIT git)
if(GIT AND EXISTS ${ROOT}/.git)
  execute_process(COMMAND ${GIT} -C ${ROOT} ls-files RESULT_VARIABLE rc OUTPUT_VARIABLE files)
  string(REGEX REPLACE "\n$" "" files "${files}")
  string(REPLACE "\n" ";" files "${files}")
else()
  file(GLOB_RECURSE files RELATIVE ${ROOT} ${ROOT}/*)
  list(FILTER files EXCLUDE REGEX "^(build|out)/")
endif()
list(FILTER files EXCLUDE REGEX "^fuzz/corpus/")

# The report is one string, a line per offender (the lines' own brackets and semicolons would
# confuse a CMake list).
set(report "")
foreach(f IN LISTS files)
  if(f STREQUAL "" OR IS_DIRECTORY ${ROOT}/${f} OR NOT EXISTS ${ROOT}/${f})
    continue()
  endif()
  # grep: file and line, binary files skipped (-I), case-insensitive, extended regex.
  execute_process(COMMAND grep -HnIiE "${pattern}" ${ROOT}/${f} OUTPUT_VARIABLE hits RESULT_VARIABLE rc)
  if(rc STREQUAL "0")
    string(REPLACE "${ROOT}/" "  " hits "${hits}")
    string(APPEND report "${hits}")
  endif()
  if(f MATCHES "\\.md$")
    # Each link target with its line, "<line>:<target>".
    execute_process(COMMAND grep -noE "\\]\\([^)# ]+" ${ROOT}/${f} OUTPUT_VARIABLE links)
    string(REGEX REPLACE "\n$" "" links "${links}")
    string(REPLACE "](" "" links "${links}")  # an unmatched ] would stop CMake splitting the list
    string(REPLACE ";" "," links "${links}")
    string(REPLACE "\n" ";" links "${links}")
    get_filename_component(dir ${ROOT}/${f} DIRECTORY)
    foreach(link IN LISTS links)
      if(NOT link MATCHES "^([0-9]+):(.*)$")
        continue()
      endif()
      set(n ${CMAKE_MATCH_1})
      set(target ${CMAKE_MATCH_2})
      if(target MATCHES "^[a-z]+:")
        continue()  # a URL (https:, mailto:)
      endif()
      get_filename_component(resolved ${target} ABSOLUTE BASE_DIR ${dir})
      file(RELATIVE_PATH inside ${ROOT} ${resolved})
      if(inside MATCHES "^\\.\\./" OR NOT EXISTS ${resolved})
        string(APPEND report "  ${f}:${n}: link to ${target}, not a file in the repository\n")
      endif()
    endforeach()
  endif()
endforeach()
list(LENGTH files n_files)
if(report)
  string(REGEX MATCHALL "\n" lines "${report}")
  list(LENGTH lines count)
  message(FATAL_ERROR "${count} references a reader of the repository cannot resolve (say what is meant "
                      "instead):\n${report}")
endif()
message("references: ${n_files} files, every reference resolves inside the repository")
