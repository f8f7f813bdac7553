#pragma once
// The sizes a .vtu's XML declares (NumberOfPoints, NumberOfCells, NumberOfComponents,
// NumberOfTuples), checked against what the file's bytes can hold before VTK allocates arrays of
// those sizes: VTK 9.1 takes them on trust (a corrupt count, or a negative number of components,
// makes it allocate gigabytes or throw std::length_error from inside the reader).
#include <string>
#include <string_view>

namespace ft::io {

// Throws mesh::MeshError naming the file, the attribute and its value unless every declared
// count is a plain decimal integer, the numbers of components are at least 1, and the values
// they declare (points x 3, cells, components x the larger count, tuples x components) are no
// more than the data could hold: one byte per value in an uncompressed file (no encoding VTK
// writes takes less), 1032 per byte in a compressed one (deflate's largest ratio; VTK's LZ4
// reaches at most 255).
void check_vtu_declared_sizes(std::string_view text, const std::string& path);

}  // namespace ft::io
