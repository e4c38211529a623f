#pragma once
// Writing a file so that readers never see it half-written: the content goes to "<path>.tmp",
// which is then renamed over <path>. std::rename is atomic on POSIX when both names are on the
// same file system, which holds here because the temporary sits next to the target.

#include <string>

namespace runout::common::output {

// "<path>.tmp": the name every writer of runout uses for the not-yet-complete file.
std::string temporary_path(const std::string& path);

// Renames `temporary` to `path`; on failure removes `temporary` and throws std::runtime_error
// naming `path`.
void commit_temporary_file(const std::string& temporary, const std::string& path);

// Writes `text` to temporary_path(path), then commits it. Throws std::runtime_error naming
// `path` (and the system's reason) if the file cannot be written; no *.tmp file is left behind.
void write_text_file_atomically(const std::string& path, const std::string& text);

}  // namespace runout::common::output
