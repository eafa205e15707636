#pragma once
// the whole file at once, through NAME.part and a rename: a reader never sees half a file
// under its final name. it lives in analysis because both layers that write files use it and
// the runner already links analysis, while analysis may not depend on the runner; a library
// of its own would cost a target for one function.
#include <filesystem>
#include <string>

namespace talus::analysis {

// throws std::runtime_error naming the .part file when it cannot be written or renamed (the
// .part then stays); the runner turns that into its OutputError.
void write_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace talus::analysis
