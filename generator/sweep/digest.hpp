#pragma once
// A fingerprint of a dataset's reproducible content: every group, dataset and
// attribute in name order, with its type, shape and stored bytes, except the
// objects of non_reproducible_paths() (/timing, /@created_utc). Two runs of the
// same grid and settings with the same build give the same digest whatever
// the thread count, the order of the sweep or the interruptions and resumes.
// 128 bits from two 64-bit mixing lanes: a check for equality, not a
// cryptographic hash.
#include <filesystem>
#include <string>
#include <string_view>

namespace swerve {

// 32 hex digits. Throws InputError when the file cannot be read.
std::string content_digest(const std::filesystem::path& file);

// The same 128-bit fingerprint of a text (32 hex digits): a cache key.
std::string text_digest(std::string_view text);

}  // namespace swerve
