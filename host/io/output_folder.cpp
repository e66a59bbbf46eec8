#include "host/io/output_folder.hpp"

#include "math/error.hpp"

#include <fmt/format.h>

namespace mixdem::io {

void require_output_folder(const std::filesystem::path& dir, const std::string& key) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path at = fs::absolute(dir, ec);
  while (!at.empty() && !fs::exists(at, ec) && at.has_parent_path() && at.parent_path() != at)
    at = at.parent_path();
  if (fs::exists(at, ec) && !fs::is_directory(at, ec))
    throw InputError(key, fmt::format("'{}' cannot hold the output folder '{}': it exists and is "
                                      "not a folder",
                                      at.string(), dir.string()));
}

} // namespace mixdem::io
