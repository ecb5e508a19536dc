#include "vtkDevelopabilityPatternWriter.h"

#include "vtkDevelopabilityCheckedSetter.h"

#include "vtkDevelopabilityMeshConversion.h"

#include "developability/Errors.h"
#include "developability/io/OutputFile.h"
#include "developability/pattern/CuttingPattern.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cctype>
#include <exception>
#include <sstream>

vtkStandardNewMacro(vtkDevelopabilityPatternWriter);

// Numeric properties: clamped to their range, with a warning for values outside it (or NaN).
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityPatternWriter, Scale, double, 0.0, 1e12);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityPatternWriter, TargetSize, double, 0.0, 1e12);
vtkDevelopabilityCheckedSetterMacro(vtkDevelopabilityPatternWriter, TabWidth, double, 0.0, 1e12);

namespace
{

/// The lower-case extension of @p fileName, with its dot ("" without one).
std::string lowerExtension(const std::string& fileName)
{
  const size_t slash = fileName.find_last_of('/');
  const size_t dot = fileName.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string extension = fileName.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

} // namespace

vtkDevelopabilityPatternWriter::vtkDevelopabilityPatternWriter()
{
  const developability::CuttingPatternOptions defaults;
  this->Units = defaults.units;
  this->Scale = defaults.scale;
  this->TargetSize = defaults.targetSize;
  this->GlueTabs = defaults.glueTabs;
  this->TabWidth = defaults.tabWidth;
  this->ScoreLines = defaults.scoreLines;
  this->Labels = defaults.labels;
}

void vtkDevelopabilityPatternWriter::SetFileName(const char* fileName)
{
  const std::string value = fileName ? fileName : "";
  if (value != this->FileName)
  {
    this->FileName = value;
    this->Modified();
  }
}

void vtkDevelopabilityPatternWriter::SetUnits(const char* units)
{
  const std::string value = units ? units : "";
  if (value != this->Units)
  {
    this->Units = value;
    this->Modified();
  }
}

vtkPolyData* vtkDevelopabilityPatternWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->GetInputDataObject(0, 0));
}

int vtkDevelopabilityPatternWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkDevelopabilityPatternWriter::WriteData()
{
  vtkPolyData* input = this->GetInput();
  const std::string extension = lowerExtension(this->FileName);
  if (this->FileName.empty())
  {
    vtkErrorMacro("no FileName given");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  if (extension != ".svg" && extension != ".dxf")
  {
    vtkErrorMacro("cannot tell the pattern's format from '"
      << this->FileName << "': the file name must end in .svg or .dxf");
    this->SetErrorCode(vtkErrorCode::UnrecognizedFileTypeError);
    return;
  }
  if (!input)
  {
    vtkErrorMacro("no input: connect the first output of Developability Flatten");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  developability::CuttingPatternOptions options;
  options.units = this->Units;
  options.scale = this->Scale;
  options.targetSize = this->TargetSize;
  options.glueTabs = this->GlueTabs;
  options.tabWidth = this->TabWidth;
  options.scoreLines = this->ScoreLines;
  options.labels = this->Labels;
  std::ostringstream text;
  developability::CuttingPatternSummary summary;
  try
  {
    const developability::CuttingPatternInput pattern =
      vtkDevelopabilityMeshConversion::extractCuttingPatternInput(input, options.scoreLines);
    summary = extension == ".svg" ? developability::writeCuttingPatternSvg(pattern, options, text)
                                  : developability::writeCuttingPatternDxf(pattern, options, text);
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro("cannot write the cutting pattern: " << error.what());
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  try
  {
    developability::writeFileAtomically(this->FileName, text.str());
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro(<< error.what());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  this->NumberOfOutlines = summary.outlines;
  this->NumberOfSeamLabelPairs = summary.seamLabelPairs;
  this->NumberOfSeamLabelPairsLeftOut = summary.seamLabelPairsLeftOut;
  this->NumberOfLabelOverlaps = summary.labelOverlaps;
  this->NumberOfPieceLabelsOutside = summary.pieceLabelsOutside;
  this->NumberOfSeamLabelsOutside = summary.seamLabelsOutside;
  this->NumberOfGlueTabs = summary.glueTabs;
  this->NumberOfHalvedGlueTabs = summary.glueTabsHalved;
  this->NumberOfDroppedGlueTabs = summary.glueTabsDropped;
  this->NumberOfScoreLines = summary.scoreLines;
  this->NumberOfSmallPieces = summary.smallPieces;
  this->DrawingScale = summary.scale;
  this->PatternWidth = summary.width;
  this->PatternHeight = summary.height;
}

void vtkDevelopabilityPatternWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Units: " << this->Units << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "TargetSize: " << this->TargetSize << "\n";
  os << indent << "GlueTabs: " << this->GlueTabs << "\n";
  os << indent << "TabWidth: " << this->TabWidth << "\n";
  os << indent << "ScoreLines: " << this->ScoreLines << "\n";
  os << indent << "Labels: " << this->Labels << "\n";
}
