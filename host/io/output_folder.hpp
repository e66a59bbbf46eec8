#pragma once
// An output folder named by a deck or --output, checked before a long run rather than when it
// first writes: the path, or the nearest part of it that exists, must be a folder.
#include <filesystem>
#include <string>

namespace mixdem::io {

// InputError naming `key` when `dir` or its nearest existing ancestor is not a folder (a regular
// file, a device); nothing is created.
void require_output_folder(const std::filesystem::path& dir, const std::string& key);

} // namespace mixdem::io
