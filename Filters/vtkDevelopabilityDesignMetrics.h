/// @file vtkDevelopabilityDesignMetrics.h
/// The quality metrics for one design — a flow result, a cut mesh or a flattened mesh —
/// optionally measured against a reference surface (the mesh the design was made from): what
/// `developability metrics` prints, `developability pipeline` writes to metrics.json and the
/// Developability Metrics filter (vtkDevelopabilityMetricsFilter) puts in its table.
///
/// The angle defects and Σλ are computed with the Core on the design with its coincident points
/// merged (a cut or flattened mesh has a copy of every seam point per side: merged, it is the
/// closed surface again); the distances with vtkCellLocator (point-to-triangle); the pieces and
/// the flattening figures are read from the field data Seam Cut and Flatten write.

#ifndef vtkDevelopabilityDesignMetrics_h
#define vtkDevelopabilityDesignMetrics_h

#include "DevelopabilityFiltersModule.h" // for export macro

#include <optional>
#include <ostream>
#include <string>
#include <vector>

class vtkPolyData;

namespace developability
{

/// The metrics of one design. The optional ones are present only when they apply.
struct DesignMetrics
{
  long long vertices = 0;               ///< points of the design (triangulated), as read
  long long triangles = 0;              ///< its triangles
  long long coincidentPointsMerged = 0; ///< points merged into another one at the same position
  long long interiorVertices = 0;       ///< merged vertices with faces and no boundary edge

  /// |Ω_i| over the interior vertices (0 when there is none), Ω_i = 2π − Σ θ_i^jk.
  double maxAbsAngleDefect = 0.0;
  double meanAbsAngleDefect = 0.0;
  double medianAbsAngleDefect = 0.0;
  double flatFraction = 1.0; ///< share of interior vertices with |Ω_i| < 1e-3 rad (1 when none)

  long long energyVertices = 0;  ///< interior vertices with at least four faces
  double covarianceEnergy = 0.0; ///< Σλ_i over those (paper eq. 3–4)
  double minAngleDeg = 0.0;      ///< smallest corner angle of all triangles, degrees

  /// Distance of the design's points to the reference surface (point to triangle), % of the
  /// reference's bounding-box diagonal (only with a reference): the max over the points as read,
  /// the mean over the unique points (seam copies merged, so each surface point counts once).
  std::optional<double> maxDistancePct;
  std::optional<double> meanDistancePct;
  /// The symmetric Hausdorff distance at the vertices: the larger of the design's points to the
  /// reference surface and the reference's points to the design surface (so features of the
  /// reference the design lost, such as tips, count too), % of the reference's diagonal.
  std::optional<double> maxDistanceSymPct;
  std::optional<double> referenceDiagonal;

  /// Pieces: the field data NumberOfPieces of a design with cell data PatchId.
  std::optional<long long> pieces;
  /// Seams: edges of the merged design whose two sides are boundary edges of the design as read
  /// (cut edges), and their total length. Present when the design has pieces or seam edges.
  std::optional<long long> seamEdges;
  std::optional<double> seamLength;
  /// Folds inside pieces: uncut edges of the design as read whose two triangles face nearly
  /// opposite ways (unit normals with N·N < −0.9, a fold of more than about 154°), which cannot
  /// be cut from one sheet. Present with pieces (PatchId).
  std::optional<long long> foldsInsidePieces;
  /// Pieces with less than 1 % of the largest piece's area (3D). Present with pieces.
  std::optional<long long> tinyPieces;

  /// Flatten's field data, each when the design carries it.
  std::optional<double> meanAbsLogConformalFactor;
  std::optional<double> maxAbsLogConformalFactor;
  std::optional<double> maxQuasiConformalDistortion;
  std::optional<long long> flippedTriangles;
  std::optional<long long> overlappingPieces;
};

/// Computes the metrics of @p design (polygons are triangulated, lines and vertices ignored)
/// against @p reference (nullptr: no distances). Neither input is modified.
/// Throws std::runtime_error when the design has no triangles or, its coincident points merged, is
/// not a valid manifold triangle mesh (the message names the problems and their counts).
DEVELOPABILITYFILTERS_EXPORT DesignMetrics computeDesignMetrics(
  vtkPolyData* design, vtkPolyData* reference);

/// One reported metric: its JSON key (the names of metrics.json and build/bench.json), a label for
/// the table and its value.
struct MetricEntry
{
  std::string key;
  std::string label;
  double value = 0.0;
  bool isCount = false;      ///< written as an integer
  double displayScale = 1.0; ///< the table shows displayScale × value (the JSON the value itself)
  std::string displayUnit;   ///< appended to the value in the table (" rad", " %", "°")
};

/// The present metrics of @p metrics in a fixed order (that of the table and the JSON).
DEVELOPABILITYFILTERS_EXPORT std::vector<MetricEntry> listDesignMetrics(
  const DesignMetrics& metrics);

/// Prints @p entries as a table: label, value, JSON key; @p title is the first line.
DEVELOPABILITYFILTERS_EXPORT void printMetricsTable(
  const std::string& title, const std::vector<MetricEntry>& entries, std::ostream& out);

/// @p value as a JSON number: an integer for counts, 17 significant digits otherwise (the value
/// survives the round trip); null when not finite.
DEVELOPABILITYFILTERS_EXPORT std::string jsonNumber(double value, bool isCount = false);
/// @p text as a JSON string literal (quotes, backslashes and control characters escaped).
DEVELOPABILITYFILTERS_EXPORT std::string jsonString(const std::string& text);
/// The members `"key": value` of @p entries, one per line, each prefixed with @p indent and
/// followed by a comma except the last unless @p moreFollow (the caller writes the braces).
DEVELOPABILITYFILTERS_EXPORT void writeJsonMembers(const std::vector<MetricEntry>& entries,
  const std::string& indent, std::ostream& out, bool moreFollow = false);

} // namespace developability

#endif
