#pragma once
// Checked, atomic file output for the commands that write files (reproduce, bench-report, sweep --plot).
// Every write is checked (open, write, flush, close, rename); a failure throws IoError naming the file,
// which the program reports with exit code 1. Files are written to a temporary name in the same
// directory and renamed into place, so an interrupted run never leaves a half-written file.
#include <stdexcept>
#include <string>
#include <vector>

namespace punchkit::app {

/// An input/output failure (exit code 1): the message names the file and the system's reason.
class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// An output directory given by the user (option `option`): created when missing. Throws
/// InvalidParameter when the path exists and is not a directory (bad input, exit 2), IoError when it
/// cannot be created or is not writable.
class OutputDir {
public:
    OutputDir(const std::string& path, const char* option);
    const std::string& path() const { return path_; }
    /// path/name
    std::string file(const std::string& name) const;
    /// Writes path/name atomically; records it in replaced() when a file of that name existed.
    void write(const std::string& name, const std::string& content);
    /// Renames path/from onto path/to (for files another program wrote under a temporary name).
    void commit(const std::string& from, const std::string& to);
    const std::vector<std::string>& replaced() const { return replaced_; }
    /// "replaced N existing file(s) in DIR: a, b, ...\n", or "" when none.
    std::string replaced_note() const;

private:
    void note_existing(const std::string& name);
    std::string path_;
    std::vector<std::string> replaced_;
};

/// The first max_bytes + 1 bytes of the file `path` (one more than allowed, so that the caller can tell a
/// file that is too large). InvalidParameter naming `option`, with `shown` as its value, when the file
/// cannot be opened or read (e.g. a directory): input files are the user's input.
std::string read_file_prefix(const std::string& path, std::size_t max_bytes, const char* option, const std::string& shown);

/// Writes `content` to `path` through a temporary file in the same directory and rename(2).
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace punchkit::app
