#pragma once
/// @file MeshFileCheck.h
/// Checks of a mesh file's bytes before a reader allocates what its header claims: counts against
/// the file's size, list counts against the bytes left, vertex indices against the vertices. A
/// file that fails is refused with InvalidInputError naming the file and the fault; a file that
/// passes is safe to hand to a PLY, STL or OBJ reader (it may still be refused by it).

#include <string>
#include <string_view>

namespace developability
{

/// Checks the PLY file @p bytes (ASCII or binary, either byte order): a complete header of known
/// property types, element counts that fit in an int and in the file (each record's minimum
/// size), every list count within the bytes (binary) or the values of its line (ASCII) that
/// follow, and the indices of the faces' vertex lists within the vertices. @p name names the file
/// in the message.
void checkPlyFile(std::string_view bytes, const std::string& name);

/// Checks the STL file @p bytes: an ASCII STL ("solid" first, text only) passes; anything else is
/// read as binary and must hold the 84-byte header and the 50 bytes of each triangle it counts.
void checkStlFile(std::string_view bytes, const std::string& name);

/// Checks the OBJ file @p bytes: every index of a face, line or point (v, v/vt, v/vt/vn, v//vn;
/// negative ones count back from the last vertex so far) names an existing vertex, texture
/// coordinate and normal; 0 and indices that overflow are refused.
void checkObjFile(std::string_view bytes, const std::string& name);

} // namespace developability
