/**
 * @class   vtkDevelopabilitySeamCutFilter
 * @brief   Cuts a piecewise developable surface open along its seams into disk-like pieces.
 *
 * Stein, Grinspun and Crane, "Developability of Triangle Meshes" (SIGGRAPH 2018), §4.4: every
 * interior vertex whose developability energy exceeds EnergyThreshold (the paper's ε) or whose
 * angle defect exceeds AngleDefectThreshold becomes a puncture. With CutMode Seams (the default)
 * the closed seam curves through those curved vertices, where the flow has gathered the
 * curvature, are cut first and in full (thinned to one edge wide; regions under 1 % of their
 * component's area are merged into their largest neighbour), so that each piece is one
 * developable patch, and so is every edge across which the surface folds back onto itself
 * (neighbouring unit normals N·N < −0.9: a fold no sheet can make inside a piece); CutMode
 * Punctures skips that step. Then a cut graph through all punctures, all boundary loops and, on surfaces of genus
 * g > 0, a system of 2g loops makes every piece a topological disk, ready for flattening. Cut
 * paths are shortest paths for the edge weight |e| · (LengthWeight + RulingWeight · (1 − a_e)),
 * a_e ∈ [0, 1] the alignment of the edge with the ruling directions at its ends, so that seams
 * prefer to follow the rulings. A closed component without a puncture is cut from its vertex of
 * largest energy; a closed component whose cut would have fewer than two edges is cut along the
 * cheapest path of two edges (the least a vertex–face mesh can represent).
 *
 * Input: vtkPolyData, typically the output of Developability Flow. The per-vertex energy is the
 * input's point array DevelopabilityEnergy (1 component) when present; otherwise it is computed
 * with EnergyType, exactly as Developability Flow with MaximumIterations = 0 computes it. The
 * ruling directions are the input's point array RulingDirection (3 components) when present,
 * otherwise computed the same way. Polygons and strips are triangulated; lines and vertices are
 * ignored with a warning; coincident points are merged when MergeCoincidentPoints is on. The mesh
 * must be manifold, consistently oriented and finite (and, when the energy has to be computed,
 * free of zero-area triangles), otherwise the filter reports the problem and its count and fails.
 * The input is never modified.
 *
 * Output port 0, the cut mesh: the same triangles (cell c = triangle c of the triangulated input)
 * and the same positions, with every point on the cut duplicated once per wedge (maximal fan of
 * triangles between two cut or boundary edges). Point data: the input's point arrays copied from
 * the point each copy comes from, vtkOriginalPointIds (vtkIdType: that input point id), and the
 * computed DevelopabilityEnergy, GaussianCurvature and RulingDirection when the input lacks them
 * and they were computed. Cell data: the input's cell arrays and PatchId (int, the piece
 * 0 … NumberOfPieces − 1, pieces numbered by their smallest triangle). Field data: the input's,
 * NumberOfPieces (int), SeamLength (double, total length of the cut edges), NumberOfPunctures
 * (int) and PieceCurvature (double, one tuple per piece: Σ|Ω| of the input points inside it, on
 * neither the cut nor the boundary — the curvature its flattening must absorb; 0 means the piece
 * flattens isometrically).
 *
 * Output port 1, the seams: one polyline per maximal cut path between branch points, end points
 * and boundary points (a closed loop repeats its first point last); every cut edge lies in
 * exactly one polyline. Points: the input points on the cut, each once, at their input positions.
 * Point data: the input's point arrays (normals dropped) and vtkOriginalPointIds. Cell data:
 * Length (double). Field data: NumberOfPieces, SeamLength and NumberOfPunctures.
 *
 * Progress is reported from 0 to 1; the abort flag is checked before the cut (an aborted run gives
 * empty outputs).
 */
#ifndef vtkDevelopabilitySeamCutFilter_h
#define vtkDevelopabilitySeamCutFilter_h

#include "DevelopabilityFiltersModule.h" // for export macro
#include "vtkDevelopabilityAlgorithm.h"

class DEVELOPABILITYFILTERS_EXPORT vtkDevelopabilitySeamCutFilter
  : public vtkDevelopabilityAlgorithm
{
public:
  static vtkDevelopabilitySeamCutFilter* New();
  vtkTypeMacro(vtkDevelopabilitySeamCutFilter, vtkDevelopabilityAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of CutMode.
  enum CutModes
  {
    SEAMS = 0,
    PUNCTURES = 1
  };

  ///@{
  /**
   * SEAMS (default): cut the closed seam curves through the curved points in full, then join the
   * remaining punctures, boundaries and handles; PUNCTURES: one cut graph through the punctures
   * alone (a Steiner tree on a sphere), as before seam extraction. Range [0, 1].
   */
  virtual void SetCutMode(int value);
  vtkGetMacro(CutMode, int);
  void SetCutModeToSeams() { this->SetCutMode(SEAMS); }
  void SetCutModeToPunctures() { this->SetCutMode(PUNCTURES); }
  /// The entry text of a CutMode value ("Seams", "Punctures"; "Unknown" otherwise).
  static const char* GetCutModeName(int mode);
  /// The CutMode value of a name above, or -1.
  static int GetCutModeFromName(const char* name);
  ///@}

  ///@{
  /**
   * ε of §4.4: interior points whose DevelopabilityEnergy exceeds it are punctures, which the
   * cut passes through (boundary points never are). The paper's Fig. 20 uses 0.01 … 0.001.
   * Default 1e-3; range [0, 1e9].
   */
  virtual void SetEnergyThreshold(double value);
  vtkGetMacro(EnergyThreshold, double);
  ///@}

  ///@{
  /**
   * Interior points whose angle defect |Ω| (GaussianCurvature, radians) exceeds it are punctures
   * too (in Seams mode: the curved points the seam curves run through): a point with Ω ≠ 0 left
   * inside a piece forces scale distortion into its flattening, and the covariance energy misses
   * SPIKE-like vertices (small λ, large Ω; paper §4.1, Fig. 9). Measured on the flowed bunny,
   * spot and fish meshes: 0.003 brings the mean |log scale| of the flattening to 0.0043, 0.0025
   * and 0.0032 (from 0.021, 0.0061, 0.027 at 0.05) and the max to 0.025 or less, for 2–50 % more
   * seam. Default 0.003; range [0, 1e9] (a large value disables the test).
   */
  virtual void SetAngleDefectThreshold(double value);
  vtkGetMacro(AngleDefectThreshold, double);
  ///@}

  ///@{
  /**
   * The energy computed when the input has no point array DevelopabilityEnergy (ignored
   * otherwise). Default COVARIANCE (0); range [0, 5].
   */
  virtual void SetEnergyType(int value);
  vtkGetMacro(EnergyType, int);
  void SetEnergyTypeToCovariance() { this->SetEnergyType(COVARIANCE); }
  void SetEnergyTypeToCovarianceMax() { this->SetEnergyType(COVARIANCE_MAX); }
  void SetEnergyTypeToCombinatorial() { this->SetEnergyType(COMBINATORIAL); }
  void SetEnergyTypeToCombinatorialMax() { this->SetEnergyType(COMBINATORIAL_MAX); }
  void SetEnergyTypeToIntrinsicCovariance() { this->SetEnergyType(INTRINSIC_COVARIANCE); }
  void SetEnergyTypeToIntrinsicMaxWidth() { this->SetEnergyType(INTRINSIC_MAX_WIDTH); }
  ///@}

  ///@{
  /**
   * Weight of the edge length in the cut's edge weight |e| · (LengthWeight + RulingWeight ·
   * (1 − a_e)). LengthWeight and RulingWeight may not both be 0. Default 1; range [0, 1e9].
   */
  virtual void SetLengthWeight(double value);
  vtkGetMacro(LengthWeight, double);
  ///@}

  ///@{
  /**
   * Weight of the misalignment 1 − a_e of an edge with the ruling directions at its two ends
   * (times its length) in the cut's edge weight: larger values make seams follow the rulings.
   * Default 1; range [0, 1e9].
   */
  virtual void SetRulingWeight(double value);
  vtkGetMacro(RulingWeight, double);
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
  vtkDevelopabilitySeamCutFilter();
  ~vtkDevelopabilitySeamCutFilter() override = default;

  int RequestSurfaceData(vtkPolyData* surface, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  // The parameter table of the Core holds these defaults; the constructor sets them from it.
  int CutMode = SEAMS;
  double EnergyThreshold = 1e-3;
  double AngleDefectThreshold = 0.003;
  int EnergyType = COVARIANCE;
  double LengthWeight = 1.0;
  double RulingWeight = 1.0;
  bool MergeCoincidentPoints = true;

private:
  vtkDevelopabilitySeamCutFilter(const vtkDevelopabilitySeamCutFilter&) = delete;
  void operator=(const vtkDevelopabilitySeamCutFilter&) = delete;
};

#endif
