/// @file FuzzMeshFile.cpp
/// libFuzzer target over the checks of mesh files (developability/io/MeshFileCheck.h) that run
/// before VTK's readers see a file: byte 0 picks the format (mod 3: PLY, STL, OBJ), the rest is
/// the file. Beyond "no crash, no sanitizer report": only InvalidInputError may be thrown, and
/// its message names the file. The readers themselves (VTK) are exercised through the command
/// line by the ctest BadInput.MutatedFiles.
///
/// With `--write-seeds DIRECTORY` as its only argument it writes its seed corpus instead: an
/// octahedron as ASCII and binary PLY (both byte orders), ASCII and binary STL and OBJ.

#include "developability/Errors.h"
#include "developability/io/MeshFileCheck.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>
#include <string_view>

using namespace developability;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
  {
    return 0;
  }
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::string name = "fuzz-input";
  try
  {
    switch (data[0] % 3)
    {
      case 0:
        checkPlyFile(bytes, name);
        break;
      case 1:
        checkStlFile(bytes, name);
        break;
      default:
        checkObjFile(bytes, name);
    }
  }
  catch (const InvalidInputError& error)
  {
    if (std::string(error.what()).find("'" + name + "'") == std::string::npos)
    {
      std::fprintf(stderr, "developability fuzz: a refusal that does not name the file: %s\n",
        error.what());
      std::abort();
    }
  }
  return 0;
}

namespace
{

const double kPoints[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
  { 0, 0, -1 } };
const int kFaces[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 },
  { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };

template <class T>
void append(std::string& bytes, T value, bool littleEndian)
{
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  for (size_t k = 0; k < sizeof(T); ++k)
  {
    bytes.push_back(static_cast<char>(raw[littleEndian ? k : sizeof(T) - 1 - k]));
  }
}

std::string plyHeader(const char* format)
{
  return std::string("ply\nformat ") + format +
    " 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 8\nproperty list uchar int vertex_indices\nend_header\n";
}

int writeSeeds(const std::string& directory)
{
  std::string ascii = plyHeader("ascii");
  for (const auto& p : kPoints)
  {
    ascii += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
  }
  for (const auto& f : kFaces)
  {
    ascii += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
      std::to_string(f[2]) + "\n";
  }
  std::string binary[2];
  for (int order = 0; order < 2; ++order)
  {
    const bool little = order == 0;
    binary[order] = plyHeader(little ? "binary_little_endian" : "binary_big_endian");
    for (const auto& p : kPoints)
    {
      for (const double x : p)
      {
        append(binary[order], static_cast<float>(x), little);
      }
    }
    for (const auto& f : kFaces)
    {
      binary[order].push_back(3);
      for (const int i : f)
      {
        append(binary[order], static_cast<std::int32_t>(i), little);
      }
    }
  }
  std::string stlAscii = "solid octahedron\n";
  std::string stlBinary(80, ' ');
  append(stlBinary, static_cast<std::uint32_t>(8), true);
  std::string obj;
  for (const auto& p : kPoints)
  {
    obj += "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) +
      "\n";
  }
  for (const auto& f : kFaces)
  {
    stlAscii += "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 12; ++k)
    {
      append(stlBinary, 0.0f, true);
    }
    stlBinary += std::string(2, '\0');
    for (const int i : f)
    {
      stlAscii += "vertex " + std::to_string(kPoints[i][0]) + " " + std::to_string(kPoints[i][1]) +
        " " + std::to_string(kPoints[i][2]) + "\n";
    }
    stlAscii += "endloop\nendfacet\n";
    obj += "f " + std::to_string(f[0] + 1) + " " + std::to_string(f[1] + 1) + " " +
      std::to_string(f[2] + 1) + "\n";
  }
  stlAscii += "endsolid octahedron\n";
  const std::pair<const char*, std::string> seeds[] = { { "ascii-ply", '\0' + ascii },
    { "binary-le-ply", '\0' + binary[0] }, { "binary-be-ply", '\0' + binary[1] },
    { "ascii-stl", '\1' + stlAscii }, { "binary-stl", '\1' + stlBinary }, { "obj", '\2' + obj } };
  for (const auto& [name, bytes] : seeds)
  {
    std::ofstream out(directory + "/" + name, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out)
    {
      std::fprintf(stderr, "cannot write %s/%s\n", directory.c_str(), name);
      return 1;
    }
  }
  return 0;
}

} // namespace

/// `--write-seeds DIRECTORY` writes the seeds and exits before libFuzzer starts.
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv)
{
  if (*argc == 3 && std::strcmp((*argv)[1], "--write-seeds") == 0)
  {
    std::exit(writeSeeds((*argv)[2]));
  }
  return 0;
}
