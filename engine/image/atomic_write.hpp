#pragma once
// write_atomically: writes `file` through a temporary sibling `<file>.tmp`
// and renames it into place only when writing succeeded, so a failure never
// leaves a half-written file or clobbers an existing one.
#include <filesystem>
#include <functional>
#include <string>

namespace snell::image {

// Calls write(tmp) with tmp == file + ".tmp", then renames tmp to file.
// If write throws, or the rename fails, tmp is removed and a snell::Error
// (BadInput, naming the file) is thrown; `file` is left untouched.
void write_atomically(const std::filesystem::path& file,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

// Text (JSON sidecars, DOT dumps) through write_atomically.
void write_text_atomically(const std::filesystem::path& file, const std::string& text);

} // namespace snell::image
