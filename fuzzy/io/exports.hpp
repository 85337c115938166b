#pragma once
// The file formats an engine is written in, by name: fll, fis, fcl and c (a
// .c and its .h). `swerve fit --formats` and `swerve export` both write
// through this one table.
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine/engine.hpp"
#include "fuzzy/io/c_export.hpp"

namespace swerve::fuzzy {

// "fll, fis, fcl, c", for messages and help.
std::string_view export_format_list();
bool is_export_format(std::string_view name);

struct ExportFile {
  std::string extension;  // ".fll", ".fis", ".fcl", ".c", ".h"
  std::string text;
};

// The files of one format for an engine saved as `stem` + extension (the C
// prefix is c_identifier(stem's file name)). Throws InputError if the engine
// cannot be written in that format (see each writer).
std::vector<ExportFile> export_engine(const Engine& engine, std::string_view format, std::string_view stem,
                                      CReal c_real = CReal::float64);

}  // namespace swerve::fuzzy
