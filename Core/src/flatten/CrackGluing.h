#pragma once
/// @file CrackGluing.h
/// Crack gluing (the developability paper §4.4, Fig. 19; FlattenOptions::glueCracks), private to
/// Core: every crack (a seam branch ending inside a piece) is zipped closed from its tip while its
/// two sides lie on each other in the layout.

#include "developability/flatten/Flatten.h"

#include <vector>

namespace developability
{
namespace flatten
{

/// The input with the cracks of every piece glued (FlattenOptions::glueCracks): the kept
/// vertices in input order.
struct GluedMesh
{
  TriangleMesh mesh;
  std::vector<Index> inputVertex; ///< per vertex of mesh, the input vertex
  Index edges = 0;
  double length = 0.0;
  /// Per piece (numbered as findPieces numbers them, which gluing does not change): the layout
  /// crack gluing ended with, per face corner of the piece's faces in order (0 rows: none).
  std::vector<Eigen::MatrixX2d> cornerLayouts;
  std::vector<double> closingCorrections;
};

/// Glues the cracks of every piece of @p mesh. @p identity: per vertex, the 3D point it is a copy
/// of. Throws InvalidInputError naming the first piece that is not a disk.
GluedMesh glueCracks(
  const TriangleMesh& mesh, const std::vector<Index>& identity, const FlattenOptions& options);

} // namespace flatten
} // namespace developability
