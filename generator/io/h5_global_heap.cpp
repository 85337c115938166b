#include "generator/io/h5_global_heap.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <string_view>

#include <fmt/format.h>

#include "generator/util/error.hpp"

namespace swerve::h5 {

namespace {

// Little-endian unsigned of `n` bytes (HDF5 encodes lengths so).
std::uint64_t decode(const unsigned char* p, unsigned n) {
  std::uint64_t v = 0;
  for (unsigned i = n; i-- > 0;) v = (v << 8) | p[i];
  return v;
}

// The mapped bytes of a file, unmapped on scope exit.
struct Mapped {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  Mapped(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;  // H5Fopen reports it
    struct stat st {};
    if (::fstat(fd, &st) == 0 && st.st_size > 0) {
      void* m = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
      if (m != MAP_FAILED) {
        data = static_cast<const unsigned char*>(m);
        size = static_cast<std::size_t>(st.st_size);
      }
    }
    ::close(fd);
  }
  ~Mapped() {
    if (data) ::munmap(const_cast<unsigned char*>(data), size);
  }
  Mapped(const Mapped&) = delete;
  Mapped& operator=(const Mapped&) = delete;
};

// Size of lengths from the superblock at byte 0 (0: no superblock there).
unsigned sizeof_lengths(const Mapped& m) {
  static constexpr unsigned char signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  if (m.size < 16 || std::memcmp(m.data, signature, 8) != 0) return 0;
  const unsigned version = m.data[8];
  const unsigned n = version <= 1 ? m.data[14] : m.data[10];
  return (n == 2 || n == 4 || n == 8) ? n : 0;
}

}  // namespace

void check_global_heaps(const std::filesystem::path& path) {
  const Mapped m(path);
  if (!m.data) return;
  const unsigned L = sizeof_lengths(m);
  if (L == 0) return;  // not a file whose layout we know: libhdf5 decides
  const std::size_t header = 8 + L, object_header = 8 + L;
  constexpr std::size_t min_collection = 4096;  // H5HG_MINSIZE: libhdf5 writes no smaller one
  const auto bad = [&](std::size_t at, std::string_view what) {
    throw InputError(fmt::format("{}: damaged HDF5 file: global heap at byte {}: {}", path.string(), at, what));
  };
  const std::string_view bytes(reinterpret_cast<const char*>(m.data), m.size);
  for (std::size_t p = bytes.find("GCOL"); p != std::string_view::npos; p = bytes.find("GCOL", p + 1)) {
    // A collection: "GCOL", version 1, three zero bytes, its size; anything
    // else is other data that happens to hold the four letters.
    if (p + header > m.size || m.data[p + 4] != 1 || m.data[p + 5] || m.data[p + 6] || m.data[p + 7]) continue;
    const std::uint64_t size = decode(m.data + p + 8, L);
    if (size < min_collection || size > m.size - p)
      bad(p, fmt::format("collection size {} does not fit the file", size));
    const std::size_t end = p + static_cast<std::size_t>(size);
    // The objects, walked as H5HG's loader walks them: index, references,
    // reserved, size, then the data padded to 8 bytes; index 0 is the free space.
    for (std::size_t q = p + header; q < end;) {
      if (q + object_header > end) break;  // a tail too short for an object is free space
      const unsigned index = static_cast<unsigned>(decode(m.data + q, 2));
      const std::uint64_t object_size = decode(m.data + q + 8, L);
      const std::uint64_t need = index > 0 ? object_header + ((object_size + 7) / 8) * 8 : object_size;
      if (object_size > end - q || need < object_header || need > end - q)
        bad(q, fmt::format("object {} of {} bytes does not fit its collection", index, object_size));
      q += static_cast<std::size_t>(need);
    }
  }
}

}  // namespace swerve::h5
