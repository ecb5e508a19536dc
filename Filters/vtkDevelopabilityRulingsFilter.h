/**
 * @class   vtkDevelopabilityRulingsFilter
 * @brief   The rulings of a developable result as 3D polylines.
 *
 * A developable piece is swept by straight lines, its rulings, along which the surface does not
 * bend (Stein, Grinspun and Crane, "Developability of Triangle Meshes", SIGGRAPH 2018, §4.1: the
 * ruling direction is the eigenvector of the smallest eigenvalue of the normal covariance). This
 * filter traces them across the flat regions of Developability Flow's output (or of Seam Cut's or
 * Flatten's, which pass the flow's arrays on): straight segments along the point data
 * RulingDirection, seeded every Spacing (a fraction of the bounding-box diagonal), ended at the
 * boundary (the seams of a cut mesh), at vertices whose DevelopabilityEnergy exceeds
 * EnergyThreshold (the seams of an uncut result), where the corner rulings of a triangle disagree
 * or the direction turns, and half a spacing from another line.
 *
 * Input: vtkPolyData with point data RulingDirection and DevelopabilityEnergy (an error naming the
 * missing array otherwise); polygons are triangulated; coincident points are never merged (the
 * copies along the seams of a cut mesh are its boundary). Output: one polyline per ruling, cell
 * data Length (along the line) and, when the input has cell data PatchId (a cut or flattened
 * mesh), PatchId (the piece of the line); field data NumberOfRulings. The input is never
 * modified.
 */
#ifndef vtkDevelopabilityRulingsFilter_h
#define vtkDevelopabilityRulingsFilter_h

#include "DevelopabilityFiltersModule.h" // for export macro
#include "vtkDevelopabilityAlgorithm.h"

class DEVELOPABILITYFILTERS_EXPORT vtkDevelopabilityRulingsFilter
  : public vtkDevelopabilityAlgorithm
{
public:
  static vtkDevelopabilityRulingsFilter* New();
  vtkTypeMacro(vtkDevelopabilityRulingsFilter, vtkDevelopabilityAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Distance between neighbouring ruling lines, as a fraction of the bounding-box diagonal.
   * Default 0.02; range [1e-4, 1].
   */
  virtual void SetSpacing(double value);
  vtkGetMacro(Spacing, double);
  ///@}

  ///@{
  /**
   * A line ends at vertices whose DevelopabilityEnergy exceeds this (the seams of the flow's
   * result). Default 0.001 (Seam Cut's EnergyThreshold); ≥ 0.
   */
  virtual void SetEnergyThreshold(double value);
  vtkGetMacro(EnergyThreshold, double);
  ///@}

protected:
  vtkDevelopabilityRulingsFilter();
  ~vtkDevelopabilityRulingsFilter() override = default;

  int RequestSurfaceData(vtkPolyData* surface, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  // The parameter table of the Core holds these defaults; the constructor sets them from it.
  double Spacing = 0.02;
  double EnergyThreshold = 1e-3;

private:
  vtkDevelopabilityRulingsFilter(const vtkDevelopabilityRulingsFilter&) = delete;
  void operator=(const vtkDevelopabilityRulingsFilter&) = delete;
};

#endif
