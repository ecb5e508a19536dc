/**
 * @file vtkDevelopabilityMeshConversion.h
 * Private conversion between vtkPolyData and developability::TriangleMesh, shared by every
 * Developability filter: triangulation, coincident-point merge, and output construction with the
 * attribute policy (point data mapped through the merge, cell data passed, stale normals dropped).
 */
#ifndef vtkDevelopabilityMeshConversion_h
#define vtkDevelopabilityMeshConversion_h

#include "developability/mesh/TriangleMesh.h"
#include "developability/pattern/CuttingPattern.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace vtkDevelopabilityMeshConversion
{

/// What triangulatePolygons() did to the polygons of its input.
struct TriangulationReport
{
  vtkIdType polygons = 0;          ///< polygons of more than 3 corners triangulated
  vtkIdType fans = 0;              ///< of these, polygons whose projection allowed no ear clipping
  vtkIdType repeatedCorners = 0;   ///< polygons with a corner repeated next to itself (read once)
  vtkIdType stripTriangles = 0;    ///< triangles of triangle strips
};

/// A vtkPolyData's surface as a TriangleMesh, with what is needed to map attributes back.
struct TriangleMeshInput
{
  /// The triangles (points shared with the input, point data = input point data, cell data = one
  /// tuple per triangle).
  vtkSmartPointer<vtkPolyData> triangles;
  developability::TriangleMesh mesh;
  /// For each mesh vertex, the input point it represents.
  std::vector<vtkIdType> meshToInputPoint;
  vtkIdType ignoredVertexCells = 0;
  vtkIdType ignoredLineCells = 0;
  TriangulationReport triangulation; ///< what the triangulation of the polygons did
  vtkIdType mergedPoints = 0;
};

/// The polygons and strips of @p input as triangles: its points and point data shared, each
/// triangle with the cell data of its cell; vertex and line cells left out. A triangle stays as it
/// is (repeated corners included: validation reports them); a polygon of n > 3 corners becomes
/// n - 2 triangles (developability::polygonTriangles()) after a corner repeated next to itself is
/// read once; a strip of n points gives its n - 2 triangles, alternately reoriented, less those
/// that repeat a point (the strip's joints). Throws developability::InvalidInputError naming the
/// polygon (its cell id) for a polygon that uses a point twice apart, or has fewer than 3 corners.
/// Never modifies @p input.
vtkSmartPointer<vtkPolyData> triangulatePolygons(
  vtkPolyData* input, TriangulationReport* report = nullptr);

/// Triangulates polygons and strips of @p input (triangulatePolygons()), ignores vertex and line cells
/// (counted), copies the points in double precision and, if @p mergeCoincidentPoints, merges
/// points with identical coordinates (stable: a clean mesh keeps its point order).
/// Never modifies @p input. Throws developability::InvalidInputError on unconvertible input.
TriangleMeshInput extractTriangleMesh(vtkPolyData* input, bool mergeCoincidentPoints);

/// A new vtkPolyData with double-precision points @p vertices and triangles @p faces, no
/// attributes.
vtkSmartPointer<vtkPolyData> makeTriangleSurface(
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces);

/// A new vtkPolyData with points @p vertices and triangles @p faces whose point data are those of
/// @p source mapped through source.meshToInputPoint (normals dropped: the geometry changed) and
/// whose cell data are those of source.triangles (same triangle order; cell normals dropped).
/// When the connectivity changed, @p vertexOrigin / @p faceOrigin give for each output vertex /
/// face the mesh vertex / triangle of @p source it descends from, and attributes are copied from
/// there (nullptr: identity). The input's field data are passed.
vtkSmartPointer<vtkPolyData> buildOutput(const TriangleMeshInput& source,
  const Eigen::MatrixX3d& vertices, const Eigen::MatrixX3i& faces, vtkPolyData* input,
  const std::vector<developability::Index>* vertexOrigin = nullptr,
  const std::vector<developability::Index>* faceOrigin = nullptr);

/// Per mesh vertex of @p source, 1 where the input point-data array @p name (any numeric type,
/// first component) is non-zero. Throws developability::InvalidInputError when there is no such
/// numeric point array.
std::vector<char> markedVertices(const TriangleMeshInput& source, const std::string& name);

/// Adds (replacing any array of the same name) a point-data array of 1 or 3 components.
void setPointArray(vtkPolyData* output, const char* name, const Eigen::VectorXd& values);
void setPointArray(vtkPolyData* output, const char* name, const Eigen::MatrixX3d& values);

/// Adds (replacing any array of the same name) a 1-component vtkIdTypeArray to the point data.
void setPointIdArray(vtkPolyData* output, const char* name, const std::vector<vtkIdType>& values);

/// Adds (replacing any array of the same name) a 1-component cell-data array: vtkIntArray or
/// vtkDoubleArray.
void setCellArray(
  vtkPolyData* output, const char* name, const std::vector<developability::Index>& values);
void setCellArray(vtkPolyData* output, const char* name, const std::vector<double>& values);

/// Adds (replacing) field-data arrays.
void setFieldArray(vtkPolyData* output, const char* name, const std::vector<double>& values);
void setFieldArray(vtkPolyData* output, const char* name, int value);

/// The cutting pattern's input from Developability Flatten's first output @p flattened: layout =
/// its texture coordinates, its triangles with their cell data PatchId, and as original ids its
/// point data vtkOriginalPointIds or, without them, one id per distinct 3D position (so that a
/// cut mesh that lost the array still gets seam labels). With @p scoreLines also its 3D points
/// and its point data RulingDirection (which the flow computes and Seam Cut and Flatten pass on).
/// Throws developability::InvalidInputError naming what is missing.
developability::CuttingPatternInput extractCuttingPatternInput(
  vtkPolyData* flattened, bool scoreLines);

} // namespace vtkDevelopabilityMeshConversion

#endif
