#include "fuzzy/io/exports.hpp"

#include <filesystem>

#include "fuzzy/io/fcl.hpp"
#include "fuzzy/io/fis.hpp"
#include "fuzzy/io/fll.hpp"

namespace swerve::fuzzy {

std::string_view export_format_list() { return "fll, fis, fcl, c"; }

bool is_export_format(std::string_view name) { return name == "fll" || name == "fis" || name == "fcl" || name == "c"; }

std::vector<ExportFile> export_engine(const Engine& engine, std::string_view format, std::string_view stem,
                                      CReal c_real) {
  if (format == "fll") return {{".fll", to_fll(engine)}};
  if (format == "fis") return {{".fis", to_fis(engine)}};
  if (format == "fcl") return {{".fcl", to_fcl(engine)}};
  const std::string prefix = c_identifier(std::filesystem::path(std::string(stem)).filename().string());
  CSource c = to_c(engine, prefix, c_real);
  return {{".c", std::move(c.source)}, {".h", std::move(c.header)}};
}

}  // namespace swerve::fuzzy
