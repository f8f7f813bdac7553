#pragma once
// Checkpoints of a time-accurate run: a binary file of named sections, each the raw bytes of the
// state a component needs to continue exactly as if it had not stopped (bit for bit: nothing is
// recomputed from rounded or re-derived values). Written to `path.tmp`, flushed, then renamed
// over `path`, so a run killed while writing leaves the previous checkpoint whole.
//
// Layout: "FTCK" + format version, then sections (name, byte count, bytes). A reader takes the
// sections in the order they were written and checks each name and size: a checkpoint of another
// mesh, case or version fails with a message that names the file and the section.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace ft::io {

// Values stored as their bytes: trivially copyable types, and Eigen's fixed 3-vectors (three
// contiguous doubles, though Eigen declares its own copy constructor).
template <class T>
inline constexpr bool kRawBytes = std::is_trivially_copyable_v<T> || std::is_same_v<T, Eigen::Vector3d>;

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CheckpointWriter {
 public:
  explicit CheckpointWriter(std::string path);
  // Trivially copyable values, vectors of them, strings and vectors of strings.
  template <class T>
  void put(const std::string& name, const T& value) {
    static_assert(kRawBytes<T>);
    section(name, &value, sizeof(T));
  }
  template <class T>
  void put(const std::string& name, const std::vector<T>& v) {
    static_assert(kRawBytes<T>);
    section(name, v.data(), v.size() * sizeof(T));
  }
  void put(const std::string& name, const std::string& s) { section(name, s.data(), s.size()); }
  void put(const std::string& name, const std::vector<std::string>& v);
  // Flush and move into place.
  void commit();

 private:
  void section(const std::string& name, const void* data, size_t bytes);
  std::string path_;
  std::ofstream out_;
};

class CheckpointReader {
 public:
  explicit CheckpointReader(std::string path);
  template <class T>
  void get(const std::string& name, T& value) {
    static_assert(kRawBytes<T>);
    const std::vector<char> b = section(name);
    if (b.size() != sizeof(T)) mismatch(name, b.size(), sizeof(T));
    std::memcpy(static_cast<void*>(&value), b.data(), sizeof(T));
  }
  // A vector's size must be `expected` (the mesh's), unless expected < 0.
  template <class T>
  void get(const std::string& name, std::vector<T>& v, long expected = -1) {
    static_assert(kRawBytes<T>);
    const std::vector<char> b = section(name);
    if (b.size() % sizeof(T) != 0 || (expected >= 0 && b.size() != size_t(expected) * sizeof(T)))
      mismatch(name, b.size(), expected >= 0 ? size_t(expected) * sizeof(T) : 0);
    v.resize(b.size() / sizeof(T));
    if (!b.empty()) std::memcpy(static_cast<void*>(v.data()), b.data(), b.size());
  }
  void get(const std::string& name, std::string& s);
  void get(const std::string& name, std::vector<std::string>& v);
  const std::string& path() const { return path_; }

 private:
  std::vector<char> section(const std::string& name);
  [[noreturn]] void mismatch(const std::string& name, size_t got, size_t want) const;
  std::string path_;
  std::ifstream in_;
};

}  // namespace ft::io
