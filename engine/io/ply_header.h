// The header of a PLY file, checked before Assimp reads the file. Debian 12's Assimp 5.2.5 trusts
// it: a header running on into binary data made it read out of its buffer, an end_header not
// ending its line made it hang, and an element count far beyond the file made it allocate 11 GB
// (all found by tests/fuzz/mesh_ply_fuzz; regressions/mesh_ply/). The grammar (Paul Bourke's
// description of the format, as Assimp and the scanners' exporters write it):
//   ply
//   format ascii | binary_little_endian | binary_big_endian 1.0
//   comment <text> | obj_info <text>
//   element <name> <count>
//   property <type> <name> | property list <count type> <type> <name>
//   end_header
// with the types char uchar short ushort int uint float double and int8 ... float64. Each record
// of an element takes at least a known number of bytes (binary: its scalars' sizes, a list its
// count's; ASCII: two a property, a digit and a separator), so the counts must fit in the bytes
// after the header: no count can make a reader allocate more than the file could hold.
#pragma once

#include <string>

namespace quern::io {

// No-op unless the file starts with "ply"; else InputError naming the file and the header line.
void checkPlyHeader(const std::string& path);

}  // namespace quern::io
