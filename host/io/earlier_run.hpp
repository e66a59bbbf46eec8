#pragma once
// Output files an earlier run left in a folder. A run sets them aside in <folder>/previous/
// before it writes its own, so a run that faults (or is killed) leaves beside its own files none
// that could pass for its results, and the earlier run whole one generation back.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

namespace mixdem::io {

// Moves the regular files of `dir` whose name `is_output` accepts into `dir`/previous/, after
// removing the files of that kind an older generation left there. Returns how many it moved
// (0: nothing is touched, no previous/ is made). `keep`, when not empty, names a file this run
// reads (a restart's checkpoint): it is never moved or removed, and a `keep` inside previous/ is
// refused by `key`. InputError naming `key` when a file cannot be moved.
std::size_t set_aside_earlier_run(const std::filesystem::path& dir,
                                  const std::function<bool(const std::string&)>& is_output,
                                  const std::filesystem::path& keep, const std::string& key);

// Says on stderr that `count` (> 0) files were moved to `dir`/previous/; nothing when 0.
void note_set_aside(std::size_t count, const std::filesystem::path& dir);

} // namespace mixdem::io
