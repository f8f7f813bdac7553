#include "temporary_file.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace ft::io {

TemporaryFile::TemporaryFile(const std::string& stem, const std::string& suffix) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  std::string name = (dir / (stem + "_XXXXXX" + suffix)).string();
  const int fd = ::mkstemps(name.data(), int(suffix.size()));
  if (fd < 0) throw std::runtime_error("cannot create a temporary file in " + dir.string());
  ::close(fd);
  path_ = name;
}

TemporaryFile::~TemporaryFile() {
  std::error_code e;
  std::filesystem::remove(path_, e);
  std::filesystem::remove(path_ + ".tmp", e);
}

}  // namespace ft::io
