// `developability pipeline`: flow -> cut -> flatten -> cutting pattern -> metrics, every result
// into one directory.

#include "CommandLine.h"

#include "vtkDevelopabilityArrayNames.h"

#include "vtkNew.h"

#include "vtkCellArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <utility>

namespace developability::cli
{

double medianChordDeviation(vtkPolyData* rulings)
{
  std::vector<double> deviations;
  vtkCellArray* lines = rulings->GetLines();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (lines->InitTraversal(); lines->GetNextCell(count, ids);)
  {
    if (count < 2)
    {
      continue;
    }
    double a[3], b[3], length = 0.0, worst = 0.0;
    rulings->GetPoint(ids[0], a);
    rulings->GetPoint(ids[count - 1], b);
    const double chord[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double chordLength =
      std::sqrt(chord[0] * chord[0] + chord[1] * chord[1] + chord[2] * chord[2]);
    double previous[3] = { a[0], a[1], a[2] };
    for (vtkIdType k = 0; k < count; ++k)
    {
      double p[3];
      rulings->GetPoint(ids[k], p);
      length += std::sqrt((p[0] - previous[0]) * (p[0] - previous[0]) +
        (p[1] - previous[1]) * (p[1] - previous[1]) + (p[2] - previous[2]) * (p[2] - previous[2]));
      previous[0] = p[0];
      previous[1] = p[1];
      previous[2] = p[2];
      if (chordLength > 0.0)
      {
        const double d[3] = { p[0] - a[0], p[1] - a[1], p[2] - a[2] };
        const double t = (d[0] * chord[0] + d[1] * chord[1] + d[2] * chord[2]) / chordLength;
        const double along2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - t * t;
        worst = std::max(worst, std::sqrt(std::max(0.0, along2)));
      }
    }
    if (length > 0.0)
    {
      deviations.push_back(worst / length);
    }
  }
  if (deviations.empty())
  {
    return 0.0;
  }
  std::nth_element(
    deviations.begin(), deviations.begin() + deviations.size() / 2, deviations.end());
  return deviations[deviations.size() / 2];
}

std::string rulingsSummary(vtkPolyData* rulings, double seconds)
{
  std::ostringstream summary;
  summary.precision(3);
  summary << "rulings: " << rulings->GetNumberOfLines()
          << " lines, median deviation from the chord " << 100.0 * medianChordDeviation(rulings)
          << " % of the length, " << seconds << " s";
  return summary.str();
}

/// A JSON member of a pipeline stage.
static developability::MetricEntry stageValue(const char* key, double value, bool isCount = false)
{
  developability::MetricEntry entry;
  entry.key = key;
  entry.value = value;
  entry.isCount = isCount;
  return entry;
}

int runPipeline(const std::vector<std::string>& arguments)
{
  using Clock = std::chrono::steady_clock;
  using developability::MetricEntry;
  const auto start = Clock::now();
  vtkNew<vtkDevelopabilityFlowFilter> flow;
  vtkNew<vtkDevelopabilitySeamCutFilter> cut;
  std::string outputDir;
  PatternArguments pattern;
  const CommonArguments common = parseArguments("pipeline", arguments, flow.Get(),
    [&](const std::string& a, const auto& value)
    {
      if (a == "--output-dir")
      {
        outputDir = value();
        return true;
      }
      return parseFlowOption(flow.Get(), a, value) || parseCutOption(cut.Get(), a, value) ||
        parsePatternOption(a, value, pattern, false);
    });
  if (common.help)
  {
    std::cout << usageText("pipeline");
    return 0;
  }
  if (!common.output.empty())
  {
    throw UsageError{ "pipeline writes its results into --output-dir DIR: -o does not apply" };
  }
  if (outputDir.empty())
  {
    throw UsageError{ "pipeline needs --output-dir DIR" };
  }
  std::error_code error;
  std::filesystem::create_directories(outputDir, error);
  if (error || !std::filesystem::is_directory(outputDir))
  {
    throw RunError{ "cannot create the output directory '" + outputDir + "'" +
      (error ? ": " + error.message() : std::string()) };
  }
  auto inDir = [&outputDir](const char* name)
  { return (std::filesystem::path(outputDir) / name).string(); };
  const std::string flowFile = inDir("flow.vtp");
  const std::string cutFile = inDir("cut.vtp");
  const std::string seamsFile = inDir("seams.vtp");
  const std::string flatFile = inDir("flat.vtp");
  const std::string layoutFile = inDir("layout.vtp");
  const std::string svgFile = inDir("pattern.svg");
  const std::string dxfFile = inDir("pattern.dxf");
  const std::string rulingsFile = inDir("rulings.vtp");
  const std::string jsonFile = inDir("metrics.json");
  std::vector<NamedFile> outputs;
  for (const std::string& file : { flowFile, cutFile, seamsFile, flatFile, layoutFile, svgFile,
         dxfFile, rulingsFile, jsonFile })
  {
    outputs.push_back({ "the output", file });
  }
  checkOutputFiles({ { "INPUT", common.input } }, outputs);
  auto print = [&common](const std::string& line)
  {
    if (!common.quiet)
    {
      std::cout << line << std::endl;
    }
  };

  // Flow.
  vtkSmartPointer<vtkPolyData> surface = readSurface(common.input);
  const double flowSeconds = updateFilter(flow, surface, "flow", common.quiet);
  vtkPolyData* flowed = flow->GetOutput();
  if (flowed->GetNumberOfPolys() == 0)
  {
    throw RunError{ "'" + common.input + "' has no surface triangles" };
  }
  writeSurface(flowed, flowFile);
  print(flowSummary(flow, flowSeconds, flowFile));

  // Seam Cut of the flowed mesh (its DevelopabilityEnergy), with the flow's merge setting.
  cut->SetMergeCoincidentPoints(flow->GetMergeCoincidentPoints());
  const double cutSeconds = updateFilter(cut, flowed, "cut", common.quiet);
  writeSurface(cut->GetOutput(0), cutFile);
  writeSurface(cut->GetOutput(1), seamsFile);
  print(cutSummary(cut, cutSeconds, cutFile + " and " + seamsFile));

  // Flatten and the cutting pattern with glue tabs and score lines.
  vtkNew<vtkDevelopabilityFlattenFilter> flatten;
  const double flattenSeconds = updateFilter(flatten, cut->GetOutput(0), "flatten", common.quiet);
  vtkPolyData* flat = flatten->GetOutput(0);
  writeSurface(flat, flatFile);
  writeSurface(flatten->GetOutput(1), layoutFile);
  print(flattenSummary(flatten, flattenSeconds, { flatFile, layoutFile }));
  const auto patternStart = Clock::now();
  developability::CuttingPatternOptions patternOptions = pattern.options;
  patternOptions.glueTabs = true;
  patternOptions.scoreLines = true;
  const developability::CuttingPatternSummary patternDrawn =
    writeCuttingPattern(flat, patternOptions, svgFile);
  writeCuttingPattern(flat, patternOptions, dxfFile);
  const double patternSeconds = std::chrono::duration<double>(Clock::now() - patternStart).count();
  print(patternSummary(patternDrawn, patternOptions) + ", wrote " + svgFile + " and " + dxfFile);

  // The rulings of the flattened result, its pieces labelling them.
  vtkNew<vtkDevelopabilityRulingsFilter> rulings;
  const double rulingsSeconds = updateFilter(rulings, flat, "rulings", common.quiet);
  writeSurface(rulings->GetOutput(), rulingsFile);
  print(rulingsSummary(rulings->GetOutput(), rulingsSeconds) + ", wrote " + rulingsFile);

  // Metrics of the result against INPUT.
  const auto metricsStart = Clock::now();
  const std::vector<MetricEntry> entries =
    developability::listDesignMetrics(measureDesign(flat, surface, flatFile));
  const double metricsSeconds = std::chrono::duration<double>(Clock::now() - metricsStart).count();

  namespace names = vtkDevelopabilityArrayNames;
  vtkPolyData* cutMesh = cut->GetOutput(0);
  const std::vector<std::pair<const char*, std::vector<MetricEntry>>> stages = {
    { "flow",
      { stageValue("seconds", flowSeconds),
        stageValue("vertices", static_cast<double>(flowed->GetNumberOfPoints()), true),
        stageValue("triangles", static_cast<double>(flowed->GetNumberOfPolys()), true),
        stageValue("iterations", fieldValue(flowed, names::Iterations, 0), true),
        stageValue("initial_energy", fieldValue(flowed, names::EnergyHistory, 0)),
        stageValue("final_energy", fieldValue(flowed, names::TotalEnergy, 0)) } },
    { "cut",
      { stageValue("seconds", cutSeconds),
        stageValue("punctures", fieldValue(cutMesh, names::NumberOfPunctures, 0), true),
        stageValue("pieces", fieldValue(cutMesh, names::NumberOfPieces, 0), true),
        stageValue("seam_length", fieldValue(cutMesh, names::SeamLength, 0)) } },
    { "flatten",
      { stageValue("seconds", flattenSeconds),
        stageValue("pieces", fieldValue(flat, names::NumberOfPieces, 0), true),
        stageValue("overlap_splits", fieldValue(flat, names::OverlapSplits, 0), true),
        stageValue("glued_crack_edges", fieldValue(flat, names::GluedCrackEdges, 0), true) } },
    { "pattern",
      { stageValue("seconds", patternSeconds),
        stageValue("outlines", static_cast<double>(patternDrawn.outlines), true),
        stageValue("seam_label_pairs", static_cast<double>(patternDrawn.seamLabelPairs), true),
        stageValue("glue_tabs", static_cast<double>(patternDrawn.glueTabs), true),
        stageValue("score_lines", static_cast<double>(patternDrawn.scoreLines), true),
        stageValue("width", patternDrawn.width), stageValue("height", patternDrawn.height),
        stageValue("scale", patternDrawn.scale),
        stageValue("small_pieces", static_cast<double>(patternDrawn.smallPieces), true),
        stageValue("seam_label_pairs_left_out",
          static_cast<double>(patternDrawn.seamLabelPairsLeftOut), true),
        stageValue("labels_beside_pieces",
          static_cast<double>(patternDrawn.pieceLabelsOutside + patternDrawn.seamLabelsOutside),
          true),
        stageValue("label_overlaps", static_cast<double>(patternDrawn.labelOverlaps), true) } },
    { "rulings",
      { stageValue("seconds", rulingsSeconds),
        stageValue("lines", static_cast<double>(rulings->GetOutput()->GetNumberOfLines()), true),
        stageValue("median_chord_deviation", medianChordDeviation(rulings->GetOutput())) } },
    { "metrics", { stageValue("seconds", metricsSeconds) } },
  };
  std::ostringstream json;
  json << "{\n  \"input\": " << developability::jsonString(common.input) << ",\n"
       << "  \"output_dir\": " << developability::jsonString(outputDir) << ",\n"
       << "  \"energy\": "
       << developability::jsonString(
            vtkDevelopabilityFlowFilter::GetEnergyTypeName(flow->GetEnergyType()))
       << ",\n";
  developability::writeJsonMembers(entries, "  ", json, true);
  json << "  \"stages\": {\n";
  for (size_t k = 0; k < stages.size(); ++k)
  {
    json << "    \"" << stages[k].first << "\": {\n";
    developability::writeJsonMembers(stages[k].second, "      ", json);
    json << "    }" << (k + 1 < stages.size() ? "," : "") << "\n";
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  json << "  },\n  \"seconds\": " << developability::jsonNumber(seconds) << "\n}\n";
  writeTextFile(jsonFile, json.str());
  if (!common.quiet)
  {
    std::ostringstream total;
    total.precision(3);
    total << "pipeline: " << seconds << " s in total, wrote " << jsonFile;
    print(total.str());
    developability::printMetricsTable(
      "metrics of " + flatFile + " against " + common.input + ":", entries, std::cout);
  }
  return 0;
}

} // namespace developability::cli
