#pragma once
// Checkpoints of a time-accurate run: a binary file of named sections, each the raw bytes of the
// state a component needs to continue exactly as if it had not stopped (bit for bit: nothing is
// recomputed from rounded or re-derived values). Written to `path.tmp`, flushed, then renamed
// over `path`, so a run killed while writing leaves the previous checkpoint whole.
//
// Layout: "FTCK" + format version, then sections (name, byte count, bytes), then a trailer: the
// FNV-1a hash of everything before it. Opening checks that the file is a regular file and the
// hash, so a corrupt or truncated checkpoint is refused before any of it is used. A reader takes
// the sections in the order they were written and checks each name and size before it allocates
// (a size beyond the rest of the file is refused): a checkpoint of another mesh, case or version
// fails with a message that names the file and the section.
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "base/archive.hpp"

namespace ft::io {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CheckpointWriter : public base::ArchiveWriter {
 public:
  explicit CheckpointWriter(std::string path);
  CheckpointWriter(CheckpointWriter&&) = default;
  // Write the trailer, close (a full disk shows here at the latest) and move into place.
  void commit() {
    close();
    publish();
  }
  // commit() in two: the trailer and the close (throws OutputError, and removes the temporary,
  // if the write failed), then the rename over `path`. Between them a distributed run learns
  // whether every rank's piece was written (run/unsteady_run.cpp).
  void close();
  void publish();
  void discard();  // removes the closed temporary instead

 private:
  void write(const void* data, size_t bytes);
  void section(const std::string& name, const void* data, size_t bytes) override;
  std::string path_;
  std::ofstream out_;
  uint64_t hash_;
};

// Its errors are CheckpointErrors naming the file and the section.
class CheckpointReader : public base::ArchiveReader {
 public:
  explicit CheckpointReader(std::string path);
  const std::string& path() const { return path_; }
  [[noreturn]] void bad(const std::string& name, const std::string& what) const override;

 private:
  std::vector<char> section(const std::string& name, size_t want, size_t unit) override;
  [[noreturn]] void mismatch(const std::string& name, size_t got, size_t want, bool or_empty) const override;
  uint64_t most_sections_left() const override;
  std::string path_;
  std::ifstream in_;
  uint64_t end_ = 0;  // where the sections end (the trailer starts)
};

}  // namespace ft::io
