#include "checkpoint.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/input_file.hpp"
#include "io/output_file.hpp"

namespace ft::io {

namespace {
constexpr char kMagic[4] = {'F', 'T', 'C', 'K'};
// 2: the FNV-1a trailer. A version-1 file is refused by name rather than misread.
constexpr uint32_t kVersion = 2;
constexpr size_t kHeader = 8, kTrailer = 8;
constexpr uint32_t kMaxName = 256;  // section names are short identifiers

uint64_t fnv1a(const char* p, size_t n, uint64_t h) {
  for (size_t i = 0; i < n; ++i) h = (h ^ uint64_t(static_cast<unsigned char>(p[i]))) * 1099511628211ULL;
  return h;
}
constexpr uint64_t kFnvBasis = 1469598103934665603ULL;
}  // namespace

CheckpointWriter::CheckpointWriter(std::string path) : path_(std::move(path)), hash_(kFnvBasis) {
  out_.open(path_ + ".tmp", std::ios::binary | std::ios::trunc);
  if (!out_) throw OutputError("cannot write checkpoint " + path_ + ".tmp (" + std::strerror(errno) + ")");
  write(kMagic, 4);
  write(&kVersion, sizeof kVersion);
}

void CheckpointWriter::write(const void* data, size_t bytes) {
  hash_ = fnv1a(static_cast<const char*>(data), bytes, hash_);
  out_.write(static_cast<const char*>(data), std::streamsize(bytes));
}

void CheckpointWriter::section(const std::string& name, const void* data, size_t bytes) {
  const uint32_t n = uint32_t(name.size());
  const uint64_t b = bytes;
  write(&n, sizeof n);
  write(name.data(), n);
  write(&b, sizeof b);
  write(data, bytes);
}

void CheckpointWriter::close() {
  const uint64_t h = hash_;
  out_.write(reinterpret_cast<const char*>(&h), sizeof h);
  out_.close();  // errors of buffered writes (a full disk) show at the close
  if (!out_) {
    const int err = errno;
    std::error_code ignored;
    std::filesystem::remove(path_ + ".tmp", ignored);
    throw OutputError(path_ + ": write failed (" + std::strerror(err) + "); the previous checkpoint is kept");
  }
}

void CheckpointWriter::publish() { move_into_place(path_ + ".tmp", path_); }

void CheckpointWriter::discard() {
  std::error_code ignored;
  std::filesystem::remove(path_ + ".tmp", ignored);
}

CheckpointReader::CheckpointReader(std::string path) : path_(std::move(path)) {
  try {
    require_regular_file(path_, "checkpoint");
  } catch (const std::runtime_error& e) {
    throw CheckpointError(e.what());
  }
  in_.open(path_, std::ios::binary | std::ios::ate);
  if (!in_) throw CheckpointError("cannot read checkpoint " + path_);
  const uint64_t size = uint64_t(in_.tellg());
  in_.seekg(0);
  char magic[4];
  uint32_t version = 0;
  in_.read(magic, 4);
  in_.read(reinterpret_cast<char*>(&version), sizeof version);
  if (!in_ || std::string(magic, 4) != std::string(kMagic, 4))
    throw CheckpointError(path_ + " is not a freetrim checkpoint");
  if (version != kVersion)
    throw CheckpointError(path_ + ": checkpoint format " + std::to_string(version) + ", this build reads " +
                          std::to_string(kVersion) + " (a checkpoint of an older build: run again without --resume)");
  if (size < kHeader + kTrailer) throw CheckpointError(path_ + ": truncated checkpoint (no trailer)");
  end_ = size - kTrailer;
  // The hash over all but the trailer, in blocks (a checkpoint may be hundreds of MB).
  in_.seekg(0);
  uint64_t h = kFnvBasis;
  std::vector<char> block(1 << 20);
  for (uint64_t left = end_; left > 0;) {
    const size_t n = size_t(std::min<uint64_t>(left, block.size()));
    in_.read(block.data(), std::streamsize(n));
    if (!in_) throw CheckpointError(path_ + ": read failed");
    h = fnv1a(block.data(), n, h);
    left -= n;
  }
  uint64_t stored = 0;
  in_.read(reinterpret_cast<char*>(&stored), sizeof stored);
  if (!in_ || stored != h) throw CheckpointError(path_ + ": corrupt or truncated checkpoint (checksum mismatch)");
  in_.seekg(std::streamoff(kHeader));
}

std::vector<char> CheckpointReader::section(const std::string& name, size_t want, size_t unit) {
  // The bytes before the trailer from here: none if the stream failed or stands in the trailer
  // (a corrupt length read there must not wrap round to a huge count).
  auto left = [&]() -> uint64_t {
    const std::streamoff at = in_.tellg();
    return at < 0 || uint64_t(at) > end_ ? 0 : end_ - uint64_t(at);
  };
  uint32_t n = 0;
  in_.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in_ || n > kMaxName || n > left())
    throw CheckpointError(path_ + ": truncated or corrupt before section '" + name + "'");
  std::string got(n, '\0');
  in_.read(got.data(), std::streamsize(n));
  uint64_t bytes = 0;
  in_.read(reinterpret_cast<char*>(&bytes), sizeof bytes);
  if (!in_) throw CheckpointError(path_ + ": truncated before section '" + name + "'");
  if (got != name)
    throw CheckpointError(path_ + ": expected section '" + name + "', found '" + got +
                          "' (a checkpoint of another kind of run or version)");
  // Sizes checked before anything is allocated: against what the caller expects, and against
  // the rest of the file (a corrupt size must not become a huge allocation).
  if (bytes > left())
    throw CheckpointError(path_ + ": section '" + name + "' claims " + std::to_string(bytes) + " bytes, " +
                          std::to_string(left()) + " are left in the file");
  if (want != kAnySize ? bytes != want : bytes % unit != 0)
    mismatch(name, size_t(bytes), want == kAnySize ? 0 : want, false);
  std::vector<char> b(bytes);
  in_.read(b.data(), std::streamsize(bytes));
  if (!in_) throw CheckpointError(path_ + ": truncated in section '" + name + "'");
  return b;
}

void CheckpointReader::mismatch(const std::string& name, size_t got, size_t want, bool or_empty) const {
  throw CheckpointError(path_ + ": section '" + name + "' holds " + std::to_string(got) + " bytes, " +
                        (or_empty ? "0 or " : "") + std::to_string(want) +
                        " expected (a checkpoint of another mesh or case?)");
}

void CheckpointReader::bad(const std::string& name, const std::string& what) const {
  throw CheckpointError(path_ + ": section '" + name + "': " + what + " (a corrupt checkpoint?)");
}

// Each section is at least its header.
uint64_t CheckpointReader::most_sections_left() const { return end_ / (sizeof(uint32_t) + sizeof(uint64_t)); }

}  // namespace ft::io
