#pragma once
// The error of a case that cannot run as given: its message names the file and the key.
#include <stdexcept>

namespace ft::io {

class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ft::io
