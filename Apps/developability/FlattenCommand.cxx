// `developability flatten`: Developability Flatten on a cut mesh, the layout and the SVG
// cutting pattern beside it.

#include "CommandLine.h"

#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilityPatternWriter.h"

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

double parsePositiveNumber(const std::string& option, const std::string& text, const char* what)
{
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(number > 0.0) || !std::isfinite(number))
  {
    throw UsageError{ option + " expects a positive number (" + what + "), got '" + text + "'" };
  }
  return number;
}

developability::CuttingPatternSummary writeCuttingPattern(vtkPolyData* flattened,
  const developability::CuttingPatternOptions& options, const std::string& file)
{
  vtkNew<vtkDevelopabilityPatternWriter> writer;
  writer->SetInputData(flattened);
  writer->SetFileName(file.c_str());
  writer->SetUnits(options.units.c_str());
  writer->SetScale(options.scale);
  writer->SetTargetSize(options.targetSize);
  writer->SetGlueTabs(options.glueTabs);
  writer->SetTabWidth(options.tabWidth);
  writer->SetScoreLines(options.scoreLines);
  writer->SetLabels(options.labels);
  MessageCollector messages;
  messages.observe(writer, false);
  writer->Write();
  if (writer->GetErrorCode() != 0 || !messages.errors().empty())
  {
    throw RunError{ messages.errors().empty() ? "cannot write '" + file + "'"
                                              : messages.errors().front() };
  }
  developability::CuttingPatternSummary summary;
  summary.outlines = writer->GetNumberOfOutlines();
  summary.seamLabelPairs = writer->GetNumberOfSeamLabelPairs();
  summary.seamLabelPairsLeftOut = writer->GetNumberOfSeamLabelPairsLeftOut();
  summary.labelOverlaps = writer->GetNumberOfLabelOverlaps();
  summary.pieceLabelsOutside = writer->GetNumberOfPieceLabelsOutside();
  summary.seamLabelsOutside = writer->GetNumberOfSeamLabelsOutside();
  summary.glueTabs = writer->GetNumberOfGlueTabs();
  summary.glueTabsHalved = writer->GetNumberOfHalvedGlueTabs();
  summary.glueTabsDropped = writer->GetNumberOfDroppedGlueTabs();
  summary.scoreLines = writer->GetNumberOfScoreLines();
  summary.smallPieces = writer->GetNumberOfSmallPieces();
  summary.scale = writer->GetDrawingScale();
  summary.width = writer->GetPatternWidth();
  summary.height = writer->GetPatternHeight();
  return summary;
}

int runFlatten(const std::vector<std::string>& arguments)
{
  vtkNew<vtkDevelopabilityFlattenFilter> flatten;
  std::string svgFile;
  std::string dxfFile;
  PatternArguments pattern;
  const developability::CuttingPatternOptions& patternOptions = pattern.options;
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
      else if (a == "--dxf")
      {
        dxfFile = value();
      }
      else if (parsePatternOption(a, value, pattern, true))
      {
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
    std::cout << usageText("flatten");
    return 0;
  }
  const bool writesPattern = !svgFile.empty() || !dxfFile.empty();
  if (pattern.sizeGiven && !writesPattern)
  {
    throw UsageError{ "--units, --scale and --size set the size of the cutting pattern: they need "
                      "--svg FILE or --dxf FILE" };
  }
  if ((patternOptions.glueTabs || patternOptions.scoreLines || !patternOptions.labels) &&
    !writesPattern)
  {
    throw UsageError{ "--glue-tabs, --score-lines and --no-labels draw on the cutting pattern: "
                      "they need --svg FILE or --dxf FILE" };
  }
  if (pattern.tabWidthGiven && !patternOptions.glueTabs)
  {
    throw UsageError{ "--tab-width sets the width of the glue tabs: it needs --glue-tabs" };
  }
  if (!svgFile.empty() && lowerExtension(svgFile) != ".svg")
  {
    throw UsageError{ "--svg FILE must end in .svg, got '" + svgFile + "'" };
  }
  if (!dxfFile.empty() && lowerExtension(dxfFile) != ".dxf")
  {
    throw UsageError{ "--dxf FILE must end in .dxf, got '" + dxfFile + "'" };
  }
  const std::string layoutFile = common.output.empty() ? std::string() : layoutPath(common.output);
  const double seconds = runFilter(flatten, common, "flatten",
    { { "the layout file", layoutFile }, { "the SVG (--svg)", svgFile },
      { "the DXF (--dxf)", dxfFile } });
  vtkPolyData* result = flatten->GetOutput(0);
  // A missing RulingDirection stops here, before anything is written.
  if (patternOptions.scoreLines &&
    !result->GetPointData()->GetArray(vtkDevelopabilityArrayNames::RulingDirection))
  {
    throw RunError{ std::string("--score-lines needs the point data ") +
      vtkDevelopabilityArrayNames::RulingDirection +
      ", which INPUT lacks: flatten the output of `developability flow` (or of `cut` after it)" };
  }
  if (!layoutFile.empty())
  {
    writeSurface(flatten->GetOutput(1), layoutFile);
  }
  developability::CuttingPatternSummary summary;
  for (const std::string& file : { svgFile, dxfFile })
  {
    if (!file.empty())
    {
      summary = writeCuttingPattern(result, patternOptions, file);
    }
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
  for (const std::string& file : { svgFile, dxfFile })
  {
    if (!file.empty())
    {
      written.push_back(file);
    }
  }
  std::cout << flattenSummary(flatten, seconds, written) << std::endl;
  if (writesPattern)
  {
    std::cout << patternSummary(summary, patternOptions) << std::endl;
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
  summary.precision(4);
  summary << "cutting pattern: " << pattern.width << " x " << pattern.height << " " << options.units
          << " (1 input unit = " << pattern.scale << " " << options.units << "), "
          << pattern.outlines << " outlines, " << pattern.smallPieces
          << " under 1 % of the largest, " << pattern.seamLabelPairs << " seam label pairs";
  if (options.labels)
  {
    summary << " (" << pattern.seamLabelPairsLeftOut << " left out for want of room), "
            << pattern.pieceLabelsOutside + pattern.seamLabelsOutside
            << " labels beside their piece, " << pattern.labelOverlaps << " overlapping labels";
  }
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
