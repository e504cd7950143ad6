#pragma once
// File readers behind loadCloud (cloud_io.h). Our own, not PCL's: PCL 1.13's
// reader crashes on some malformed files, and reading straight into our cloud
// halves the peak memory of a load.
#include <string>

#include "core/types.h"

namespace seamline::detail {

// PCD v0.7: ascii, binary and binary_compressed (LZF), any field layout with x y z.
PointCloud readPcd(const std::string& path);
// PLY: ascii and binary_little_endian, the vertex element's x y z [red green blue].
PointCloud readPly(const std::string& path);

// liblzf's format as PCL writes it; false when the data is corrupt.
bool lzfDecompress(const unsigned char* in, std::size_t in_len, unsigned char* out, std::size_t out_len);

}  // namespace seamline::detail
