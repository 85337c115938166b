#include "generator/io/h5_digest.hpp"

#include <fmt/format.h>

#include <vector>

#include "generator/io/h5_walk.hpp"
#include "generator/util/error.hpp"
#include "generator/util/hasher.hpp"

namespace swerve::h5 {

namespace {

void hash_type(Hasher& h, hid_t type) {
  std::size_t n = 0;
  H5Tencode(type, nullptr, &n);
  std::vector<unsigned char> buf(n);
  if (n > 0 && H5Tencode(type, buf.data(), &n) >= 0) h.bytes(buf.data(), n);
}

void hash_shape(Hasher& h, hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  h.bytes(dims.data(), dims.size() * sizeof(hsize_t));
}

void hash_values(Hasher& h, const Values& v) {
  hash_type(h, v.type);
  hash_shape(h, v.space);
  if (v.is_strings)
    for (std::string_view s : v.strings) h.text(s);
  else
    h.bytes(v.bytes.data(), v.bytes.size());
}

// Hashes every object the walk reads; any unreadable object fails the digest.
class DigestVisitor : public Visitor {
 public:
  DigestVisitor(std::set<std::string> skip, std::string_view context) : skip_(std::move(skip)), context_(context) {}
  bool skip(const std::string& path) const override { return skip_.contains(path); }
  void object(const std::string& path) override { h.text(path); }
  void attribute(const std::string&, const std::string& name, const Values& v) override {
    h.text("@" + name);
    hash_values(h, v);
  }
  void kind(const std::string&, ObjectKind k) override {
    h.text(k == ObjectKind::dataset ? "dataset" : k == ObjectKind::group ? "group" : "other");
  }
  void dataset(const std::string&, const Values& v) override { hash_values(h, v); }
  void unreadable(const std::string& path, const std::string& reason) override {
    throw InputError(fmt::format("{}cannot read {} for the content digest: {}", context_, path, reason));
  }
  Hasher h;

 private:
  std::set<std::string> skip_;
  std::string_view context_;
};

}  // namespace

std::string object_digest(hid_t object, const std::string& path, const std::set<std::string>& skip,
                          std::string_view context) {
  DigestVisitor v(skip, context);
  walk(object, path, v);
  return v.h.hex();
}

}  // namespace swerve::h5
