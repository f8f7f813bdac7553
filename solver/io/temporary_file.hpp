#pragma once
// A unique file in the temporary directory (mkstemps: concurrent processes never share one),
// removed when the object goes, with the "<path>.tmp" an atomic write into it may have left.
#include <string>

namespace ft::io {

class TemporaryFile {
 public:
  // stem: the name's start ("freetrim_mesh"); suffix: its end, e.g. ".msh" where a library picks
  // the format by the extension. Throws std::runtime_error naming the folder if none can be made.
  explicit TemporaryFile(const std::string& stem, const std::string& suffix = "");
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace ft::io
