# Writes OUTPUT, a C++ file defining the trade-off table `--method auto` chooses from
# (renderer/auto_method.cpp), one string literal per line of INPUT (bench/results/tradeoff.csv):
# short literals, so -Woverlength-strings never fires. A missing INPUT gives an empty table.
set(body "// generated from bench/results/tradeoff.csv by renderer/embed_tradeoff.cmake, do not edit\n")
string(APPEND body "#include <cstddef>\n\nnamespace bumpview::renderer {\n\n")
string(APPEND body "extern const char* const kTradeoffTableLines[];\nextern const std::size_t kTradeoffTableLineCount;\n")
string(APPEND body "const char* const kTradeoffTableLines[] = {\n")
set(count 0)
if(EXISTS ${INPUT})
  file(STRINGS ${INPUT} lines)
  foreach(line IN LISTS lines)
    string(REPLACE "\\" "\\\\" line "${line}")
    string(REPLACE "\"" "\\\"" line "${line}")
    string(APPEND body "    \"${line}\",\n")
    math(EXPR count "${count} + 1")
  endforeach()
endif()
string(APPEND body "    nullptr};\nconst std::size_t kTradeoffTableLineCount = ${count};\n\n}  // namespace bumpview::renderer\n")
file(WRITE ${OUTPUT} "${body}")
