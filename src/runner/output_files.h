#pragma once
// the run's folder and its files. a file grows as NAME.part and takes its final name only when
// complete, so a killed run never leaves a half-written file under a final name.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace talus::runner {

// bad output folder, or a file that cannot be written.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// a file of a running run could not be written: a full disk, a folder removed under it (exit
// code 4). the last checkpoint is kept whole: free space and resume.
struct WriteError : OutputError {
  using OutputError::OutputError;
};

// the file whose presence marks a folder as a talus run's.
inline constexpr const char* run_marker = ".talus-run";

// the file a folder's writer holds locked (folder_lock.h): never part of a run, never removed.
inline constexpr const char* lock_file = ".talus-lock";

// makes `folder` ready for a new run: creates it; refuses one that holds anything but a
// talus run; replaces a talus run only with `force`. the caller holds the folder's lock.
void prepare_output_folder(const std::filesystem::path& folder, bool force);

// removes everything in the folder but its lock file.
void remove_all_but_lock(const std::filesystem::path& folder, std::error_code& ec);

class PartFile {
 public:
  explicit PartFile(std::filesystem::path final_path);
  // a resumed run: the .part cut back to the length a checkpoint recorded, then appended to.
  PartFile(std::filesystem::path final_path, std::uint64_t resume_length);
  ~PartFile();  // an unfinished file stays .part
  std::ofstream& stream() { return out_; }
  // throws WriteError once a write has failed (the stream's buffer fills before it reaches the
  // disk, so a failure shows a few kB late; the checkpoint's lengths are checked by length()).
  void check();
  std::uint64_t length();  // bytes written so far (flushes; WriteError if they did not all go)
  void finish();           // flush, close, rename into place

 private:
  std::filesystem::path final_path_, part_path_;
  std::ofstream out_;
  bool done_ = false;
};

// the whole file at once, through a .part and a rename (io::write_atomically); WriteError
// when it cannot be written.
void write_file(const std::filesystem::path& path, const std::string& text);

}  // namespace talus::runner
