#pragma once
// Gmsh is one global state: one session at a time in this process (the .msh reader's and the
// Gmsh mesher's), initialised without the user's configuration files, silent, always finalised.
#include <gmsh.h>

#include <mutex>

namespace ft::io {

class GmshSession {
 public:
  GmshSession() : lock_(mutex()) {
    gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
    gmsh::option::setNumber("General.Terminal", 0);
  }
  ~GmshSession() { gmsh::finalize(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
};

}  // namespace ft::io
