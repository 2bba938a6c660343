// DAVE-ML (ANSI/AIAA S-119, DAVE-ML 2.0) files read into daveml::ModelSource and compiled.
// The XML is parsed with expat (no DTD or external entity is ever fetched); the elements that
// compute are translated, documentation (descriptions, provenance, references) is skipped, and
// every other element is refused with its name and line:
//   "F16_aero.dml:312: unsupported MathML element <factorial>"
// What is supported, and how each attribute is read, is listed in data/aircraft/README.md.
#pragma once

#include <filesystem>
#include <string>

#include "formats/result.h"
#include "runtime/fdm/daveml/model.h"
#include "runtime/fdm/daveml/source.h"

namespace fvss::fdm_io {

// `source_name` names the text in messages (a file name).
Result<fdm::daveml::ModelSource> parse_daveml(const std::string& xml_text, const std::string& source_name);
Result<fdm::daveml::ModelSource> read_daveml_file(const std::filesystem::path& path);

// read_daveml_file and compile.
Result<fdm::daveml::Model> load_daveml_model(const std::filesystem::path& path);

}  // namespace fvss::fdm_io
