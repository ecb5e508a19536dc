/**
 * @class   vtkDevelopabilityFlowFilter
 * @brief   Evolves a triangle mesh toward a piecewise developable surface.
 *
 * Minimizes a developability energy of Stein, Grinspun and Crane, "Developability of Triangle
 * Meshes" (SIGGRAPH 2018), over the vertex positions, with L-BFGS (or another Optimizer) on
 * coordinates normalized to a unit bounding-box diagonal (mapped back on output); small-angle
 * triangles are flipped or collapsed (Remesh) and SubdivisionLevels runs the coarse-to-fine
 * schedule of §4.2/§5.2. FidelityWeight and FixedPointsArray keep the result close to the design.
 * Every energy is a sum of per-vertex terms E_i (see EnergyType); a vertex has no term of its own
 * when it is a boundary vertex or has fewer than four faces (a triple point, §4.1.4).
 *
 * Input: vtkPolyData. Polygons and strips are triangulated; lines and vertices are ignored with a
 * warning; coincident points are merged when MergeCoincidentPoints is on. The mesh must be
 * manifold, consistently oriented, finite and without zero-area triangles, otherwise the filter
 * reports the problem and its count and fails. The input is never modified.
 *
 * Output: the flowed mesh (same connectivity unless remeshing or subdivision changed it; then
 * input attributes are carried over from the vertex / triangle each output element descends
 * from) with point data DevelopabilityEnergy (per-vertex
 * term; zero at boundary vertices and vertices with fewer than four faces), GaussianCurvature
 * (angle defect 2π − Σθ, zero on the boundary) and RulingDirection (unit eigenvector of the
 * smallest eigenvalue of A_i, sign arbitrary; zero where no term), and field data TotalEnergy,
 * EnergyHistory (initial energy, then one value per accepted iteration) and Iterations.
 * Input point data is passed (through the merge map) except normals; cell data is passed.
 *
 * MaximumIterations = 0 evaluates only: the output geometry is the (triangulated, merged) input;
 * for a clean manifold triangle mesh the output points are the input points in the same order.
 *
 * Progress is reported every iteration; the abort flag (SetAbortExecute) is checked every
 * iteration and the best mesh reached so far is returned with valid arrays.
 *
 * Snapshots as time steps: with SnapshotInterval N > 0 the flow records the mesh every N
 * iterations (time value = the global iteration across the schedule) and the output advertises
 * the time steps 0, N, 2N, ... up to MaximumIterations × (SubdivisionLevels + 1) (and that
 * bound itself), so that ParaView's animation controls scrub through the evolution. A requested
 * time gets the latest recorded snapshot at or before it; times at or after the last iteration get
 * the result. The snapshots carry the same point data (input attributes carried over,
 * DevelopabilityEnergy, GaussianCurvature, RulingDirection) and field data (TotalEnergy,
 * EnergyHistory up to the snapshot, Iterations = the snapshot's iteration) as the result. The
 * flow runs once: as long as neither the filter's parameters nor the input change, updates for
 * other times (and for the same time) are served from the cached result and snapshots
 * (GetNumberOfFlowRuns() counts the runs). With snapshots on, the requested time is not passed
 * upstream (it means iterations, not the input's time).
 *
 * DevelopabilityEnergy is the output's active scalars, so that viewers colour by it by default
 * (on a log scale it shows the seams; GaussianCurvature over its full range is one colour).
 */
#ifndef vtkDevelopabilityFlowFilter_h
#define vtkDevelopabilityFlowFilter_h

#include "DevelopabilityFiltersModule.h" // for export macro
#include "vtkDevelopabilityAlgorithm.h"

#include <memory> // for the flow cache
#include <string> // for FixedPointsArray

class DEVELOPABILITYFILTERS_EXPORT vtkDevelopabilityFlowFilter : public vtkDevelopabilityAlgorithm
{
public:
  static vtkDevelopabilityFlowFilter* New();
  vtkTypeMacro(vtkDevelopabilityFlowFilter, vtkDevelopabilityAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The FixedPointsArray that means none: the "None" entry of ParaView's array chooser.
  static constexpr const char* NoFixedPointsArray = "None";

  ///@{
  /**
   * The energy to minimize (see EnergyTypes and the plugin documentation). The output array
   * DevelopabilityEnergy holds its per-vertex terms and TotalEnergy their sum; RulingDirection is
   * the eigenvector of λ_min(A_i) whatever the energy. Default COVARIANCE (0); range [0, 5].
   * The default was chosen by measurement: after 200 iterations on the bunny, spot and hand
   * meshes it leaves the largest share of vertices with |Ω| < 1e-3 rad of all six energies
   * (bunny: 37.9 % against 18–33 %), at 0.9–1.2 µs per vertex and evaluation (docs/benchmarks.md).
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
   * Number of accepted descent steps. 0 evaluates only (no change to the geometry).
   * Default 200; range [0, 100000].
   */
  virtual void SetMaximumIterations(int value);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /**
   * Stop when the gradient norm falls below this fraction of its initial value.
   * Default 1e-3; range [0, 1].
   */
  virtual void SetGradientTolerance(double value);
  vtkGetMacro(GradientTolerance, double);
  ///@}

  /// Values of Optimizer (the plugin entry values).
  enum Optimizers
  {
    LBFGS = 0,            ///< L-BFGS with the Lewis–Overton weak-Wolfe line search (§4.3)
    GRADIENT_DESCENT = 1, ///< steepest descent with Armijo backtracking
    FIXED_STEP = 2        ///< steepest descent with a fixed step (StepSize)
  };

  ///@{
  /**
   * The descent method. Default LBFGS (0); range [0, 2].
   */
  virtual void SetOptimizer(int value);
  vtkGetMacro(Optimizer, int);
  void SetOptimizerToLBFGS() { this->SetOptimizer(LBFGS); }
  void SetOptimizerToGradientDescent() { this->SetOptimizer(GRADIENT_DESCENT); }
  void SetOptimizerToFixedStep() { this->SetOptimizer(FIXED_STEP); }
  static const char* GetOptimizerName(int optimizer);
  static int GetOptimizerFromName(const char* name);
  ///@}

  ///@{
  /**
   * FixedStep only: how far the fastest-moving vertex coordinate moves per step, as a fraction of
   * the bounding-box diagonal. Default 0.001; range [1e-6, 0.1].
   */
  virtual void SetStepSize(double value);
  vtkGetMacro(StepSize, double);
  ///@}

  ///@{
  /**
   * 0: no subdivision. L > 0: the coarse-to-fine schedule (paper §4.2, §5.2): optimize until
   * the gradient tolerance, stagnation or MaximumIterations, 4-1 subdivide, continue — L times.
   * Default 2 (measured, see docs/benchmarks.md: two levels leave 83–94 % of the interior vertices
   * of the test meshes flat and lower their energy 13–68×; one level 61–82 % and 6.6–43×, the torus
   * below tenfold, in about a fifth of the time); range [0, 4].
   */
  virtual void SetSubdivisionLevels(int value);
  vtkGetMacro(SubdivisionLevels, int);
  ///@}

  ///@{
  /**
   * Flip the longest edge of triangles with two small angles and collapse the short edge of
   * triangles with one (§4.3) whenever a corner falls below SmallAngleThreshold. Boundaries stay
   * boundaries, fixed points stay. Default on.
   */
  vtkSetMacro(Remesh, bool);
  vtkGetMacro(Remesh, bool);
  vtkBooleanMacro(Remesh, bool);
  ///@}

  ///@{
  /**
   * The corner angle, in degrees, below which Remesh repairs a corner: the optimizer stops for a
   * repair when a corner falls below half of it, and each repair (and the one at the end of every
   * level) fixes every corner below it. Default 2 (measured against 0.5: no caps left to fold
   * Flatten's layout, lower energies, fewer restarts); range [0.01, 20].
   */
  virtual void SetSmallAngleThreshold(double value);
  vtkGetMacro(SmallAngleThreshold, double);
  ///@}

  ///@{
  /**
   * Weight of a penalty on the squared distance of each vertex to its start position (in units
   * of the bounding-box diagonal, weighted by the vertex's area relative to the mean, summed over
   * vertices like the energy): trades developability for fidelity. Default 0 (the paper's pure
   * flow); range [0, 1e9]; about 10–100 visibly holds the shape.
   */
  virtual void SetFidelityWeight(double value);
  vtkGetMacro(FidelityWeight, double);
  ///@}

  ///@{
  /**
   * Largest distance a point may move from its start position, as a fraction of the input's
   * bounding-box diagonal (a stiff penalty beyond it; so the result stays within about this
   * distance of the input surface; a point that remeshing removes hands its start position to
   * the point it merged into, so the input's tips and corners too stay within the limit of the
   * result). The pure flow grows SPIKE vertices at horns, fins and fingertips; 0 turns the limit
   * off (the paper's pure flow). Default 0.02; range [0, 1].
   */
  virtual void SetMaximumDisplacement(double value);
  vtkGetMacro(MaximumDisplacement, double);
  ///@}

  ///@{
  /**
   * Name of an input point-data array whose non-zero entries mark points that must not move
   * (e.g. a boundary or a mounting face). Empty (default) or NoFixedPointsArray ("None", the
   * entry of ParaView's array chooser, unless the input has a point array of that name): no
   * fixed points.
   */
  vtkSetStdStringFromCharMacro(FixedPointsArray);
  vtkGetCharFromStdStringMacro(FixedPointsArray);
  ///@}

  ///@{
  /**
   * Merge points with identical coordinates before building connectivity (readers such as OBJ
   * split points at texture seams). Default on.
   */
  vtkSetMacro(MergeCoincidentPoints, bool);
  vtkGetMacro(MergeCoincidentPoints, bool);
  vtkBooleanMacro(MergeCoincidentPoints, bool);
  ///@}

  ///@{
  /**
   * Record the mesh every N accepted iterations (counted across all levels) and expose the
   * snapshots as time steps (see the class documentation). 0 (default) = off: no time steps, no
   * snapshots kept. Default 0; range [0, 100000]. Each snapshot keeps a copy of the mesh.
   */
  virtual void SetSnapshotInterval(int value);
  vtkGetMacro(SnapshotInterval, int);
  ///@}

  /**
   * The number of times the flow has run since construction: updates served from the cache (only
   * the requested time changed) do not count.
   */
  int GetNumberOfFlowRuns() const { return this->NumberOfFlowRuns; }

  ///@{
  /**
   * The snapshots of the last run, in increasing iteration order (the last one is the result):
   * their number (0 when SnapshotInterval was 0) and the iteration of snapshot k (-1 outside
   * [0, GetNumberOfSnapshots() - 1]).
   */
  int GetNumberOfSnapshots() const;
  int GetSnapshotIteration(int k) const;
  ///@}

protected:
  vtkDevelopabilityFlowFilter();
  ~vtkDevelopabilityFlowFilter() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// Serves the requested time from the cache, running the flow first (ExecuteOnWholeSurface():
  /// gather, empty input, RequestSurfaceData(), errors) when the cache does not hold this input
  /// and these parameters on some rank. Collective under MPI.
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Runs the flow on @p surface, the whole surface of which port 0 of @p inputVector holds this
  /// rank's part, and fills the cache (result and snapshots), keyed by that part. Returns 1 on
  /// success.
  int RequestSurfaceData(vtkPolyData* surface, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /// On the ranks that do not compute under MPI: caches an empty result keyed by this rank's part.
  void RequestDataOnOtherRank(
    vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

  // The parameter table of the Core holds these defaults; the constructor sets them from it.
  int EnergyType = COVARIANCE;
  int Optimizer = LBFGS;
  int MaximumIterations = 200;
  double GradientTolerance = 1e-3;
  double StepSize = 1e-3;
  int SubdivisionLevels = 2;
  bool Remesh = true;
  double SmallAngleThreshold = 2.0;
  double FidelityWeight = 0.0;
  double MaximumDisplacement = 0.02;
  std::string FixedPointsArray;
  bool MergeCoincidentPoints = true;
  int SnapshotInterval = 0;

private:
  vtkDevelopabilityFlowFilter(const vtkDevelopabilityFlowFilter&) = delete;
  void operator=(const vtkDevelopabilityFlowFilter&) = delete;

  int NumberOfFlowRuns{ 0 };
  struct FlowCache; // the last run's result and snapshots, and what they were computed from
  std::unique_ptr<FlowCache> Cache;
};

#endif
