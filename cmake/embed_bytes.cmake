# embed(<variable> <path> <out>): appends to <out> a C++ line declaring the bytes of the
# file <path> as `inline constexpr char <variable>[] = {...};` (no terminating zero).
# Included by the scripts that compile data into the tools (embed_policies, embed_web).
function(embed variable path out)
  file(READ "${path}" hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
  set(${out} "${${out}}inline constexpr char ${variable}[] = {${bytes}};\n" PARENT_SCOPE)
endfunction()
