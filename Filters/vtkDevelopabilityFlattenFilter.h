/**
 * @class   vtkDevelopabilityFlattenFilter
 * @brief   Flattens disk-shaped pieces into a true-scale layout (texture coordinates + flat mesh).
 *
 * Stein, Grinspun and Crane, "Developability of Triangle Meshes" (SIGGRAPH 2018), §4.4: the pieces
 * of a cut, piecewise developable surface are flattened by boundary first flattening (Sawhney and
 * Crane, "Boundary First Flattening", ACM TOG 2017) with zero log scale factor on the boundary
 * (boundary lengths kept; conformal, isometric on exactly developable pieces), at true scale, and
 * laid out side by side without touching, each turned so that its principal axis is horizontal.
 * With ResolveOverlaps, a piece whose layout overlaps itself (two boundary segments cross) is
 * split along a short interior path between the crossing segments and flattened again, until no
 * piece overlaps (the paper split such layouts by hand). With GlueCracks (default on), seam
 * branches that end inside a piece ("cracks", paper §4.4 and Fig. 19) are zipped closed from
 * their end while their two sides lie within CrackTolerance of each other in the layout, and the
 * piece is flattened again, round after round: fewer, larger pieces. The two copies of a glued
 * point are found by the input's vtkOriginalPointIds (Seam Cut's output has it) or, without that
 * array, by equal coordinates. BoundaryMode chooses what the boundary keeps: its lengths (default,
 * the paper's choice) or its angles.
 *
 * Input: vtkPolyData whose connected components are topological disks, typically the cut mesh of
 * Developability Seam Cut (port 0), or any disk-topology mesh. Coincident points are never merged
 * blindly: the duplicated points along Seam Cut's seams are the cut, and only crack gluing and
 * piece merging (MergePieces) join copies, where the layout shows that the seam is not needed. Polygons and strips are
 * triangulated; lines and vertices are ignored with a warning. The mesh must be manifold,
 * consistently oriented, finite and free of zero-area triangles, and every piece must be a disk;
 * otherwise the filter reports the problem (a piece that is not a disk by its number, Euler
 * characteristic and boundary loops) and fails with empty outputs. The input is never modified.
 *
 * Output port 0, the flattened mesh: the input points (unchanged, same order) and the triangulated
 * input's triangles (cell c = triangle c of the triangulated input), with the input's point, cell
 * and field arrays (input texture coordinates are replaced; an input PatchId, LogConformalFactor,
 * ... is replaced by the new one). When crack gluing merged the two copies of a seam point, they
 * become one point (the one with the smaller id; the other is dropped); when piece merging joins
 * two pieces, the copies of each point of the joined seam become one point (the larger piece's). When overlap splitting
 * cut a piece, the points on the split paths are duplicated as Seam Cut duplicates them (points ordered by input point, the copies of
 * one point next to each other, at its position, with its point data) and, unless the input has
 * one, a point array vtkOriginalPointIds (vtkIdType: the input point of each point) is added.
 * Added arrays:
 * - point data: the active texture coordinates "Texture Coordinates" (double, 2 components: the
 *   layout position, in the input's length units, not normalized) and LogConformalFactor (double:
 *   ½ log of the layout-to-3D area ratio of the point's triangles; 0 = no scale change);
 * - cell data: QuasiConformalDistortion (double: σ₁/σ₂ of the triangle's map 3D → 2D, 1 =
 *   conformal, +inf for a flipped triangle), AreaDistortion (double: signed area ratio σ₁σ₂,
 *   negative for a flipped triangle) and PatchId (int: the piece 0 … NumberOfPieces − 1, pieces
 *   numbered by their smallest triangle);
 * - field data: MeanAbsLogConformalFactor, MaxAbsLogConformalFactor, MaxQuasiConformalDistortion
 *   (double), FlippedTriangles, NumberOfPieces, OverlappingPieces (pieces still overlapping
 *   themselves; a warning when not 0), OverlapSplits (paths cut to remove overlaps),
 *   DistortionSlits (slits cut to bring pieces within DistortionTolerance), MergedPieces (merges
 *   of neighbouring pieces) and GluedCrackEdges (seam edges closed by crack gluing) (int),
 *   GluedCrackLength (their total 3D length, double).
 *
 * Output port 1, the layout: the same points, triangles and arrays as port 0, with every point at
 * (u, v, 0), its texture coordinates; point and cell normals are dropped (they no longer apply).
 *
 * Empty input gives empty outputs without error. Progress is reported from 0 to 1; the abort flag
 * is checked before flattening (an aborted run gives empty outputs and a warning).
 */
#ifndef vtkDevelopabilityFlattenFilter_h
#define vtkDevelopabilityFlattenFilter_h

#include "DevelopabilityFiltersModule.h" // for export macro
#include "vtkDevelopabilityAlgorithm.h"

class DEVELOPABILITYFILTERS_EXPORT vtkDevelopabilityFlattenFilter
  : public vtkDevelopabilityAlgorithm
{
public:
  static vtkDevelopabilityFlattenFilter* New();
  vtkTypeMacro(vtkDevelopabilityFlattenFilter, vtkDevelopabilityAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Gap between neighbouring pieces in the layout, as a fraction of the largest piece's extent.
   * Default 0.05; range [0, 10].
   */
  virtual void SetPieceMargin(double value);
  vtkGetMacro(PieceMargin, double);
  ///@}

  ///@{
  /**
   * Split pieces whose layout overlaps itself (two boundary segments cross) along a short interior
   * path between the crossing segments and flatten the parts again, until none overlaps. Off: such
   * pieces stay whole (reported in OverlappingPieces, with a warning). Default on.
   */
  vtkSetMacro(ResolveOverlaps, bool);
  vtkGetMacro(ResolveOverlaps, bool);
  vtkBooleanMacro(ResolveOverlaps, bool);
  ///@}

  /// Values of BoundaryMode.
  enum BoundaryModes
  {
    BOUNDARY_LENGTHS = 0, ///< u = 0 on the boundary: boundary edge lengths kept (conformal)
    BOUNDARY_ANGLES = 1   ///< boundary angles kept (Gauss–Bonnet excess spread), lengths follow
  };

  ///@{
  /**
   * What the boundary of each piece keeps (boundary first flattening's two boundary problems):
   * BOUNDARY_LENGTHS (default): zero log scale factor on the boundary, every boundary edge keeps
   * its 3D length and the boundary's curvature follows (the paper's choice: the least area
   * distortion, exact on developable pieces); BOUNDARY_ANGLES: the layout's boundary turns by the
   * 3D geodesic curvature at every boundary point (plus the piece's total interior angle defect,
   * spread by length, so that it closes) and the lengths follow.
   */
  virtual void SetBoundaryMode(int value);
  vtkGetMacro(BoundaryMode, int);
  void SetBoundaryModeToBoundaryLengths() { this->SetBoundaryMode(BOUNDARY_LENGTHS); }
  void SetBoundaryModeToBoundaryAngles() { this->SetBoundaryMode(BOUNDARY_ANGLES); }
  /// "BoundaryLengths", "BoundaryAngles" (as in the plugin XML and the CLI); "Unknown" otherwise.
  static const char* GetBoundaryModeName(int mode);
  /// The BoundaryMode value of a name above, or -1.
  static int GetBoundaryModeFromName(const char* name);
  ///@}

  ///@{
  /**
   * Glue cracks: zip seam branches that end inside a piece closed from their end while their two
   * sides lie within CrackTolerance of each other in the layout, flattening again after each
   * round (a round that would flip a triangle, add an overlap or break the disk is retried crack
   * by crack). Default on.
   */
  vtkSetMacro(GlueCracks, bool);
  vtkGetMacro(GlueCracks, bool);
  vtkBooleanMacro(GlueCracks, bool);
  ///@}

  ///@{
  /**
   * How close the two sides of a crack must lie in the layout to be glued, as a fraction of the
   * length of the seam edge they end: 0 glues only exactly coinciding sides. Default 0.02; range
   * [0, 1].
   */
  virtual void SetCrackTolerance(double value);
  vtkGetMacro(CrackTolerance, double);
  ///@}

  ///@{
  /**
   * While a piece flattens with a mean |log scale| (over its points) above this, slit it from its
   * interior point of largest |log scale| to its boundary along the most curved path (the
   * curvature below Seam Cut's threshold left inside it) and flatten it again, in rounds of 1,
   * 2, 4, … slits per flattening, at most 20 slits per piece; a slit that does not lower the mean
   * is undone. 0 turns slitting off. Default 0.001; range [0, 1].
   */
  virtual void SetDistortionTolerance(double value);
  vtkGetMacro(DistortionTolerance, double);
  ///@}

  ///@{
  /**
   * Merge pieces: join two neighbouring pieces along their common seam when their layouts
   * already fit together there. Smallest pieces first, the smaller piece is moved rigidly onto
   * the larger one along the longest stretch of their seam whose layout angles add up to a full
   * turn; the seam points there become one point, and the merge is kept when no triangle beside
   * the seam flips or distorts beyond the worse of the two pieces (or DistortionTolerance) and
   * the merged piece does not overlap itself. Then a piece that found no such fit (smallest
   * first) is welded to a neighbour along their whole seam and the union flattened again, kept
   * when its mean |log scale| stays within 0.003 (max 0.03) without overlap or flip. Fewer
   * pieces, shorter seams. Counted in MergedPieces. Default on.
   */
  vtkSetMacro(MergePieces, bool);
  vtkGetMacro(MergePieces, bool);
  vtkBooleanMacro(MergePieces, bool);
  ///@}

protected:
  vtkDevelopabilityFlattenFilter();
  ~vtkDevelopabilityFlattenFilter() override = default;

  int RequestSurfaceData(vtkPolyData* surface, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  // The parameter table of the Core holds these defaults; the constructor sets them from it.
  double PieceMargin = 0.05;
  bool ResolveOverlaps = true;
  int BoundaryMode = BOUNDARY_LENGTHS;
  bool GlueCracks = true;
  double CrackTolerance = 0.02;
  double DistortionTolerance = 0.001;
  bool MergePieces = true;

private:
  vtkDevelopabilityFlattenFilter(const vtkDevelopabilityFlattenFilter&) = delete;
  void operator=(const vtkDevelopabilityFlattenFilter&) = delete;
};

#endif
