#pragma once
/// @file FuzzMeshEncoding.h
/// The byte layout the mesh fuzz target reads (decodeFuzzMesh) and the seed writer produces
/// (encodeFuzzMesh), so that any byte string is a mesh plus the options of one cheap run:
///
///   byte 0  flags: bit 0 raw coordinates (8-byte little-endian doubles, any bit pattern:
///           NaN, Inf, denormals, 1e308) instead of int8 / 16; bits 1–3 energy type (mod 6);
///           bits 4–5 flow iterations 0–3 (0 = evaluate only); bit 6 merge coincident vertices
///           first (as the readers' callers do); bit 7 run Seam Cut and Flatten on the result
///   byte 1  bits 0–5 #V (0–63); bit 6 one subdivision level; bit 7 no remeshing
///   byte 2  bits 0–6 #F (0–127)
///   then #V × 3 coordinates, then #F × 3 index bytes: 255 is −1, 254 is 2³⁰, any other byte b
///   is b mod (#V + 1) (so #V itself, out of range, stays reachable).
/// Counts larger than the remaining bytes allow are cut down to whole vertices / faces.

#include "developability/energy/Energy.h"
#include "developability/mesh/TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace developability
{
namespace fuzz
{

constexpr int maximumVertices = 63;
constexpr int maximumFaces = 127;

/// A decoded fuzz input: the mesh and the options of the run over it.
struct FuzzCase
{
  TriangleMesh mesh;
  EnergyType energyType = EnergyType::Covariance;
  int iterations = 0;
  int subdivisionLevels = 0;
  bool remesh = true;
  bool mergeCoincident = false;
  bool cutAndFlatten = false;
};

/// Decodes any byte string (layout in the file comment). Never fails.
inline FuzzCase decodeFuzzMesh(const std::uint8_t* data, std::size_t size)
{
  FuzzCase result;
  auto byteAt = [&](std::size_t k) { return k < size ? data[k] : std::uint8_t(0); };
  const std::uint8_t flags = byteAt(0);
  const bool raw = flags & 1;
  result.energyType = static_cast<EnergyType>(((flags >> 1) & 7) % 6);
  result.iterations = (flags >> 4) & 3;
  result.mergeCoincident = (flags >> 6) & 1;
  result.cutAndFlatten = (flags >> 7) & 1;
  result.subdivisionLevels = (byteAt(1) >> 6) & 1;
  result.remesh = !((byteAt(1) >> 7) & 1);

  // Cut the counts down to what the bytes hold.
  const std::size_t coordinateBytes = raw ? 8 : 1;
  std::size_t available = size > 3 ? size - 3 : 0;
  std::size_t nV = byteAt(1) & 63;
  nV = std::min(nV, available / (3 * coordinateBytes));
  available -= nV * 3 * coordinateBytes;
  std::size_t nF = byteAt(2) & 127;
  nF = std::min(nF, available / 3);

  std::size_t offset = 3;
  result.mesh.vertices.resize(static_cast<Index>(nV), 3);
  for (std::size_t v = 0; v < nV; ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      double value = 0.0;
      if (raw)
      {
        std::uint64_t bits = 0;
        for (int b = 0; b < 8; ++b)
        {
          bits |= static_cast<std::uint64_t>(data[offset + b]) << (8 * b);
        }
        std::memcpy(&value, &bits, sizeof value);
        offset += 8;
      }
      else
      {
        value = static_cast<std::int8_t>(data[offset]) / 16.0;
        offset += 1;
      }
      result.mesh.vertices(static_cast<Index>(v), c) = value;
    }
  }
  result.mesh.faces.resize(static_cast<Index>(nF), 3);
  for (std::size_t f = 0; f < nF; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::uint8_t b = data[offset++];
      const Index index = b == 255 ? -1 : b == 254 ? (1 << 30) : static_cast<Index>(b % (nV + 1));
      result.mesh.faces(static_cast<Index>(f), c) = index;
    }
  }
  return result;
}

/// Encodes @p fuzzCase so that decodeFuzzMesh() gives it back (coordinates exactly when @p raw;
/// otherwise rounded to multiples of 1/16 in [−8, 7.9375]). Precondition: at most maximumVertices
/// vertices and maximumFaces faces, indices in [0, #V) or −1.
inline std::vector<std::uint8_t> encodeFuzzMesh(const FuzzCase& fuzzCase, bool raw)
{
  const TriangleMesh& mesh = fuzzCase.mesh;
  std::vector<std::uint8_t> bytes;
  bytes.push_back(static_cast<std::uint8_t>((raw ? 1 : 0) |
    (static_cast<int>(fuzzCase.energyType) << 1) | ((fuzzCase.iterations & 3) << 4) |
    (fuzzCase.mergeCoincident ? 64 : 0) | (fuzzCase.cutAndFlatten ? 128 : 0)));
  bytes.push_back(static_cast<std::uint8_t>(mesh.numberOfVertices() |
    (fuzzCase.subdivisionLevels > 0 ? 64 : 0) | (fuzzCase.remesh ? 0 : 128)));
  bytes.push_back(static_cast<std::uint8_t>(mesh.numberOfFaces()));
  for (Index v = 0; v < mesh.numberOfVertices(); ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double value = mesh.vertices(v, c);
      if (raw)
      {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &value, sizeof value);
        for (int b = 0; b < 8; ++b)
        {
          bytes.push_back(static_cast<std::uint8_t>(bits >> (8 * b)));
        }
      }
      else
      {
        const double scaled = std::round(std::min(std::max(value * 16.0, -128.0), 127.0));
        bytes.push_back(static_cast<std::uint8_t>(static_cast<std::int8_t>(scaled)));
      }
    }
  }
  for (Index f = 0; f < mesh.numberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Index index = mesh.faces(f, c);
      bytes.push_back(static_cast<std::uint8_t>(index < 0 ? 255 : index));
    }
  }
  return bytes;
}

} // namespace fuzz
} // namespace developability
