#include "generator/sweep/digest.hpp"

#include <string_view>
#include <vector>

#include "generator/io/dataset.hpp"
#include "generator/io/h5.hpp"
#include "generator/io/h5_digest.hpp"
#include "generator/util/hasher.hpp"

namespace swerve {

std::string text_digest(std::string_view text) {
  Hasher h;
  h.text(text);
  return h.hex();
}

std::string content_digest(const std::filesystem::path& file) {
  const h5::File f = h5::File::open_read(file);  // clear errors for missing or damaged files
  const std::vector<std::string> excluded = non_reproducible_paths();
  return h5::object_digest(f.root().id(), "/", std::set<std::string>(excluded.begin(), excluded.end()),
                           file.string() + ": ");
}

}  // namespace swerve
