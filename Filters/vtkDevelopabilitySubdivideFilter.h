/**
 * @class   vtkDevelopabilitySubdivideFilter
 * @brief   Regular 4-1 (midpoint) subdivision of a triangle mesh, without smoothing.
 *
 * Splits every triangle into four by its edge midpoints, NumberOfSubdivisions times (Stein,
 * Grinspun and Crane, "Developability of Triangle Meshes", SIGGRAPH 2018, §4.2): the shape is
 * unchanged, the mesh gets finer so that a following Developability Flow can refine its seams.
 * Each level multiplies the number of triangles by 4 and adds one point per edge.
 *
 * Input: vtkPolyData. Polygons and strips are triangulated; lines and vertices are ignored with a
 * warning; coincident points are merged when MergeCoincidentPoints is on. The mesh must be
 * manifold, consistently oriented and finite (zero-area triangles are allowed: they give zero-area
 * children), otherwise the filter reports the problem and its count and fails. The input is never
 * modified.
 *
 * Output: the original (triangulated, merged) points first, unchanged and in order, then per level
 * one midpoint per edge, numbered in the order the edges are first met walking the triangles and
 * their corners. The children of triangle c of a level are 4c .. 4c+3 of the next, with the
 * parent's orientation. Point data are interpolated at every new point (the mean of the edge's two
 * end points, per level; arrays whose interpolation is off in the input are left out); cell data
 * are copied to the four children; field data are passed; point and cell normals are dropped
 * (stale).
 *
 * NumberOfSubdivisions = 0 returns the triangulated, merged input: for a clean manifold triangle
 * mesh its points in the same order.
 *
 * Progress is reported once per level; the abort flag (SetAbortExecute) is checked after every
 * level and the last completed level is returned.
 */
#ifndef vtkDevelopabilitySubdivideFilter_h
#define vtkDevelopabilitySubdivideFilter_h

#include "DevelopabilityFiltersModule.h" // for export macro
#include "vtkDevelopabilityAlgorithm.h"

class DEVELOPABILITYFILTERS_EXPORT vtkDevelopabilitySubdivideFilter
  : public vtkDevelopabilityAlgorithm
{
public:
  static vtkDevelopabilitySubdivideFilter* New();
  vtkTypeMacro(vtkDevelopabilitySubdivideFilter, vtkDevelopabilityAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of 4-1 subdivisions: the output has 4^n times as many triangles as the triangulated
   * input. 0 returns the triangulated, merged input. Default 1; range [0, 8].
   */
  virtual void SetNumberOfSubdivisions(int value);
  vtkGetMacro(NumberOfSubdivisions, int);
  ///@}

  ///@{
  /**
   * Merge points with identical coordinates before building connectivity (readers such as OBJ
   * split points at texture seams, which would leave cracks). Default on.
   */
  vtkSetMacro(MergeCoincidentPoints, bool);
  vtkGetMacro(MergeCoincidentPoints, bool);
  vtkBooleanMacro(MergeCoincidentPoints, bool);
  ///@}

protected:
  vtkDevelopabilitySubdivideFilter();
  ~vtkDevelopabilitySubdivideFilter() override = default;

  int RequestSurfaceData(vtkPolyData* surface, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  // The parameter table of the Core holds these defaults; the constructor sets them from it.
  int NumberOfSubdivisions = 1;
  bool MergeCoincidentPoints = true;

private:
  vtkDevelopabilitySubdivideFilter(const vtkDevelopabilitySubdivideFilter&) = delete;
  void operator=(const vtkDevelopabilitySubdivideFilter&) = delete;
};

#endif
