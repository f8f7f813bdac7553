#include "checkpoint.hpp"

#include <cstdio>
#include <filesystem>

namespace ft::io {

namespace {
constexpr char kMagic[4] = {'F', 'T', 'C', 'K'};
constexpr uint32_t kVersion = 1;
}  // namespace

CheckpointWriter::CheckpointWriter(std::string path) : path_(std::move(path)) {
  out_.open(path_ + ".tmp", std::ios::binary | std::ios::trunc);
  if (!out_) throw CheckpointError("cannot write checkpoint " + path_ + ".tmp");
  out_.write(kMagic, 4);
  out_.write(reinterpret_cast<const char*>(&kVersion), sizeof kVersion);
}

void CheckpointWriter::section(const std::string& name, const void* data, size_t bytes) {
  const uint32_t n = uint32_t(name.size());
  const uint64_t b = bytes;
  out_.write(reinterpret_cast<const char*>(&n), sizeof n);
  out_.write(name.data(), std::streamsize(n));
  out_.write(reinterpret_cast<const char*>(&b), sizeof b);
  out_.write(static_cast<const char*>(data), std::streamsize(bytes));
}

void CheckpointWriter::put(const std::string& name, const std::vector<std::string>& v) {
  put(name + ".count", uint64_t(v.size()));
  for (size_t i = 0; i < v.size(); ++i) put(name + "." + std::to_string(i), v[i]);
}

void CheckpointWriter::commit() {
  out_.flush();
  if (!out_) throw CheckpointError("writing checkpoint " + path_ + ".tmp failed");
  out_.close();
  std::filesystem::rename(path_ + ".tmp", path_);
}

CheckpointReader::CheckpointReader(std::string path) : path_(std::move(path)) {
  in_.open(path_, std::ios::binary);
  if (!in_) throw CheckpointError("cannot read checkpoint " + path_);
  char magic[4];
  uint32_t version = 0;
  in_.read(magic, 4);
  in_.read(reinterpret_cast<char*>(&version), sizeof version);
  if (!in_ || std::string(magic, 4) != std::string(kMagic, 4))
    throw CheckpointError(path_ + " is not a freetrim checkpoint");
  if (version != kVersion)
    throw CheckpointError(path_ + ": checkpoint format " + std::to_string(version) + ", this build reads " +
                          std::to_string(kVersion));
}

std::vector<char> CheckpointReader::section(const std::string& name) {
  uint32_t n = 0;
  in_.read(reinterpret_cast<char*>(&n), sizeof n);
  std::string got(n, '\0');
  in_.read(got.data(), std::streamsize(n));
  uint64_t bytes = 0;
  in_.read(reinterpret_cast<char*>(&bytes), sizeof bytes);
  if (!in_) throw CheckpointError(path_ + ": truncated before section '" + name + "'");
  if (got != name)
    throw CheckpointError(path_ + ": expected section '" + name + "', found '" + got +
                          "' (a checkpoint of another kind of run or version)");
  std::vector<char> b(bytes);
  in_.read(b.data(), std::streamsize(bytes));
  if (!in_) throw CheckpointError(path_ + ": truncated in section '" + name + "'");
  return b;
}

void CheckpointReader::mismatch(const std::string& name, size_t got, size_t want) const {
  throw CheckpointError(path_ + ": section '" + name + "' holds " + std::to_string(got) + " bytes, " +
                        std::to_string(want) + " expected (a checkpoint of another mesh or case?)");
}

void CheckpointReader::get(const std::string& name, std::string& s) {
  const std::vector<char> b = section(name);
  s.assign(b.begin(), b.end());
}

void CheckpointReader::get(const std::string& name, std::vector<std::string>& v) {
  uint64_t count = 0;
  get(name + ".count", count);
  v.resize(count);
  for (size_t i = 0; i < count; ++i) get(name + "." + std::to_string(i), v[i]);
}

}  // namespace ft::io
