# cmake -DINPUT=file -DOUTPUT=file.cpp -DHEADER=include/path.h -DSYMBOL=kName -P embed_bytes.cmake
# Writes a C++ source defining `const std::uint8_t SYMBOL[]` with INPUT's bytes and
# `const std::size_t SYMBOLBytes`, in namespace fvss::pipeline::tool (declared in HEADER).
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" hex_length)
if(hex_length EQUAL 0)
  message(FATAL_ERROR "embed_bytes: ${INPUT} is empty")
endif()
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
string(REGEX REPLACE "((0x..,){24})" "\\1\n  " bytes "${bytes}")
file(WRITE "${OUTPUT}.tmp"
  "// Generated when fvss-db is compiled, from ${INPUT} (pipeline/model/embed_bytes.cmake).\n"
  "#include \"${HEADER}\"\n\n"
  "namespace fvss::pipeline::tool {\n\n"
  "const std::uint8_t ${SYMBOL}[] = {\n  ${bytes}\n};\n"
  "const std::size_t ${SYMBOL}Bytes = sizeof(${SYMBOL});\n\n"
  "}  // namespace fvss::pipeline::tool\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
