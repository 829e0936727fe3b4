#pragma once
// write_atomically: writes `file` through a temporary sibling `<file>.tmp`
// and renames it into place only when writing succeeded, so a failure never
// leaves a half-written file or clobbers an existing one.
#include <filesystem>
#include <functional>

namespace snell::image {

// Calls write(tmp) with tmp == file + ".tmp", then renames tmp to file.
// If write throws, or the rename fails, tmp is removed and a snell::Error
// (BadInput, naming the file) is thrown; `file` is left untouched.
void write_atomically(const std::filesystem::path& file,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

} // namespace snell::image
