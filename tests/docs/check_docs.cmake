# The documents speak of the library only, and every document they cite exists. Given ROOT
# (a source tree), fails on:
#  - an "issue N" (development history) in include/, docs/*.md, README.md or
#    benchmarks/README.md;
#  - a cited document that does not exist: a path docs/NAME.md, tests/..., cmake/...,
#    benchmarks/... or examples/... named in a header, or a relative Markdown link
#    (](FILE.md...)) in a document.
file(GLOB_RECURSE headers ${ROOT}/include/*.hpp)
file(GLOB docs ${ROOT}/docs/*.md)
set(texts ${headers} ${docs})
foreach(extra IN ITEMS README.md benchmarks/README.md)
  if(EXISTS ${ROOT}/${extra})
    list(APPEND texts ${ROOT}/${extra})
  endif()
endforeach()
set(problems "")
foreach(file IN LISTS texts)
  file(READ ${file} text)
  file(RELATIVE_PATH name ${ROOT} ${file})
  get_filename_component(dir ${file} DIRECTORY)
  string(REGEX MATCHALL "[Ii]ssues? [0-9]+" history "${text}")
  foreach(h IN LISTS history)
    string(APPEND problems "${name}: development history \"${h}\"\n")
  endforeach()
  # Paths to the project's own files, relative to the root.
  string(REGEX MATCHALL "(docs|tests|cmake|benchmarks|examples|tools)/[A-Za-z0-9_./-]+\\.(md|hpp|cpp|py|cmake|txt|sh)" paths "${text}")
  foreach(p IN LISTS paths)
    if(NOT EXISTS ${ROOT}/${p} AND NOT EXISTS ${dir}/${p})
      string(APPEND problems "${name}: cites ${p}, which does not exist\n")
    endif()
  endforeach()
  # Relative Markdown links to documents.
  # (A list element with an unbalanced bracket would not split: the "](" is replaced first.)
  string(REPLACE "](" "<link>" marked "${text}")
  string(REGEX MATCHALL "<link>[A-Za-z0-9_./-]+\\.md" links "${marked}")
  foreach(l IN LISTS links)
    string(SUBSTRING "${l}" 6 -1 target)
    if(NOT EXISTS ${dir}/${target})
      string(APPEND problems "${name}: links to ${target}, which does not exist\n")
    endif()
  endforeach()
endforeach()
if(NOT problems STREQUAL "")
  message(FATAL_ERROR "documentation check:\n${problems}")
endif()
