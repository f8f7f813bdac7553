#pragma once
// Checked writes. A file a reader may look at while it is written (summary.json, case.json, the
// study table) is written whole to a temporary beside it and renamed over the old one, so a
// reader sees the old file or the new one, never half of one; every write is checked after the
// close, where a full disk shows.
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ft::io {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes text to path + ".tmp", closes it and renames it over path. Throws OutputError naming
// the file (the temporary removed, the old file kept).
void write_file_atomic(const std::string& path, std::string_view data);
// For writers that take a file name (VTK's): the temporary to write, then move_into_place once
// the writer reports success (an OutputError naming path if it could not be renamed).
std::string temporary_for(const std::string& path);
void move_into_place(const std::string& tmp, const std::string& path);
// Removes the temporary and throws OutputError naming path and errno's reason (EFBIG, ENOSPC).
[[noreturn]] void write_failed(const std::string& tmp, const std::string& path, int err);
// Closes a stream that wrote `path` and throws OutputError if any write or the close failed.
void close_checked(std::ofstream& out, const std::string& path);

}  // namespace ft::io
