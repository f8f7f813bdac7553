#include "output_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace ft::io {

std::string temporary_for(const std::string& path) { return path + ".tmp"; }

void write_failed(const std::string& tmp, const std::string& path, int err) {
  std::error_code ignored;
  std::filesystem::remove(tmp, ignored);
  throw OutputError(path + ": write failed (" + std::strerror(err) + "); the file was not replaced");
}

void move_into_place(const std::string& tmp, const std::string& path) {
  std::error_code e;
  std::filesystem::rename(tmp, path, e);
  if (e) throw OutputError(path + ": cannot move " + tmp + " into place: " + e.message());
}

void write_file_atomic(const std::string& path, std::string_view data) {
  const std::string tmp = temporary_for(path);
  errno = 0;
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw OutputError(path + ": cannot write (" + std::strerror(errno) + ")");
  out.write(data.data(), std::streamsize(data.size()));
  out.close();  // errors of buffered writes (a full disk) show at the close
  if (!out) write_failed(tmp, path, errno);
  move_into_place(tmp, path);
}

void close_checked(std::ofstream& out, const std::string& path) {
  if (out.is_open()) out.close();
  if (!out) throw OutputError(path + ": write failed (" + std::strerror(errno) + ")");
}

}  // namespace ft::io
