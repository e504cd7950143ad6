#pragma once
// One number of a binary body (PCD, PLY) read from its possibly unaligned bytes
// in the machine's order, as a double: the readers' one way to load a field.
#include <cstring>

namespace seamline {

template <class T> double loadAs(const unsigned char* bytes) {
  T v;
  std::memcpy(&v, bytes, sizeof v);
  return static_cast<double>(v);
}

}  // namespace seamline
