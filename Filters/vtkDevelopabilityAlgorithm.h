/**
 * @class   vtkDevelopabilityAlgorithm
 * @brief   Abstract base of the Developability filters: the pipeline plumbing they share.
 *
 * Every Developability filter (Flow, Subdivide, Seam Cut, Flatten) maps a vtkPolyData surface to
 * one or more vtkPolyData outputs through the VTK-free Core. This class owns what they all do
 * around that work, so that a filter implements only RequestSurfaceData():
 *
 * - RequestData() gets the input and every output port's vtkPolyData ("Missing input or output
 *   vtkPolyData." otherwise) and calls ExecuteOnWholeSurface();
 * - ExecuteOnWholeSurface(), under MPI, gathers the pieces onto the first rank
 *   (vtkDevelopabilityDistributedInput.h; the other ranks call RequestDataOnOtherRank() and keep
 *   empty outputs) unless the filter is local (GathersWholeSurface off); an empty input (no points
 *   or no cells) gives empty outputs without error; otherwise it calls RequestSurfaceData() inside
 *   one try block that reports Core's typed errors with vtkErrorMacro:
 *   developability::InvalidInputError as "<InvalidMeshMessage>: <what>.", TopologyError likewise
 *   (or as a failure when TopologyErrorsAreInternal), SolverError and any other std::exception as
 *   "<FilterLabel> failed: <what>". After an error every output is empty and 0 is returned.
 * - Core-typed helpers (extraction to a Core mesh with the warning about ignored vertex and line
 *   cells, validation with the "<InvalidMeshMessage>: <problems>." error, a Core progress
 *   callback bridged to UpdateProgress() / GetAbortExecute()) live in the private
 *   vtkDevelopabilityAlgorithmInternals.h, so that this header (wrapped for Python and ParaView's
 *   client-server layer) includes VTK headers only.
 *
 * A filter whose execution has more structure (Developability Flow: time steps and a cache) may
 * override RequestData() and call ExecuteOnWholeSurface() itself.
 *
 * The abort flag is read with GetAbortExecute() (VTK 9.1 has no CheckAbort()).
 */
#ifndef vtkDevelopabilityAlgorithm_h
#define vtkDevelopabilityAlgorithm_h

#include "DevelopabilityFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class vtkDevelopabilityAlgorithmInternals;

class DEVELOPABILITYFILTERS_EXPORT vtkDevelopabilityAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkDevelopabilityAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of the EnergyType property of Developability Flow and Seam Cut (the plugin entry
  /// values; developability::EnergyType of the Core).
  enum EnergyTypes
  {
    COVARIANCE = 0,           ///< E^λ: λ_min of A_i = Σ θ N Nᵀ (eq. 3–4)
    COVARIANCE_MAX = 1,       ///< λ^max = min_|u|=1 max_f ⟨u, N_f⟩² (eq. 6, App. B.4)
    COMBINATORIAL = 2,        ///< E^P: min over two contiguous arcs of π(P) (eq. 1–2)
    COMBINATORIAL_MAX = 3,    ///< min over the same arcs of π^max(P) (eq. 5)
    INTRINSIC_COVARIANCE = 4, ///< λ_min of Ã_i = Σ θ Ñ Ñᵀ, Ñ log-mapped normals (App. B.5)
    INTRINSIC_MAX_WIDTH = 5   ///< squared minimum width of the hull of {Ñ} (App. B.5.1)
  };

  /**
   * The enumeration text of an EnergyType value ("Covariance", ...), as in the plugin XML and the
   * CLI; "Unknown" outside the enumeration.
   */
  static const char* GetEnergyTypeName(int energyType);
  /**
   * The EnergyType value of an enumeration text available in this version, or -1.
   */
  static int GetEnergyTypeFromName(const char* name);

  /**
   * Sets AbortExecute on every Developability filter of this process that is computing now
   * (ParaView's abort button in the builtin session); each returns the best result reached so far
   * and clears the flag when it ends. Returns how many were computing.
   */
  static int AbortExecutingFilters();

protected:
  vtkDevelopabilityAlgorithm();
  ~vtkDevelopabilityAlgorithm() override;

  /**
   * Checks the input and the outputs of every port, then ExecuteOnWholeSurface().
   */
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * The filter's own work on @p surface: the whole surface (this rank's input when serial or when
   * GathersWholeSurface is off), with at least one point and one cell; the outputs of
   * @p outputVector are empty on entry. @p inputVector is RequestData()'s (its port 0 holds this
   * rank's own input). May throw Core's typed errors (see the class documentation). Returns 1 on
   * success, 0 after reporting an error with vtkErrorMacro (the outputs are then emptied).
   */
  virtual int RequestSurfaceData(vtkPolyData* surface, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) = 0;

  /**
   * Called instead of RequestSurfaceData() on the ranks that do not compute under MPI (their
   * outputs stay empty). Does nothing by default.
   */
  virtual void RequestDataOnOtherRank(
    vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  /**
   * Whether port 0 of @p inputVector and every output port of @p outputVector hold a
   * vtkPolyData; reports "Missing input or output vtkPolyData." otherwise.
   */
  bool CheckInputAndOutputs(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  /**
   * Gather, empty-input check and RequestSurfaceData() inside the error mapping (see the class
   * documentation). Returns 1 on success (an empty input included), 0 after an error, with every
   * output emptied. Collective under MPI when GathersWholeSurface is on.
   */
  int ExecuteOnWholeSurface(vtkInformationVector** inputVector, vtkInformationVector* outputVector);

  /**
   * Reports @p fraction with UpdateProgress() and returns whether the abort flag is set
   * (GetAbortExecute()).
   */
  bool UpdateProgressAndCheckAbort(double fraction);

  /// Empties the vtkPolyData of every output port.
  void InitializeOutputs(vtkInformationVector* outputVector);

  ///@{
  /**
   * How the filter names itself in the shared messages (set by the subclass's constructor):
   * FilterLabel in "<FilterLabel> failed: <what>" (e.g. "Developability Seam Cut"),
   * InvalidMeshMessage in "<InvalidMeshMessage>: <problem>." (e.g. "Cannot cut this mesh") and
   * SurfacesOnlyMessage in "Ignoring N vertex cells and M line cells: <SurfacesOnlyMessage>."
   * (e.g. "only surfaces are cut").
   */
  const char* FilterLabel = "Developability";
  const char* InvalidMeshMessage = "Cannot process this mesh";
  const char* SurfacesOnlyMessage = "only surfaces are processed";
  ///@}

  /**
   * On (default): under MPI the pieces are gathered onto the first rank, which computes on the
   * whole surface. Off: each rank computes on its own piece (a local operation such as
   * subdivision).
   */
  bool GathersWholeSurface = true;

  /**
   * With GathersWholeSurface, whether the points a partition copies (a point of a piece at the
   * position of a point of an earlier piece) are merged when the pieces are gathered, whatever
   * MergeCoincidentPoints says (on for the flow, the seam cut; off (default) for filters that
   * keep coincident points apart on purpose, such as Flatten: they warn instead).
   */
  bool MergesPartitionCopies = false;

  /**
   * Off (default): a developability::TopologyError describes the input ("<InvalidMeshMessage>:
   * <what>."). On, for filters that validate the topology before calling Core: it is an internal
   * failure ("<FilterLabel> failed: <what>").
   */
  bool TopologyErrorsAreInternal = false;

private:
  /// Registers a filter as computing for its lifetime (AbortExecutingFilters()).
  class ExecutingFilter
  {
  public:
    explicit ExecutingFilter(vtkDevelopabilityAlgorithm* filter);
    ~ExecutingFilter();
    ExecutingFilter(const ExecutingFilter&) = delete;
    void operator=(const ExecutingFilter&) = delete;

  private:
    vtkDevelopabilityAlgorithm* Filter;
  };

  vtkDevelopabilityAlgorithm(const vtkDevelopabilityAlgorithm&) = delete;
  void operator=(const vtkDevelopabilityAlgorithm&) = delete;

  friend class vtkDevelopabilityAlgorithmInternals; // the Core-typed helpers read the messages
};

#endif
