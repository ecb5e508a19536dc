/// @file FuzzMesh.cpp
/// libFuzzer target over the Core's mesh entry points: a mesh from raw arrays (the byte layout of
/// FuzzMeshEncoding.h), optionally merged like the readers' callers do, validated, then one run of
/// the flow (evaluate only, or up to three iterations with remeshing and a subdivision level) and
/// optionally Seam Cut and Flatten on the result. Inputs are capped at 63 vertices and 127 faces,
/// so each run is cheap.
///
/// Beyond "no crash, no sanitizer report", it checks the documented contracts: validation and
/// requireValidTriangleMesh() agree, an invalid mesh with faces is refused by the flow with a typed
/// error, a valid one gives finite energies and positions, evaluate-only returns the input points,
/// and only the documented error types (InvalidInputError, TopologyError, SolverError) are thrown.
/// Anything else escapes and libFuzzer reports it.

#include "FuzzMeshEncoding.h"

#include "developability/flow/DevelopabilityFlow.h"
#include "developability/Errors.h"
#include "developability/flatten/Flatten.h"
#include "developability/cut/SeamCut.h"
#include "developability/mesh/TriangleMesh.h"

#include <omp.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>

using namespace developability;

namespace
{

/// Reports a broken contract and aborts (libFuzzer saves the input as a crash).
[[noreturn]] void contractViolated(const char* what)
{
  std::fprintf(stderr, "developability fuzz: contract violated: %s\n", what);
  std::abort();
}

void require(bool condition, const char* what)
{
  if (!condition)
  {
    contractViolated(what);
  }
}

/// A refusal by the flow is right only for an invalid mesh; otherwise the message is printed.
void requireRefusal(const MeshValidationReport& report, const std::exception& error)
{
  if (report.isValid())
  {
    std::fprintf(stderr, "developability fuzz: the flow refused a valid mesh: %s\n", error.what());
    contractViolated("the flow refuses only invalid meshes");
  }
}

/// Seam Cut, then Flatten on the cut, of a flowed (valid) mesh.
void cutAndFlatten(const DevelopabilityFlowResult& flow)
{
  SeamCutResult cut;
  try
  {
    cut = cutAlongSeams(flow.mesh, flow.vertexEnergy, flow.rulingDirection);
  }
  catch (const InvalidInputError&)
  {
    return;
  }
  catch (const TopologyError&)
  {
    return;
  }
  require(static_cast<Index>(cut.originalVertex.size()) == cut.mesh.numberOfVertices(),
    "Seam Cut: originalVertex has one entry per vertex");
  require(cut.mesh.numberOfFaces() == flow.mesh.numberOfFaces(), "Seam Cut keeps every face");
  FlattenResult flat;
  try
  {
    flat = flattenPieces(cut.mesh, FlattenOptions(), cut.originalVertex);
  }
  catch (const InvalidInputError&)
  {
    return;
  }
  catch (const TopologyError&)
  {
    return;
  }
  catch (const SolverError&)
  {
    return;
  }
  require(
    flat.layout.rows() == flat.mesh.numberOfVertices(), "Flatten: one layout point per vertex");
  require(flat.mesh.numberOfFaces() == cut.mesh.numberOfFaces(), "Flatten keeps every face");
  require(flat.layout.allFinite(), "Flatten: finite layout (a solver failure is reported)");
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // One thread: a crash must reproduce from its input alone.
  omp_set_num_threads(1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const fuzz::FuzzCase fuzzCase = fuzz::decodeFuzzMesh(data, size);
  TriangleMesh mesh = fuzzCase.mesh;
  if (fuzzCase.mergeCoincident)
  {
    try
    {
      mesh = mergeCoincidentVertices(mesh).mesh;
    }
    catch (const InvalidInputError&)
    {
      // Out-of-range indices: validation below reports them.
    }
  }

  // Validation: the report, its description and requireValidTriangleMesh() agree.
  const MeshValidationReport report = validateTriangleMesh(mesh);
  require(report.isValid() == report.describe().empty(), "describe() is empty exactly when valid");
  bool refused = false;
  try
  {
    requireValidTriangleMesh(mesh);
  }
  catch (const InvalidInputError&)
  {
    refused = true;
  }
  catch (const TopologyError&)
  {
    refused = true;
  }
  require(refused != report.isValid(), "requireValidTriangleMesh() throws exactly when invalid");

  // One flow run: refused with a typed error when invalid, finite results when valid.
  DevelopabilityFlowOptions options;
  options.energyType = fuzzCase.energyType;
  options.maximumIterations = fuzzCase.iterations;
  options.subdivisionLevels = fuzzCase.subdivisionLevels;
  options.remesh = fuzzCase.remesh;
  DevelopabilityFlowResult flow;
  try
  {
    flow = runDevelopabilityFlow(mesh, options);
  }
  catch (const InvalidInputError& error)
  {
    requireRefusal(report, error);
    return 0;
  }
  catch (const TopologyError& error)
  {
    requireRefusal(report, error);
    return 0;
  }
  if (mesh.empty())
  {
    // Documented: a mesh without faces gives an empty result (whatever its vertices).
    require(flow.mesh.vertices.rows() == mesh.vertices.rows() && flow.mesh.empty(),
      "no faces: the result is the input");
    return 0;
  }
  require(report.isValid(), "the flow refuses invalid meshes");
  const Index nV = flow.mesh.numberOfVertices();
  require(flow.vertexEnergy.size() == nV && flow.gaussianCurvature.size() == nV &&
      flow.rulingDirection.rows() == nV,
    "per-vertex outputs have one entry per output vertex");
  require(std::isfinite(flow.totalEnergy) && flow.vertexEnergy.allFinite() &&
      flow.gaussianCurvature.allFinite() && flow.rulingDirection.allFinite(),
    "finite energies, curvatures and rulings");
  require(flow.mesh.vertices.allFinite(), "finite output positions");
  if (fuzzCase.iterations == 0)
  {
    require(flow.mesh.vertices == mesh.vertices && flow.mesh.faces == mesh.faces,
      "evaluate only returns the input mesh");
  }
  if (fuzzCase.cutAndFlatten)
  {
    cutAndFlatten(flow);
  }
  return 0;
}
