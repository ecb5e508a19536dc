/**
 * @file vtkDevelopabilityArrayNames.h
 * The fixed public names of the arrays the Developability filters produce (fixed: other tools depend on them). Every filter,
 * the CLI and the tests use these constants; other tools depend on the strings.
 */
#ifndef vtkDevelopabilityArrayNames_h
#define vtkDevelopabilityArrayNames_h

namespace vtkDevelopabilityArrayNames
{
// Point data of the flow output.
constexpr const char* DevelopabilityEnergy = "DevelopabilityEnergy";
constexpr const char* GaussianCurvature = "GaussianCurvature";
constexpr const char* RulingDirection = "RulingDirection";
// Field data of the flow output.
constexpr const char* TotalEnergy = "TotalEnergy";
constexpr const char* EnergyHistory = "EnergyHistory";
constexpr const char* Iterations = "Iterations";
/// Energy evaluations over all levels (the result only, not the snapshots).
constexpr const char* Evaluations = "Evaluations";
// Seam Cut output: point data (both ports), cell data (port 0; Length on port 1), field data.
constexpr const char* vtkOriginalPointIds = "vtkOriginalPointIds";
constexpr const char* PatchId = "PatchId";
constexpr const char* Length = "Length";
constexpr const char* NumberOfPieces = "NumberOfPieces";
constexpr const char* SeamLength = "SeamLength";
constexpr const char* NumberOfPunctures = "NumberOfPunctures";
constexpr const char* PieceCurvature = "PieceCurvature";
// Flatten output: active texture coordinates and point data (both ports), cell data (PatchId as
// above), field data (NumberOfPieces as above).
constexpr const char* TextureCoordinates = "Texture Coordinates";
constexpr const char* LogConformalFactor = "LogConformalFactor";
constexpr const char* QuasiConformalDistortion = "QuasiConformalDistortion";
constexpr const char* AreaDistortion = "AreaDistortion";
constexpr const char* MeanAbsLogConformalFactor = "MeanAbsLogConformalFactor";
constexpr const char* MaxAbsLogConformalFactor = "MaxAbsLogConformalFactor";
constexpr const char* MaxQuasiConformalDistortion = "MaxQuasiConformalDistortion";
constexpr const char* FlippedTriangles = "FlippedTriangles";
constexpr const char* OverlappingPieces = "OverlappingPieces";
constexpr const char* OverlapSplits = "OverlapSplits";
constexpr const char* DistortionSlits = "DistortionSlits";
constexpr const char* MergedPieces = "MergedPieces";
constexpr const char* GluedCrackEdges = "GluedCrackEdges";
constexpr const char* GluedCrackLength = "GluedCrackLength";
} // namespace vtkDevelopabilityArrayNames

#endif
