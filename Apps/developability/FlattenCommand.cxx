// `developability flatten`: Developability Flatten on a cut mesh, the layout and the SVG
// cutting pattern beside it.

#include "CommandLine.h"

#include "vtkDevelopabilityArrayNames.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace developability::cli
{

/// The layout file of a flatten written to @p output: OUT.layout.vtp for OUT.vtp, OUT.obj or
/// OUT.ply.
std::string layoutPath(const std::string& output)
{
  const std::string extension = lowerExtension(output);
  return output.substr(0, output.size() - extension.size()) + ".layout.vtp";
}

/// The cutting pattern's input from Flatten's outputs: layout = the texture coordinates, the
/// triangles, PatchId, and as original ids the mesh's vtkOriginalPointIds or, without them, one
/// id per distinct 3D position (so that a cut mesh that lost the array still gets seam labels).
/// With @p scoreLines also the 3D points and the point data RulingDirection, which the flow
/// computes and Seam Cut and Flatten pass on; its absence is a RunError naming it.
developability::CuttingPatternInput cuttingPatternInput(vtkPolyData* mesh, bool scoreLines)
{
  developability::CuttingPatternInput pattern;
  vtkDataArray* uv = mesh->GetPointData()->GetTCoords();
  vtkDataArray* patchId = mesh->GetCellData()->GetArray(vtkDevelopabilityArrayNames::PatchId);
  const vtkIdType nPoints = mesh->GetNumberOfPoints();
  if (!uv || uv->GetNumberOfComponents() != 2 || uv->GetNumberOfTuples() != nPoints || !patchId)
  {
    throw RunError{ "the flattened mesh lacks its texture coordinates or PatchId" };
  }
  pattern.layout.resize(static_cast<size_t>(nPoints));
  for (vtkIdType p = 0; p < nPoints; ++p)
  {
    pattern.layout[p] = { uv->GetComponent(p, 0), uv->GetComponent(p, 1) };
  }
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType cell = 0;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids); ++cell)
  {
    if (count == 3)
    {
      pattern.triangles.push_back({ ids[0], ids[1], ids[2] });
      pattern.patchId.push_back(static_cast<int>(patchId->GetComponent(cell, 0)));
    }
  }
  pattern.originalPointIds.resize(static_cast<size_t>(nPoints));
  vtkDataArray* original =
    mesh->GetPointData()->GetArray(vtkDevelopabilityArrayNames::vtkOriginalPointIds);
  if (original && original->GetNumberOfTuples() == nPoints)
  {
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      pattern.originalPointIds[p] = static_cast<long long>(original->GetComponent(p, 0));
    }
  }
  else
  {
    std::map<std::array<double, 3>, long long> idOfPosition;
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      std::array<double, 3> x;
      mesh->GetPoint(p, x.data());
      pattern.originalPointIds[p] = idOfPosition.emplace(x, p).first->second;
    }
  }
  if (scoreLines)
  {
    vtkDataArray* rulings =
      mesh->GetPointData()->GetArray(vtkDevelopabilityArrayNames::RulingDirection);
    if (!rulings || rulings->GetNumberOfComponents() != 3 ||
      rulings->GetNumberOfTuples() != nPoints)
    {
      throw RunError{ std::string("--score-lines needs the point data ") +
        vtkDevelopabilityArrayNames::RulingDirection +
        " (3 components), which INPUT lacks: flatten the output of `developability flow` (or of "
        "`cut` after it)" };
    }
    pattern.surfacePoints.resize(static_cast<size_t>(nPoints));
    pattern.rulingDirection.resize(static_cast<size_t>(nPoints));
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      mesh->GetPoint(p, pattern.surfacePoints[p].data());
      rulings->GetTuple(p, pattern.rulingDirection[p].data());
    }
  }
  return pattern;
}

/// Writes the SVG cutting pattern of @p input to @p svgFile; a file that cannot be written is a
/// RunError.
developability::CuttingPatternSummary writeCuttingPattern(
  const developability::CuttingPatternInput& input,
  const developability::CuttingPatternOptions& options, const std::string& svgFile)
{
  std::ofstream svg(svgFile);
  if (!svg)
  {
    throw RunError{ "cannot write '" + svgFile + "'" };
  }
  const developability::CuttingPatternSummary pattern =
    developability::writeCuttingPatternSvg(input, options, svg);
  svg.close();
  if (!svg)
  {
    throw RunError{ "cannot write '" + svgFile + "'" };
  }
  return pattern;
}

int runFlatten(const std::vector<std::string>& arguments)
{
  vtkNew<vtkDevelopabilityFlattenFilter> flatten;
  std::string svgFile;
  std::string units;
  developability::CuttingPatternOptions patternOptions;
  bool tabWidthGiven = false;
  const CommonArguments common = parseArguments("flatten", arguments, flatten.Get(),
    [&](const std::string& a, const auto& value)
    {
      if (a == parameterOf("DevelopabilityFlatten", "PieceMargin").option())
      {
        flatten->SetPieceMargin(
          parseNumberParameter(parameterOf("DevelopabilityFlatten", "PieceMargin"), value()));
      }
      else if (a == parameterOf("DevelopabilityFlatten", "ResolveOverlaps").option())
      {
        flatten->ResolveOverlapsOn();
      }
      else if (a == "--no-resolve-overlaps")
      {
        flatten->ResolveOverlapsOff();
      }
      else if (a == parameterOf("DevelopabilityFlatten", "GlueCracks").option())
      {
        flatten->GlueCracksOn();
      }
      else if (a == "--no-glue-cracks")
      {
        flatten->GlueCracksOff();
      }
      else if (a == parameterOf("DevelopabilityFlatten", "MergePieces").option())
      {
        flatten->MergePiecesOn();
      }
      else if (a == "--no-merge-pieces")
      {
        flatten->MergePiecesOff();
      }
      else if (a == parameterOf("DevelopabilityFlatten", "CrackTolerance").option())
      {
        flatten->SetCrackTolerance(
          parseNumberParameter(parameterOf("DevelopabilityFlatten", "CrackTolerance"), value()));
      }
      else if (a == parameterOf("DevelopabilityFlatten", "DistortionTolerance").option())
      {
        flatten->SetDistortionTolerance(parseNumberParameter(
          parameterOf("DevelopabilityFlatten", "DistortionTolerance"), value()));
      }
      else if (a == parameterOf("DevelopabilityFlatten", "BoundaryMode").option())
      {
        flatten->SetBoundaryMode(
          parseEnumerationParameter(parameterOf("DevelopabilityFlatten", "BoundaryMode"), value()));
      }
      else if (a == "--svg")
      {
        svgFile = value();
      }
      else if (a == "--units")
      {
        units = value();
        if (!developability::isCuttingPatternUnit(units))
        {
          throw UsageError{ "unknown --units '" + units + "' (available: mm, cm, m, in, px)" };
        }
      }
      else if (a == "--glue-tabs")
      {
        patternOptions.glueTabs = true;
      }
      else if (a == "--tab-width")
      {
        const std::string text = value();
        char* end = nullptr;
        patternOptions.tabWidth = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !(patternOptions.tabWidth > 0.0) ||
          !std::isfinite(patternOptions.tabWidth))
        {
          throw UsageError{ "--tab-width expects a positive width in input length units, got '" +
            text + "'" };
        }
        tabWidthGiven = true;
      }
      else if (a == "--score-lines")
      {
        patternOptions.scoreLines = true;
      }
      else if (a == "--merge-coincident-points" || a == "--no-merge-coincident-points")
      {
        throw UsageError{ "flatten never merges coincident points (the duplicated seam points "
                          "of a cut mesh are the cut): " +
          a + " does not apply" };
      }
      else
      {
        return false;
      }
      return true;
    });
  if (common.help)
  {
    std::cout << usageText();
    return 0;
  }
  if (!units.empty() && svgFile.empty())
  {
    throw UsageError{ "--units sets the size of the cutting pattern: it needs --svg FILE" };
  }
  if (patternOptions.glueTabs && svgFile.empty())
  {
    throw UsageError{ "--glue-tabs draws on the cutting pattern: it needs --svg FILE" };
  }
  if (tabWidthGiven && !patternOptions.glueTabs)
  {
    throw UsageError{ "--tab-width sets the width of the glue tabs: it needs --glue-tabs" };
  }
  if (patternOptions.scoreLines && svgFile.empty())
  {
    throw UsageError{ "--score-lines draws on the cutting pattern: it needs --svg FILE" };
  }
  const double seconds = runFilter(flatten, common, "flatten");
  vtkPolyData* result = flatten->GetOutput(0);
  // The pattern's input before the layout is written: a missing RulingDirection stops here.
  developability::CuttingPatternInput patternInput;
  if (!svgFile.empty())
  {
    patternInput = cuttingPatternInput(result, patternOptions.scoreLines);
  }
  const std::string layoutFile = common.output.empty() ? std::string() : layoutPath(common.output);
  if (!layoutFile.empty())
  {
    writeSurface(flatten->GetOutput(1), layoutFile);
  }
  developability::CuttingPatternSummary pattern;
  if (!svgFile.empty())
  {
    if (!units.empty())
    {
      patternOptions.units = units;
    }
    pattern = writeCuttingPattern(patternInput, patternOptions, svgFile);
  }
  if (common.quiet)
  {
    return 0;
  }
  std::vector<std::string> written;
  if (!common.output.empty())
  {
    written = { common.output, layoutFile };
  }
  if (!svgFile.empty())
  {
    written.push_back(svgFile);
  }
  std::cout << flattenSummary(flatten, seconds, written) << std::endl;
  if (!svgFile.empty())
  {
    std::cout << patternSummary(pattern, patternOptions) << std::endl;
  }
  return 0;
}

/// The summary line of a finished flatten; @p written names the files written.
std::string flattenSummary(
  vtkDevelopabilityFlattenFilter* flatten, double seconds, const std::vector<std::string>& written)
{
  vtkPolyData* result = flatten->GetOutput(0);
  std::ostringstream summary;
  summary.precision(4);
  summary << "flatten: " << result->GetNumberOfPoints() << " vertices, "
          << result->GetNumberOfPolys() << " triangles, "
          << static_cast<long>(fieldValue(result, vtkDevelopabilityArrayNames::NumberOfPieces, 0))
          << " pieces, flipped "
          << static_cast<long>(fieldValue(result, vtkDevelopabilityArrayNames::FlippedTriangles, 0))
          << ", mean |log σ| "
          << fieldValue(result, vtkDevelopabilityArrayNames::MeanAbsLogConformalFactor, 0)
          << ", max |log σ| "
          << fieldValue(result, vtkDevelopabilityArrayNames::MaxAbsLogConformalFactor, 0)
          << ", max QC "
          << fieldValue(result, vtkDevelopabilityArrayNames::MaxQuasiConformalDistortion, 0) << ", "
          << static_cast<long>(fieldValue(result, vtkDevelopabilityArrayNames::OverlapSplits, 0))
          << " overlap splits, "
          << static_cast<long>(fieldValue(result, vtkDevelopabilityArrayNames::GluedCrackEdges, 0))
          << " crack edges glued, "
          << static_cast<long>(
               fieldValue(result, vtkDevelopabilityArrayNames::OverlappingPieces, 0))
          << " overlapping, "
          << static_cast<long>(fieldValue(result, vtkDevelopabilityArrayNames::DistortionSlits, 0))
          << " distortion slits, "
          << static_cast<long>(fieldValue(result, vtkDevelopabilityArrayNames::MergedPieces, 0))
          << " merged";
  summary.precision(3);
  summary << ", " << seconds << " s";
  for (size_t k = 0; k < written.size(); ++k)
  {
    summary << (k == 0 ? ", wrote " : k + 1 == written.size() ? " and " : ", ") << written[k];
  }
  return summary.str();
}

/// The summary line of a written cutting pattern.
std::string patternSummary(const developability::CuttingPatternSummary& pattern,
  const developability::CuttingPatternOptions& options)
{
  std::ostringstream summary;
  summary << "cutting pattern: " << pattern.outlines << " outlines, " << pattern.seamLabelPairs
          << " seam label pairs";
  if (options.glueTabs)
  {
    summary << ", " << pattern.glueTabs << " glue tabs (" << pattern.glueTabsHalved
            << " at half width, " << pattern.glueTabsDropped << " left out)";
  }
  if (options.scoreLines)
  {
    summary << ", " << pattern.scoreLines << " score lines";
  }
  return summary.str();
}

} // namespace developability::cli
