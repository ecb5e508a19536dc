/**
 * @file vtkDevelopabilityAlgorithmInternals.h
 * Private, Core-typed helpers of vtkDevelopabilityAlgorithm (kept out of its wrapped public
 * header): extraction of the input's surface to a Core mesh, validation and progress, each with
 * the messages shared by every Developability filter.
 */
#ifndef vtkDevelopabilityAlgorithmInternals_h
#define vtkDevelopabilityAlgorithmInternals_h

#include "vtkDevelopabilityMeshConversion.h"

#include "developability/Progress.h"
#include "developability/mesh/TriangleMesh.h"

class vtkDevelopabilityAlgorithm;
class vtkPolyData;

class vtkDevelopabilityAlgorithmInternals
{
public:
  /**
   * The triangulated surface of @p input (vtkDevelopabilityMeshConversion::extractTriangleMesh),
   * with the warning "Ignoring N vertex cells and M line cells: <SurfacesOnlyMessage>." of
   * @p self when the input has vertex or line cells. An empty mesh means no surface cells (the
   * filter's outputs stay empty). Throws developability::InvalidInputError on unconvertible input.
   */
  static vtkDevelopabilityMeshConversion::TriangleMeshInput ExtractSurface(
    vtkDevelopabilityAlgorithm* self, vtkPolyData* input, bool mergeCoincidentPoints);

  /**
   * Whether @p source's mesh is a valid triangle mesh (developability::validateTriangleMesh;
   * zero-area triangles allowed when @p allowZeroAreaTriangles). Otherwise reports
   * "<InvalidMeshMessage>: <problems>[ (… made by merging the input's coincident points …)]
   * [ (MergeCoincidentPoints is off)]." on @p self and returns false; the merge is named when the
   * unmerged triangles have fewer non-manifold vertices and edges.
   */
  static bool ValidateSurface(vtkDevelopabilityAlgorithm* self,
    const vtkDevelopabilityMeshConversion::TriangleMeshInput& source, bool mergeCoincidentPoints,
    bool allowZeroAreaTriangles);

  /**
   * A Core progress callback for @p self: fractions f ∈ [0, 1] are reported as
   * UpdateProgress(start + (end − start) f), the abort request is GetAbortExecute(), and a
   * stage s sets the progress text "<FilterLabel>: s". A poll of the abort more than 0.1 s after
   * the last progress event repeats that event, so that a GUI that handles its clicks on progress
   * events (ParaView's abort button) hears them also during one long evaluation.
   */
  static developability::Progress MakeProgress(
    vtkDevelopabilityAlgorithm* self, double start = 0.0, double end = 1.0);

  /**
   * The default of the property @p name of the filter @p algorithm ("DevelopabilityFlow", …)
   * from the Core's parameter table (developability/Parameters.h): the one source the filters'
   * constructors, the plugin XML and the command line agree with.
   */
  static double ParameterDefault(const char* algorithm, const char* name);
};

#endif
