# Script mode: expands the quoted #include lines of an OpenCL program into one
# source string and writes it as a C++ constant, so that the host carries its
# kernels and needs no source tree at run time.
#   cmake -DINPUT=... -DOUTPUT=... -DSYMBOL=... -DINCLUDE_DIRS="a|b" -P EmbedOpenCL.cmake
cmake_policy(SET CMP0057 NEW)  # IN_LIST in script mode
string(REPLACE "|" ";" INCLUDE_DIRS "${INCLUDE_DIRS}")
file(READ "${INPUT}" source)
set(seen "")
while(source MATCHES "#include \"([^\"]+)\"")
  set(name "${CMAKE_MATCH_1}")
  set(line "#include \"${name}\"")
  get_filename_component(base "${name}" NAME)
  set(found "")
  foreach(dir IN LISTS INCLUDE_DIRS)
    if(NOT found AND EXISTS "${dir}/${name}")
      set(found "${dir}/${name}")
    endif()
  endforeach()
  if(NOT found)
    message(FATAL_ERROR "${INPUT}: cannot resolve ${line} in ${INCLUDE_DIRS}")
  endif()
  if(base IN_LIST seen)
    set(body "")
  else()
    file(READ "${found}" body)
    list(APPEND seen "${base}")
  endif()
  string(FIND "${source}" "${line}" at)
  string(LENGTH "${line}" len)
  string(SUBSTRING "${source}" 0 ${at} head)
  math(EXPR tail_at "${at} + ${len}")
  string(SUBSTRING "${source}" ${tail_at} -1 tail)
  set(source "${head}${body}${tail}")
endwhile()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by EmbedOpenCL.cmake; do not edit.\n"
  "extern const char ${SYMBOL}[];\n"
  "const char ${SYMBOL}[] = R\"esoc_cl(${source})esoc_cl\";\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
