#pragma once
// the whole file at once, through NAME.part and a rename: a reader never sees half a file
// under its final name. the runner, the analysis and the campaign all write files this way.
#include <filesystem>
#include <string>

namespace talus::io {

// throws std::runtime_error naming the .part file and the system's reason ("No space left on
// device") when it cannot be written or renamed; the .part is removed, so a full disk is not
// left fuller and a previous file of that name stays whole. the runner turns that into its
// WriteError.
void write_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace talus::io
