#include "vtkDevelopabilityDesignMetrics.h"

#include "vtkDevelopabilityMeshConversion.h"

#include "vtkDevelopabilityArrayNames.h"

#include "developability/energy/Energy.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/MeshGeometry.h"
#include "developability/mesh/SurfaceDistance.h"
#include "developability/mesh/TriangleMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <unordered_map>

namespace developability
{
namespace
{

/// The polygons and strips of @p surface as triangles (points and their order kept; vertex and
/// line cells dropped).
vtkSmartPointer<vtkPolyData> triangulate(vtkPolyData* surface)
{
  return vtkDevelopabilityMeshConversion::triangulatePolygons(surface);
}

/// The triangles of @p triangulated as a TriangleMesh (double-precision points, all of them).
TriangleMesh toTriangleMesh(vtkPolyData* triangulated)
{
  TriangleMesh mesh;
  const vtkIdType nPoints = triangulated->GetNumberOfPoints();
  mesh.vertices.resize(nPoints, 3);
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    double x[3];
    triangulated->GetPoint(p, x);
    mesh.vertices.row(p) << x[0], x[1], x[2];
  }
  std::vector<std::array<Index, 3>> faces;
  vtkCellArray* polys = triangulated->GetPolys();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    if (count == 3)
    {
      faces.push_back(
        { static_cast<Index>(ids[0]), static_cast<Index>(ids[1]), static_cast<Index>(ids[2]) });
    }
  }
  mesh.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f)
  {
    mesh.faces.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  }
  return mesh;
}

/// The first value of the field-data array @p name of @p data, if there is one.
std::optional<double> fieldNumber(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  if (!array || array->GetNumberOfTuples() < 1)
  {
    return std::nullopt;
  }
  return array->GetComponent(0, 0);
}

std::optional<long long> fieldCount(vtkPolyData* data, const char* name)
{
  const std::optional<double> value = fieldNumber(data, name);
  if (!value)
  {
    return std::nullopt;
  }
  return std::llround(*value);
}

/// Key of the directed edge (a, b) among @p n vertices.
long long edgeKey(Index a, Index b, Index n)
{
  return static_cast<long long>(a) * n + b;
}

/// The directed edges of @p faces as sorted keys (a sorted array: a hash set of millions of
/// edges spent most of the metrics' time in allocation).
std::vector<long long> directedEdges(const Eigen::MatrixX3i& faces, Index n)
{
  std::vector<long long> edges;
  edges.reserve(static_cast<size_t>(3 * faces.rows()));
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      edges.push_back(edgeKey(faces(f, c), faces(f, (c + 1) % 3), n));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

bool containsEdge(const std::vector<long long>& edges, long long key)
{
  return std::binary_search(edges.begin(), edges.end(), key);
}

/// Number of display columns of the UTF-8 text @p text (one per code point).
size_t displayWidth(const std::string& text)
{
  return static_cast<size_t>(std::count_if(text.begin(), text.end(),
    [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

} // namespace

DesignMetrics computeDesignMetrics(vtkPolyData* design, vtkPolyData* reference)
{
  DesignMetrics metrics;
  const vtkSmartPointer<vtkPolyData> triangulated = triangulate(design);
  const TriangleMesh asRead = toTriangleMesh(triangulated);
  metrics.vertices = asRead.numberOfVertices();
  metrics.triangles = asRead.numberOfFaces();
  if (asRead.empty())
  {
    throw std::runtime_error("the design has no triangles");
  }

  // Merge the seam copies: the angle defects and Σλ are those of the closed-up surface.
  const VertexMergeResult merged = mergeCoincidentVertices(asRead);
  metrics.coincidentPointsMerged = merged.mergedVertices;
  const MeshValidationReport report = validateTriangleMesh(merged.mesh);
  if (!report.isValid())
  {
    throw std::runtime_error(
      "the design, its coincident points merged, is not a valid surface: " + report.describe());
  }
  const Eigen::MatrixX3d& V = merged.mesh.vertices;
  const Eigen::MatrixX3i& F = merged.mesh.faces;
  const Index nV = merged.mesh.numberOfVertices();
  const HalfedgeMesh connectivity(F, nV);
  const VertexStars stars = buildVertexStars(connectivity);
  const FaceGeometry geometry = computeFaceGeometry(V, F);
  // Ω_i and the covariance energy's λ_i (paper eq. 3–4) in one evaluation.
  const std::unique_ptr<DevelopabilityEnergy> covariance =
    createEnergy(EnergyType::Covariance, F, stars);
  const DevelopabilityEvaluation evaluation = evaluateDevelopability(V, F, stars, *covariance);

  // Ω_i = 2π − Σ θ_i^jk at the interior vertices: max, mean, median of |Ω_i|, share below 1e-3.
  const Eigen::VectorXd& omega = evaluation.gaussianCurvature;
  std::vector<double> absOmega;
  for (Index v = 0; v < nV; ++v)
  {
    if (stars.faceDegree(v) > 0 && !stars.isBoundary(v))
    {
      absOmega.push_back(std::abs(omega[v]));
    }
    metrics.energyVertices += hasEnergyTerm(stars, v) ? 1 : 0;
  }
  metrics.interiorVertices = static_cast<long long>(absOmega.size());
  if (!absOmega.empty())
  {
    double sum = 0.0;
    long long flat = 0;
    for (double value : absOmega)
    {
      sum += value;
      flat += value < 1e-3 ? 1 : 0;
    }
    metrics.meanAbsAngleDefect = sum / static_cast<double>(absOmega.size());
    metrics.flatFraction = static_cast<double>(flat) / static_cast<double>(absOmega.size());
    std::sort(absOmega.begin(), absOmega.end());
    metrics.maxAbsAngleDefect = absOmega.back();
    const size_t half = absOmega.size() / 2;
    metrics.medianAbsAngleDefect =
      absOmega.size() % 2 == 1 ? absOmega[half] : 0.5 * (absOmega[half - 1] + absOmega[half]);
  }

  // Σλ_i over the vertices with a term (interior, at least four faces), paper eq. 3–4.
  metrics.covarianceEnergy = evaluation.totalEnergy;
  metrics.minAngleDeg = geometry.angles.minCoeff() * 180.0 / M_PI;

  // Distance of every point of the design to the reference surface (point to triangle).
  if (reference)
  {
    const vtkSmartPointer<vtkPolyData> surface = triangulate(reference);
    if (surface->GetNumberOfPolys() == 0)
    {
      throw std::runtime_error("the reference has no triangles");
    }
    // Validated like every input: NaN/Inf points or triangles beyond double precision would make
    // every distance meaningless.
    const TriangleMesh referenceMesh = toTriangleMesh(surface);
    const MeshValidationReport referenceReport =
      validateTriangleMesh(mergeCoincidentVertices(referenceMesh).mesh);
    if (!referenceReport.isValid())
    {
      throw std::runtime_error("the reference, its coincident points merged, is not a valid "
                               "surface: " +
        referenceReport.describe());
    }
    double bounds[6];
    surface->GetBounds(bounds);
    const double diagonal =
      std::hypot(bounds[1] - bounds[0], std::hypot(bounds[3] - bounds[2], bounds[5] - bounds[4]));
    if (!std::isfinite(diagonal))
    {
      throw std::runtime_error("the reference's bounding-box diagonal is beyond double precision "
                               "(rescale it)");
    }
    if (!(diagonal > 0.0))
    {
      throw std::runtime_error("the reference has a zero bounding-box diagonal");
    }
    // Design -> reference: every point as read for the max, the unique points for the mean
    // (exact point-to-triangle distances through a bounding-volume hierarchy, in parallel).
    const SurfaceDistanceQuery toReference(referenceMesh.vertices, referenceMesh.faces);
    const Eigen::VectorXd pointDistance = toReference.distances(asRead.vertices);
    const double maxDistance = pointDistance.size() > 0 ? pointDistance.maxCoeff() : 0.0;
    double sumDistance = 0.0;
    for (Index u = 0; u < nV; ++u)
    {
      sumDistance += pointDistance[merged.outputToInput[u]];
    }
    // Reference -> design: the reference's points to the design's triangles.
    const SurfaceDistanceQuery toDesign(asRead.vertices, asRead.faces);
    const Eigen::VectorXd backDistance = toDesign.distances(referenceMesh.vertices);
    const double maxBack = backDistance.size() > 0 ? backDistance.maxCoeff() : 0.0;
    metrics.referenceDiagonal = diagonal;
    metrics.maxDistancePct = 100.0 * maxDistance / diagonal;
    metrics.meanDistancePct = 100.0 * sumDistance / static_cast<double>(nV) / diagonal;
    metrics.maxDistanceSymPct = 100.0 * std::max(maxDistance, maxBack) / diagonal;
  }

  // Pieces (Seam Cut / Flatten) and the seams: a boundary edge of the design as read whose
  // reverse exists once the coincident points are merged is one side of a cut edge.
  if (design->GetCellData()->GetArray(vtkDevelopabilityArrayNames::PatchId))
  {
    metrics.pieces = fieldCount(design, vtkDevelopabilityArrayNames::NumberOfPieces);
  }
  const Index nRead = asRead.numberOfVertices();
  const std::vector<long long> readEdges = directedEdges(asRead.faces, nRead);
  const std::vector<long long> mergedEdges = directedEdges(F, nV);
  long long seamSides = 0;
  double seamSideLength = 0.0;
  for (Eigen::Index f = 0; f < asRead.faces.rows(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Index a = asRead.faces(f, c);
      const Index b = asRead.faces(f, (c + 1) % 3);
      if (!containsEdge(readEdges, edgeKey(b, a, nRead)) &&
        containsEdge(mergedEdges, edgeKey(merged.inputToOutput[b], merged.inputToOutput[a], nV)))
      {
        ++seamSides;
        seamSideLength += (asRead.vertices.row(a) - asRead.vertices.row(b)).norm();
      }
    }
  }
  if (metrics.pieces || seamSides > 0)
  {
    metrics.seamEdges = seamSides / 2;
    metrics.seamLength = 0.5 * seamSideLength;
  }

  // Folds inside pieces and tiny pieces (with pieces): over the design as read, whose uncut
  // edges are exactly the edges two of its triangles share.
  vtkDataArray* patchIds =
    triangulated->GetCellData()->GetArray(vtkDevelopabilityArrayNames::PatchId);
  if (metrics.pieces && patchIds && patchIds->GetNumberOfTuples() == asRead.numberOfFaces())
  {
    const FaceGeometry readGeometry = computeFaceGeometry(asRead.vertices, asRead.faces);
    try
    {
      const HalfedgeMesh readConnectivity(asRead.faces, nRead);
      long long folds = 0;
      for (Index e = 0; e < readConnectivity.numberOfEdges(); ++e)
      {
        if (readConnectivity.isBoundaryEdge(e))
        {
          continue;
        }
        const Index f = readConnectivity.face(2 * e), g = readConnectivity.face(2 * e + 1);
        if (readGeometry.areas[f] > 0.0 && readGeometry.areas[g] > 0.0 &&
          readGeometry.normals.row(f).dot(readGeometry.normals.row(g)) <
            foldNormalCosine)
        {
          ++folds;
        }
      }
      metrics.foldsInsidePieces = folds;
    }
    catch (const std::exception&)
    {
      // Not a manifold as read (only the merged surface is checked): no fold count.
    }
    std::unordered_map<long long, double> pieceArea;
    for (Index f = 0; f < asRead.numberOfFaces(); ++f)
    {
      pieceArea[std::llround(patchIds->GetComponent(f, 0))] += readGeometry.areas[f];
    }
    double largest = 0.0;
    for (const auto& entry : pieceArea)
    {
      largest = std::max(largest, entry.second);
    }
    long long tiny = 0;
    for (const auto& entry : pieceArea)
    {
      tiny += entry.second < 0.01 * largest ? 1 : 0;
    }
    metrics.tinyPieces = tiny;
  }

  // Flatten's figures, as it wrote them.
  metrics.meanAbsLogConformalFactor =
    fieldNumber(design, vtkDevelopabilityArrayNames::MeanAbsLogConformalFactor);
  metrics.maxAbsLogConformalFactor =
    fieldNumber(design, vtkDevelopabilityArrayNames::MaxAbsLogConformalFactor);
  metrics.maxQuasiConformalDistortion =
    fieldNumber(design, vtkDevelopabilityArrayNames::MaxQuasiConformalDistortion);
  metrics.flippedTriangles = fieldCount(design, vtkDevelopabilityArrayNames::FlippedTriangles);
  metrics.overlappingPieces = fieldCount(design, vtkDevelopabilityArrayNames::OverlappingPieces);
  return metrics;
}

std::vector<MetricEntry> listDesignMetrics(const DesignMetrics& m)
{
  std::vector<MetricEntry> entries;
  auto add = [&entries](const char* key, const char* label, double value, bool isCount,
               double displayScale = 1.0, const char* displayUnit = "") {
    entries.push_back({ key, label, value, isCount, displayScale, displayUnit });
  };
  auto addCount = [&add](const char* key, const char* label, const std::optional<long long>& value)
  {
    if (value)
    {
      add(key, label, static_cast<double>(*value), true);
    }
  };
  auto addNumber = [&add](const char* key, const char* label, const std::optional<double>& value,
                     const char* unit = "")
  {
    if (value)
    {
      add(key, label, *value, false, 1.0, unit);
    }
  };
  add("vertices", "vertices (points as read)", static_cast<double>(m.vertices), true);
  add("triangles", "triangles", static_cast<double>(m.triangles), true);
  add("coincident_points_merged", "coincident points merged",
    static_cast<double>(m.coincidentPointsMerged), true);
  add("interior_vertices", "interior vertices", static_cast<double>(m.interiorVertices), true);
  add("max_abs_angle_defect", "max |Ω| (interior angle defect)", m.maxAbsAngleDefect, false, 1.0,
    " rad");
  add("mean_abs_angle_defect", "mean |Ω|", m.meanAbsAngleDefect, false, 1.0, " rad");
  add("median_abs_angle_defect", "median |Ω|", m.medianAbsAngleDefect, false, 1.0, " rad");
  add("flat_fraction", "flat share (|Ω| < 1e-3 rad)", m.flatFraction, false, 100.0, " %");
  add("energy_vertices", "vertices with a λ term (≥ 4 faces)",
    static_cast<double>(m.energyVertices), true);
  add("covariance_energy", "Σλ (covariance energy)", m.covarianceEnergy, false);
  add("min_angle_deg", "smallest triangle angle", m.minAngleDeg, false, 1.0, "°");
  addNumber(
    "max_distance_pct", "max distance to REFERENCE (of its diagonal)", m.maxDistancePct, " %");
  addNumber("mean_distance_pct", "mean distance to REFERENCE", m.meanDistancePct, " %");
  addNumber("max_distance_sym_pct", "symmetric distance to REFERENCE (Hausdorff)",
    m.maxDistanceSymPct, " %");
  addNumber("reference_diagonal", "REFERENCE bounding-box diagonal", m.referenceDiagonal);
  addCount("pieces", "pieces", m.pieces);
  addCount("seam_edges", "seam edges (cut edges)", m.seamEdges);
  addNumber("seam_length", "seam length", m.seamLength);
  addCount("folds_inside_pieces", "folds inside pieces (N·N < −0.9)", m.foldsInsidePieces);
  addCount("tiny_pieces", "pieces under 1 % of the largest", m.tinyPieces);
  addNumber("mean_abs_log_conformal_factor", "mean |log σ| (flattening scale)",
    m.meanAbsLogConformalFactor);
  addNumber("max_abs_log_conformal_factor", "max |log σ|", m.maxAbsLogConformalFactor);
  addNumber("max_quasi_conformal_distortion", "max quasi-conformal distortion",
    m.maxQuasiConformalDistortion);
  addCount("flipped_triangles", "flipped triangles", m.flippedTriangles);
  addCount("overlapping_pieces", "overlapping pieces", m.overlappingPieces);
  return entries;
}

void printMetricsTable(
  const std::string& title, const std::vector<MetricEntry>& entries, std::ostream& out)
{
  const size_t labelWidth = 44;
  out << title << "\n";
  for (const MetricEntry& entry : entries)
  {
    char value[64];
    if (entry.isCount)
    {
      std::snprintf(value, sizeof(value), "%lld", std::llround(entry.value));
    }
    else
    {
      std::snprintf(value, sizeof(value), "%.6g", entry.value * entry.displayScale);
    }
    const std::string shown = value + entry.displayUnit;
    const size_t labelColumns = displayWidth(entry.label);
    const size_t valueColumns = displayWidth(shown);
    out << "  " << entry.label
        << std::string(labelWidth > labelColumns ? labelWidth - labelColumns : 1, ' ')
        << std::string(valueColumns < 16 ? 16 - valueColumns : 0, ' ') << shown << "  " << entry.key
        << "\n";
  }
  out.flush();
}

std::string jsonNumber(double value, bool isCount)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  char text[64];
  if (isCount)
  {
    std::snprintf(text, sizeof(text), "%lld", std::llround(value));
  }
  else
  {
    std::snprintf(text, sizeof(text), "%.17g", value);
  }
  return text;
}

std::string jsonString(const std::string& text)
{
  std::string quoted = "\"";
  for (const char c : text)
  {
    if (c == '"' || c == '\\')
    {
      quoted += '\\';
      quoted += c;
    }
    else if (static_cast<unsigned char>(c) < 0x20)
    {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned char>(c));
      quoted += escaped;
    }
    else
    {
      quoted += c;
    }
  }
  return quoted + "\"";
}

void writeJsonMembers(const std::vector<MetricEntry>& entries, const std::string& indent,
  std::ostream& out, bool moreFollow)
{
  for (size_t k = 0; k < entries.size(); ++k)
  {
    out << indent << jsonString(entries[k].key) << ": "
        << jsonNumber(entries[k].value, entries[k].isCount)
        << (k + 1 < entries.size() || moreFollow ? "," : "") << "\n";
  }
}

} // namespace developability
