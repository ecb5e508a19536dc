/**
 * @class   vtkDevelopabilityMetricsFilter
 * @brief   The quality metrics of a design as a table (ParaView's spreadsheet view).
 *
 * Input port 0: a design — the output of Developability Flow, Seam Cut or Flatten (any
 * vtkPolyData surface). Input port 1 (optional): the reference surface the design was made from
 * (the input of the flow), for the distances. Output: a vtkTable with one row per metric and the
 * columns Metric (its label, with its unit), Value (as metrics.json has it: flat_fraction as a
 * fraction) and Key (the JSON key of `developability metrics`),
 * in the order of `developability metrics`: the same computation
 * (vtkDevelopabilityDesignMetrics.h) — the angle defects and flat share, Σλ, the smallest angle,
 * the distances to the reference (one-sided, mean over unique points, symmetric Hausdorff), the
 * pieces, seam length, folds inside pieces and pieces under 1 % of the largest, and Flatten's
 * distortion figures where the design carries them.
 *
 * The inputs are never modified. A design without triangles or that is not a manifold mesh once
 * its coincident points are merged is an error naming the problem, with an empty table.
 */
#ifndef vtkDevelopabilityMetricsFilter_h
#define vtkDevelopabilityMetricsFilter_h

#include "DevelopabilityFiltersModule.h" // for export macro
#include "vtkTableAlgorithm.h"

class DEVELOPABILITYFILTERS_EXPORT vtkDevelopabilityMetricsFilter : public vtkTableAlgorithm
{
public:
  static vtkDevelopabilityMetricsFilter* New();
  vtkTypeMacro(vtkDevelopabilityMetricsFilter, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The reference surface (input port 1), optional: the distances are measured against it.
  void SetReferenceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetReferenceData(vtkDataObject* reference) { this->SetInputData(1, reference); }

protected:
  vtkDevelopabilityMetricsFilter();
  ~vtkDevelopabilityMetricsFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkDevelopabilityMetricsFilter(const vtkDevelopabilityMetricsFilter&) = delete;
  void operator=(const vtkDevelopabilityMetricsFilter&) = delete;
};

#endif
