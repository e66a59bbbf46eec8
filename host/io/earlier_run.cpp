#include "host/io/earlier_run.hpp"

#include "math/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace mixdem::io {
namespace fs = std::filesystem;

namespace {

// The outputs of `dir` (sorted, for a deterministic order), `keep` left out.
std::vector<fs::path> outputs_in(const fs::path& dir,
                                 const std::function<bool(const std::string&)>& is_output,
                                 const fs::path& keep) {
  std::vector<fs::path> found;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    std::error_code ec2;
    if (!e.is_regular_file(ec2) || !is_output(e.path().filename().string())) continue;
    if (!keep.empty() && fs::equivalent(e.path(), keep, ec2)) continue;
    found.push_back(e.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

} // namespace

std::size_t set_aside_earlier_run(const fs::path& dir,
                                  const std::function<bool(const std::string&)>& is_output,
                                  const fs::path& keep, const std::string& key) {
  const std::vector<fs::path> earlier = outputs_in(dir, is_output, keep);
  if (earlier.empty()) return 0;
  const fs::path previous = dir / "previous";
  std::error_code ec;
  if (!keep.empty() && fs::exists(keep, ec)) {
    const fs::path k = fs::weakly_canonical(keep, ec);
    if (!ec && k.parent_path() == fs::weakly_canonical(previous, ec))
      throw InputError(key, fmt::format("this run continues '{}', in the folder where it would set "
                                        "aside the earlier run's files; copy it elsewhere first",
                                        keep.string()));
  }
  fs::create_directories(previous, ec);
  if (ec)
    throw InputError(key, fmt::format("cannot create '{}' for the earlier run's files: {}",
                                      previous.string(), ec.message()));
  for (const fs::path& old : outputs_in(previous, is_output, {}))
    fs::remove(old, ec);
  for (const fs::path& f : earlier) {
    fs::rename(f, previous / f.filename(), ec);
    if (ec)
      throw InputError(key, fmt::format("cannot move the earlier run's '{}' to '{}': {}",
                                        f.string(), previous.string(), ec.message()));
  }
  return earlier.size();
}

void note_set_aside(std::size_t count, const fs::path& dir) {
  if (count == 0) return;
  std::fprintf(stderr, "mixdem: note: %zu files of an earlier run in %s moved to %s\n", count,
               dir.string().c_str(), (dir / "previous").string().c_str());
}

} // namespace mixdem::io
