// Unit tests of vtkDevelopabilityPatternWriter: defaults (the Core's), print, the format chosen by
// the extension, the drawing's size (Scale, TargetSize, Units) in both formats, labels off, and
// the failures a user meets (no input, an input that is not Flatten's output, an unknown
// extension, a directory that does not exist) reported without a crash and without touching an
// existing file.

#include "vtkDevelopabilityFlattenFilter.h"
#include "vtkDevelopabilityPatternWriter.h"

#include "developability/pattern/CuttingPattern.h"

#include "vtkErrorCode.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"

#include "FilterTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using FilterTest::MessageObserver;

namespace
{

/// A flattened 2 × 1 rectangle (4 × 2 quads): one piece whose layout extent is 2 × 1.
vtkSmartPointer<vtkPolyData> FlatRectangle()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(0.0, 0.0, 0.0);
  plane->SetPoint1(2.0, 0.0, 0.0);
  plane->SetPoint2(0.0, 1.0, 0.0);
  plane->SetResolution(4, 2);
  vtkNew<vtkDevelopabilityFlattenFilter> flatten;
  flatten->SetInputConnection(plane->GetOutputPort());
  flatten->Update();
  vtkSmartPointer<vtkPolyData> flat = vtkSmartPointer<vtkPolyData>::New();
  flat->DeepCopy(flatten->GetOutput(0));
  return flat;
}

std::string ReadFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string TemporaryPath(const std::string& name)
{
  return ::testing::TempDir() + "developability-pattern-writer-" + name;
}

/// The x and y extents of the LWPOLYLINE points (group codes 10 and 20) of the CUT layer.
std::array<double, 2> CutExtent(const std::string& dxf)
{
  std::istringstream in(dxf);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
  {
    lines.push_back(line);
  }
  double lo[2] = { std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[2] = { -lo[0], -lo[1] };
  bool inCut = false;
  for (size_t k = 0; k + 1 < lines.size(); k += 2)
  {
    const int code = std::stoi(lines[k]);
    if (code == 0)
    {
      inCut = false;
    }
    else if (code == 8)
    {
      inCut = lines[k + 1] == "CUT";
    }
    else if (inCut && (code == 10 || code == 20))
    {
      const int axis = code == 10 ? 0 : 1;
      lo[axis] = std::min(lo[axis], std::stod(lines[k + 1]));
      hi[axis] = std::max(hi[axis], std::stod(lines[k + 1]));
    }
  }
  return { hi[0] - lo[0], hi[1] - lo[1] };
}

} // namespace

TEST(DevelopabilityPatternWriter, DefaultsAreTheCoreOnesAndPrintedSelfNamesThem)
{
  vtkNew<vtkDevelopabilityPatternWriter> writer;
  const developability::CuttingPatternOptions defaults;
  EXPECT_EQ(std::string(writer->GetUnits()), defaults.units);
  EXPECT_EQ(writer->GetScale(), defaults.scale);
  EXPECT_EQ(writer->GetTargetSize(), defaults.targetSize);
  EXPECT_EQ(writer->GetGlueTabs(), defaults.glueTabs);
  EXPECT_EQ(writer->GetTabWidth(), defaults.tabWidth);
  EXPECT_EQ(writer->GetScoreLines(), defaults.scoreLines);
  EXPECT_EQ(writer->GetLabels(), defaults.labels);
  std::ostringstream printed;
  writer->Print(printed);
  for (const char* name :
    { "FileName", "Units", "Scale", "TargetSize", "GlueTabs", "TabWidth", "ScoreLines", "Labels" })
  {
    EXPECT_NE(printed.str().find(std::string(name) + ":"), std::string::npos) << name;
  }
}

TEST(DevelopabilityPatternWriter, SvgAtAScaleInCentimetres)
{
  const std::string path = TemporaryPath("scale.svg");
  std::remove(path.c_str());
  vtkNew<vtkDevelopabilityPatternWriter> writer;
  MessageObserver messages(writer);
  writer->SetInputData(FlatRectangle());
  writer->SetFileName(path.c_str());
  writer->SetUnits("cm");
  writer->SetScale(10.0);
  writer->LabelsOff(); // the drawing is the pieces and their margin only
  ASSERT_EQ(writer->Write(), 1) << (messages.Errors.empty() ? "" : messages.Errors.front());
  EXPECT_EQ(writer->GetNumberOfOutlines(), 1);
  EXPECT_DOUBLE_EQ(writer->GetDrawingScale(), 10.0);
  EXPECT_NEAR(writer->GetPatternWidth(), 20.0, 1e-9);
  EXPECT_NEAR(writer->GetPatternHeight(), 10.0, 1e-9);
  const std::string svg = ReadFile(path);
  // The drawing: the 2 × 1 extent plus a margin of 2 % of its diagonal on each side, × 10 cm.
  const double margin = 0.02 * std::sqrt(5.0);
  std::smatch size;
  ASSERT_TRUE(
    std::regex_search(svg, size, std::regex("width=\"([0-9.e+-]+)cm\" height=\"([0-9.e+-]+)cm\"")));
  EXPECT_NEAR(std::stod(size[1]), 10.0 * (2.0 + 2.0 * margin), 1e-6);
  EXPECT_NEAR(std::stod(size[2]), 10.0 * (1.0 + 2.0 * margin), 1e-6);
  EXPECT_EQ(svg.find("<text"), std::string::npos);
  // With labels: the piece label and, under the pieces, the legend with a 5 cm scale bar (a
  // round length near a quarter of the 20 cm width), the drawing as wide and taller.
  writer->LabelsOn();
  ASSERT_EQ(writer->Write(), 1);
  const std::string labelled = ReadFile(path);
  EXPECT_NE(labelled.find("class=\"piece-label\""), std::string::npos);
  EXPECT_NE(labelled.find("<g id=\"legend\""), std::string::npos);
  EXPECT_NE(labelled.find(">5 cm</text>"), std::string::npos);
  std::smatch labelledSize;
  ASSERT_TRUE(std::regex_search(
    labelled, labelledSize, std::regex("width=\"([0-9.e+-]+)cm\" height=\"([0-9.e+-]+)cm\"")));
  EXPECT_NEAR(std::stod(labelledSize[1]), std::stod(size[1]), 1e-9);
  EXPECT_GT(std::stod(labelledSize[2]), std::stod(size[2]) + 1.0);
  EXPECT_EQ(writer->GetNumberOfLabelOverlaps(), 0);
  std::remove(path.c_str());
}

TEST(DevelopabilityPatternWriter, DxfAtTheDefaultSizeAndWithoutLabels)
{
  const std::string path = TemporaryPath("default.DXF"); // the extension in any case
  vtkNew<vtkDevelopabilityPatternWriter> writer;
  writer->SetInputData(FlatRectangle());
  writer->SetFileName(path.c_str());
  writer->LabelsOff();
  ASSERT_EQ(writer->Write(), 1);
  const std::string dxf = ReadFile(path);
  ASSERT_EQ(dxf.rfind("0\nSECTION\n2\nHEADER\n", 0), 0u);
  EXPECT_NE(dxf.find("\n$INSUNITS\n70\n4\n"), std::string::npos) << "not in millimetres";
  EXPECT_EQ(dxf.find("\nTEXT\n"), std::string::npos) << "labels written";
  // The longest side is 300 mm: the rectangle's 2 × 1 layout drawn 300 × 150.
  const std::array<double, 2> extent = CutExtent(dxf);
  EXPECT_NEAR(extent[0], 300.0, 1e-9);
  EXPECT_NEAR(extent[1], 150.0, 1e-9);
  EXPECT_NEAR(writer->GetDrawingScale(), 150.0, 1e-12);
  // TargetSize in inches.
  writer->SetUnits("in");
  writer->SetTargetSize(8.0);
  ASSERT_EQ(writer->Write(), 1);
  const std::string inches = ReadFile(path);
  EXPECT_NE(inches.find("\n$INSUNITS\n70\n1\n"), std::string::npos);
  EXPECT_NEAR(CutExtent(inches)[0], 8.0, 1e-12);
  std::remove(path.c_str());
}

TEST(DevelopabilityPatternWriter, FailuresAreReportedAndLeaveAnExistingFileAsItWas)
{
  const std::string path = TemporaryPath("kept.svg");
  {
    std::ofstream(path) << "keep me";
  }
  vtkNew<vtkPolyData> notFlattened;
  {
    // A rectangle without a layout (not Flatten's output).
    vtkNew<vtkPlaneSource> plane;
    plane->Update();
    notFlattened->DeepCopy(plane->GetOutput());
    notFlattened->GetPointData()->SetTCoords(nullptr);
  }
  vtkNew<vtkDevelopabilityPatternWriter> writer;
  MessageObserver messages(writer);
  writer->SetFileName(path.c_str());
  writer->SetInputData(notFlattened);
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_TRUE(messages.ErrorContains("texture coordinates")) << messages.Errors.size();
  EXPECT_EQ(ReadFile(path), "keep me");

  messages.Errors.clear();
  writer->SetInputData(FlatRectangle());
  writer->SetUnits("furlong");
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_TRUE(messages.ErrorContains("unknown cutting-pattern unit 'furlong'"));
  EXPECT_EQ(ReadFile(path), "keep me");

  messages.Errors.clear();
  writer->SetUnits("mm");
  const std::string text = TemporaryPath("pattern.txt");
  writer->SetFileName(text.c_str());
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_TRUE(messages.ErrorContains("must end in .svg or .dxf"));
  EXPECT_FALSE(std::ifstream(text).good());

  messages.Errors.clear();
  writer->SetFileName((TemporaryPath("no-such-directory") + "/pattern.svg").c_str());
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_TRUE(messages.ErrorContains("No such file or directory"));
  std::remove(path.c_str());
}

TEST(DevelopabilityPatternWriter, NoInputIsAnErrorNotACrash)
{
  vtkNew<vtkDevelopabilityPatternWriter> writer;
  MessageObserver messages(writer);
  writer->SetFileName(TemporaryPath("none.svg").c_str());
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_FALSE(messages.Errors.empty());
}
