// Unit tests of vtkDevelopabilitySeamCutFilter in VTK's unit-test pattern: print, defaults and the
// plugin XML, no input, empty input, input unmodified, quads, non-manifold input, array names and
// types; and the cut's contract, checked independently of the Core: every piece is a disk
// (V − E + F = 1, one boundary loop), vtkOriginalPointIds map every copy back to its input point,
// the seam polylines hold every cut edge exactly once and punctures lie on the cut.

#include "vtkDevelopabilityArrayNames.h"
#include "vtkDevelopabilitySeamCutFilter.h"

#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include "FilterTestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace FilterTest;

namespace
{

namespace names = vtkDevelopabilityArrayNames;
using Edge = std::pair<vtkIdType, vtkIdType>;

Edge MakeEdge(vtkIdType a, vtkIdType b)
{
  return a < b ? Edge(a, b) : Edge(b, a);
}

std::vector<std::vector<vtkIdType>> Cells(vtkCellArray* cells)
{
  std::vector<std::vector<vtkIdType>> result;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (cells->InitTraversal(); cells->GetNextCell(count, ids);)
  {
    result.emplace_back(ids, ids + count);
  }
  return result;
}

/// A torus (genus 1) of n × m quads split into consistently oriented triangles.
vtkSmartPointer<vtkPolyData> MakeTorus(int n = 16, int m = 8, double R = 1.0, double r = 0.35)
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<vtkIdType>> triangles;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double u = 2.0 * M_PI * i / n;
      const double v = 2.0 * M_PI * j / m;
      points.push_back({ (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
        r * std::sin(v) });
    }
  }
  auto id = [n, m](int i, int j)
  { return static_cast<vtkIdType>(((i + n) % n) * m + (j + m) % m); };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return MakePolyData(points, triangles);
}

/// @p mesh moved by @p offset (a deep copy).
vtkSmartPointer<vtkPolyData> Translated(vtkPolyData* mesh, double offset)
{
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(mesh);
  for (vtkIdType p = 0; p < moved->GetNumberOfPoints(); ++p)
  {
    double x[3];
    moved->GetPoint(p, x);
    x[0] += offset;
    moved->GetPoints()->SetPoint(p, x);
  }
  return moved;
}

/// Runs the filter on @p input with the defaults (and @p configure), expecting success.
struct CutRun
{
  vtkNew<vtkDevelopabilitySeamCutFilter> Filter;
  vtkPolyData* Cut = nullptr;
  vtkPolyData* Seams = nullptr;
};

void RunCut(CutRun& run, vtkPolyData* input,
  const std::function<void(vtkDevelopabilitySeamCutFilter*)>& configure = nullptr)
{
  MessageObserver messages(run.Filter);
  run.Filter->SetInputData(input);
  if (configure)
  {
    configure(run.Filter);
  }
  ASSERT_EQ(run.Filter->GetExecutive()->Update(), 1);
  ASSERT_TRUE(messages.Errors.empty()) << messages.Errors[0];
  run.Cut = run.Filter->GetOutput(0);
  run.Seams = run.Filter->GetOutput(1);
}

vtkIdType OriginalId(vtkPolyData* data, vtkIdType p)
{
  return vtkIdTypeArray::SafeDownCast(data->GetPointData()->GetArray(names::vtkOriginalPointIds))
    ->GetValue(p);
}

double FieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, 0) : std::numeric_limits<double>::quiet_NaN();
}

/// The topology of one piece: counts and whether its boundary is one simple loop.
struct PieceTopology
{
  vtkIdType Vertices = 0, Edges = 0, Faces = 0, BoundaryEdges = 0, BoundaryLoops = 0;
  bool BoundaryVerticesHaveDegreeTwo = true;
  vtkIdType EulerCharacteristic() const { return this->Vertices - this->Edges + this->Faces; }
};

/// Per PatchId, the topology of its faces, computed from the connectivity of @p cut alone.
std::map<int, PieceTopology> PieceTopologies(vtkPolyData* cut)
{
  vtkIntArray* patchId = vtkIntArray::SafeDownCast(cut->GetCellData()->GetArray(names::PatchId));
  std::map<int, std::vector<std::vector<vtkIdType>>> facesOfPiece;
  const auto faces = Cells(cut->GetPolys());
  for (size_t f = 0; f < faces.size(); ++f)
  {
    facesOfPiece[patchId->GetValue(static_cast<vtkIdType>(f))].push_back(faces[f]);
  }
  std::map<int, PieceTopology> result;
  for (const auto& piece : facesOfPiece)
  {
    PieceTopology& topology = result[piece.first];
    std::set<vtkIdType> vertices;
    std::map<Edge, int> edgeFaces;
    for (const auto& face : piece.second)
    {
      for (size_t k = 0; k < 3; ++k)
      {
        vertices.insert(face[k]);
        ++edgeFaces[MakeEdge(face[k], face[(k + 1) % 3])];
      }
    }
    topology.Vertices = static_cast<vtkIdType>(vertices.size());
    topology.Edges = static_cast<vtkIdType>(edgeFaces.size());
    topology.Faces = static_cast<vtkIdType>(piece.second.size());
    // Boundary: edges with one face; loops: connected components of the boundary edges.
    std::map<vtkIdType, std::vector<vtkIdType>> boundaryNeighbours;
    for (const auto& edge : edgeFaces)
    {
      if (edge.second == 1)
      {
        ++topology.BoundaryEdges;
        boundaryNeighbours[edge.first.first].push_back(edge.first.second);
        boundaryNeighbours[edge.first.second].push_back(edge.first.first);
      }
    }
    std::set<vtkIdType> visited;
    for (const auto& start : boundaryNeighbours)
    {
      if (start.second.size() != 2)
      {
        topology.BoundaryVerticesHaveDegreeTwo = false;
      }
      if (visited.count(start.first))
      {
        continue;
      }
      ++topology.BoundaryLoops;
      std::vector<vtkIdType> stack{ start.first };
      visited.insert(start.first);
      while (!stack.empty())
      {
        const vtkIdType v = stack.back();
        stack.pop_back();
        for (const vtkIdType w : boundaryNeighbours[v])
        {
          if (visited.insert(w).second)
          {
            stack.push_back(w);
          }
        }
      }
    }
  }
  return result;
}

/// Every piece of @p cut is a topological disk, PatchId runs over 0 … NumberOfPieces − 1.
void ExpectPiecesAreDisks(vtkPolyData* cut)
{
  vtkIntArray* patchId = vtkIntArray::SafeDownCast(cut->GetCellData()->GetArray(names::PatchId));
  ASSERT_NE(patchId, nullptr);
  ASSERT_EQ(patchId->GetNumberOfTuples(), cut->GetNumberOfCells());
  const int pieces = static_cast<int>(FieldValue(cut, names::NumberOfPieces));
  const std::map<int, PieceTopology> topologies = PieceTopologies(cut);
  EXPECT_EQ(static_cast<int>(topologies.size()), pieces);
  for (const auto& piece : topologies)
  {
    EXPECT_GE(piece.first, 0);
    EXPECT_LT(piece.first, pieces);
    EXPECT_EQ(piece.second.EulerCharacteristic(), 1) << "piece " << piece.first;
    EXPECT_EQ(piece.second.BoundaryLoops, 1) << "piece " << piece.first;
    EXPECT_TRUE(piece.second.BoundaryVerticesHaveDegreeTwo) << "piece " << piece.first;
  }
}

/// The input edges the cut opened: interior input edges whose two triangles no longer share
/// their output points. The output triangle c is the input triangle c (checked here).
std::set<Edge> CutEdgesOf(vtkPolyData* cut, vtkPolyData* input)
{
  const auto outputFaces = Cells(cut->GetPolys());
  const auto inputFaces = Cells(input->GetPolys());
  EXPECT_EQ(outputFaces.size(), inputFaces.size());
  std::map<Edge, std::vector<Edge>> copies; // input edge -> its output edges, one per face
  for (size_t f = 0; f < outputFaces.size() && f < inputFaces.size(); ++f)
  {
    for (size_t k = 0; k < 3; ++k)
    {
      const vtkIdType a = outputFaces[f][k];
      const vtkIdType b = outputFaces[f][(k + 1) % 3];
      EXPECT_EQ(OriginalId(cut, a), inputFaces[f][k]) << "triangle " << f;
      copies[MakeEdge(OriginalId(cut, a), OriginalId(cut, b))].push_back(MakeEdge(a, b));
    }
  }
  std::set<Edge> cutEdges;
  for (const auto& edge : copies)
  {
    if (edge.second.size() == 2 && edge.second[0] != edge.second[1])
    {
      cutEdges.insert(edge.first);
    }
  }
  return cutEdges;
}

/// The seams port holds every cut edge exactly once, Length is each polyline's length and sums
/// to SeamLength; the seam points sit at the input positions.
void ExpectSeamsMatchTheCut(vtkPolyData* cut, vtkPolyData* seams, vtkPolyData* input)
{
  const std::set<Edge> cutEdges = CutEdgesOf(cut, input);
  vtkDoubleArray* length =
    vtkDoubleArray::SafeDownCast(seams->GetCellData()->GetArray(names::Length));
  ASSERT_NE(length, nullptr);
  ASSERT_NE(seams->GetPointData()->GetArray(names::vtkOriginalPointIds), nullptr);
  EXPECT_EQ(seams->GetNumberOfPolys(), 0);
  const auto lines = Cells(seams->GetLines());
  ASSERT_EQ(static_cast<vtkIdType>(lines.size()), length->GetNumberOfTuples());
  std::map<Edge, int> seamEdges;
  double total = 0.0;
  for (size_t l = 0; l < lines.size(); ++l)
  {
    EXPECT_GE(lines[l].size(), 2u);
    double polylineLength = 0.0;
    for (size_t k = 0; k + 1 < lines[l].size(); ++k)
    {
      const vtkIdType a = OriginalId(seams, lines[l][k]);
      const vtkIdType b = OriginalId(seams, lines[l][k + 1]);
      ++seamEdges[MakeEdge(a, b)];
      double x[3], y[3];
      input->GetPoint(a, x);
      input->GetPoint(b, y);
      polylineLength += std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
    }
    EXPECT_NEAR(length->GetValue(static_cast<vtkIdType>(l)), polylineLength, 1e-6 * polylineLength);
    total += length->GetValue(static_cast<vtkIdType>(l));
  }
  for (const auto& edge : seamEdges)
  {
    EXPECT_EQ(edge.second, 1) << "seam edge " << edge.first.first << "-" << edge.first.second;
    EXPECT_EQ(cutEdges.count(edge.first), 1u)
      << "seam edge " << edge.first.first << "-" << edge.first.second << " is not cut";
  }
  EXPECT_EQ(seamEdges.size(), cutEdges.size());
  EXPECT_NEAR(total, FieldValue(cut, names::SeamLength), 1e-9 * (1.0 + total));
  EXPECT_EQ(FieldValue(seams, names::SeamLength), FieldValue(cut, names::SeamLength));
  EXPECT_EQ(FieldValue(seams, names::NumberOfPieces), FieldValue(cut, names::NumberOfPieces));
  // Seam points: each input point once, at its input position.
  std::set<vtkIdType> seen;
  for (vtkIdType p = 0; p < seams->GetNumberOfPoints(); ++p)
  {
    const vtkIdType original = OriginalId(seams, p);
    EXPECT_TRUE(seen.insert(original).second) << "input point " << original << " twice";
    double x[3], y[3];
    seams->GetPoint(p, x);
    input->GetPoint(original, y);
    EXPECT_TRUE(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) << "seam point " << p;
  }
}

/// vtkOriginalPointIds is a vtkIdTypeArray in range and every copy sits at its input point.
void ExpectOriginalPointIds(vtkPolyData* cut, vtkPolyData* input)
{
  vtkIdTypeArray* ids =
    vtkIdTypeArray::SafeDownCast(cut->GetPointData()->GetArray(names::vtkOriginalPointIds));
  ASSERT_NE(ids, nullptr);
  ASSERT_EQ(ids->GetNumberOfTuples(), cut->GetNumberOfPoints());
  EXPECT_GE(cut->GetNumberOfPoints(), input->GetNumberOfPoints());
  for (vtkIdType p = 0; p < cut->GetNumberOfPoints(); ++p)
  {
    const vtkIdType original = ids->GetValue(p);
    ASSERT_GE(original, 0);
    ASSERT_LT(original, input->GetNumberOfPoints());
    double x[3], y[3];
    cut->GetPoint(p, x);
    input->GetPoint(original, y);
    EXPECT_TRUE(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]) << "point " << p;
  }
}

/// The output points of @p cut that lie on a boundary edge.
std::set<vtkIdType> BoundaryPoints(vtkPolyData* cut)
{
  std::map<Edge, int> edgeFaces;
  for (const auto& face : Cells(cut->GetPolys()))
  {
    for (size_t k = 0; k < 3; ++k)
    {
      ++edgeFaces[MakeEdge(face[k], face[(k + 1) % 3])];
    }
  }
  std::set<vtkIdType> boundary;
  for (const auto& edge : edgeFaces)
  {
    if (edge.second == 1)
    {
      boundary.insert(edge.first.first);
      boundary.insert(edge.first.second);
    }
  }
  return boundary;
}

void ExpectFullContract(CutRun& run, vtkPolyData* input)
{
  EXPECT_EQ(run.Cut->GetNumberOfPolys(), input->GetNumberOfPolys());
  ExpectOriginalPointIds(run.Cut, input);
  ExpectPiecesAreDisks(run.Cut);
  ExpectSeamsMatchTheCut(run.Cut, run.Seams, input);
}

std::string ProxyXml(const std::string& proxyName)
{
  std::ifstream file(DEVELOPABILITY_PLUGIN_XML);
  EXPECT_TRUE(file.good()) << DEVELOPABILITY_PLUGIN_XML;
  const std::string xml((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const size_t begin = xml.find("<SourceProxy name=\"" + proxyName + "\"");
  EXPECT_NE(begin, std::string::npos) << proxyName;
  if (begin == std::string::npos)
  {
    return std::string();
  }
  const size_t end = xml.find("</SourceProxy>", begin);
  return xml.substr(begin, end - begin);
}

} // namespace

TEST(DevelopabilitySeamCutFilter, PrintSelfMentionsEveryParameter)
{
  vtkNew<vtkDevelopabilitySeamCutFilter> filter;
  std::ostringstream out;
  filter->Print(out);
  for (const char* name : { "EnergyThreshold", "AngleDefectThreshold", "EnergyType", "LengthWeight",
         "RulingWeight", "MergeCoincidentPoints" })
  {
    EXPECT_NE(out.str().find(name), std::string::npos) << name;
  }
}

TEST(DevelopabilitySeamCutFilter, DefaultsAreTheDocumentedOnes)
{
  vtkNew<vtkDevelopabilitySeamCutFilter> filter;
  EXPECT_EQ(filter->GetNumberOfOutputPorts(), 2);
  EXPECT_DOUBLE_EQ(filter->GetEnergyThreshold(), 1e-3);
  EXPECT_DOUBLE_EQ(filter->GetAngleDefectThreshold(), 0.003);
  EXPECT_EQ(filter->GetCutMode(), vtkDevelopabilitySeamCutFilter::SEAMS);
  EXPECT_EQ(filter->GetEnergyType(), vtkDevelopabilitySeamCutFilter::COVARIANCE);
  EXPECT_DOUBLE_EQ(filter->GetLengthWeight(), 1.0);
  EXPECT_DOUBLE_EQ(filter->GetRulingWeight(), 1.0);
  EXPECT_TRUE(filter->GetMergeCoincidentPoints());
  // Clamp ranges.
  filter->SetEnergyThreshold(-1.0);
  EXPECT_EQ(filter->GetEnergyThreshold(), 0.0);
  filter->SetEnergyThreshold(1e12);
  EXPECT_EQ(filter->GetEnergyThreshold(), 1e9);
  filter->SetLengthWeight(-2.0);
  EXPECT_EQ(filter->GetLengthWeight(), 0.0);
  filter->SetRulingWeight(1e10);
  EXPECT_EQ(filter->GetRulingWeight(), 1e9);
  filter->SetEnergyType(9);
  EXPECT_EQ(filter->GetEnergyType(), vtkDevelopabilitySeamCutFilter::INTRINSIC_MAX_WIDTH);
  filter->SetEnergyType(-1);
  EXPECT_EQ(filter->GetEnergyType(), vtkDevelopabilitySeamCutFilter::COVARIANCE);
  const char* energyNames[] = { "Covariance", "CovarianceMax", "Combinatorial", "CombinatorialMax",
    "IntrinsicCovariance", "IntrinsicMaxWidth" };
  for (int type = 0; type < 6; ++type)
  {
    EXPECT_STREQ(vtkDevelopabilitySeamCutFilter::GetEnergyTypeName(type), energyNames[type]);
    EXPECT_EQ(vtkDevelopabilitySeamCutFilter::GetEnergyTypeFromName(energyNames[type]), type);
  }
  EXPECT_EQ(vtkDevelopabilitySeamCutFilter::GetEnergyTypeFromName("Bogus"), -1);
  EXPECT_EQ(vtkDevelopabilitySeamCutFilter::GetEnergyTypeFromName(nullptr), -1);
}

TEST(DevelopabilitySeamCutFilter, PluginXmlDefaultsAndRangesEqualTheCxxOnes)
{
  const std::string xml = ProxyXml("DevelopabilitySeamCut");
  ASSERT_FALSE(xml.empty());
  auto property = [&xml](const std::string& name)
  {
    const std::regex pattern("<(Int|Double)VectorProperty name=\"" + name + "\" command=\"Set" +
      name + "\"[^>]*default_values=\"([^\"]*)\"[^>]*>([\\s\\S]*?)</\\1VectorProperty>");
    std::smatch match;
    EXPECT_TRUE(std::regex_search(xml, match, pattern)) << name;
    return std::make_pair(match.size() > 2 ? match[2].str() : std::string(),
      match.size() > 3 ? match[3].str() : std::string());
  };
  vtkNew<vtkDevelopabilitySeamCutFilter> filter;
  EXPECT_DOUBLE_EQ(std::stod(property("EnergyThreshold").first), filter->GetEnergyThreshold());
  EXPECT_DOUBLE_EQ(
    std::stod(property("AngleDefectThreshold").first), filter->GetAngleDefectThreshold());
  EXPECT_EQ(std::stoi(property("EnergyType").first), filter->GetEnergyType());
  EXPECT_DOUBLE_EQ(std::stod(property("LengthWeight").first), filter->GetLengthWeight());
  EXPECT_DOUBLE_EQ(std::stod(property("RulingWeight").first), filter->GetRulingWeight());
  EXPECT_EQ(
    std::stoi(property("MergeCoincidentPoints").first) != 0, filter->GetMergeCoincidentPoints());
  // Ranges equal the clamp ranges of the setters (checked in DefaultsAreTheDocumentedOnes).
  for (const char* name :
    { "EnergyThreshold", "AngleDefectThreshold", "LengthWeight", "RulingWeight" })
  {
    EXPECT_NE(
      property(name).second.find("<DoubleRangeDomain name=\"range\" min=\"0\"/>"),
      std::string::npos)
      << name;
    // Every property's documentation states its default.
    EXPECT_NE(property(name).second.find("Default"), std::string::npos) << name;
  }
  EXPECT_NE(property("MergeCoincidentPoints").second.find("<BooleanDomain"), std::string::npos);
  // The EnergyType entries are the flow's (SPEC §3).
  auto entries = [](const std::string& block)
  {
    const size_t begin = block.find("<IntVectorProperty name=\"EnergyType\"");
    const size_t end = block.find("</IntVectorProperty>", begin);
    const std::string property = block.substr(begin, end - begin);
    std::vector<std::string> found;
    const std::regex entry("<Entry value=\"([0-9]+)\" text=\"([A-Za-z]+)\"/>");
    for (auto it = std::sregex_iterator(property.begin(), property.end(), entry);
         it != std::sregex_iterator(); ++it)
    {
      found.push_back((*it)[1].str() + "=" + (*it)[2].str());
    }
    return found;
  };
  const std::vector<std::string> cutEntries = entries(xml);
  EXPECT_EQ(cutEntries, entries(ProxyXml("DevelopabilityFlow")));
  ASSERT_EQ(cutEntries.size(), 6u);
  for (int type = 0; type < 6; ++type)
  {
    EXPECT_EQ(cutEntries[type],
      std::to_string(type) + "=" + vtkDevelopabilitySeamCutFilter::GetEnergyTypeName(type));
  }
  EXPECT_NE(xml.find("class=\"vtkDevelopabilitySeamCutFilter\""), std::string::npos);
  EXPECT_NE(xml.find("label=\"Developability Seam Cut\""), std::string::npos);
  EXPECT_NE(xml.find("<ShowInMenu category=\"Developability\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<OutputPort name=\"Cut Mesh\" index=\"0\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<OutputPort name=\"Seams\" index=\"1\"/>"), std::string::npos);
}

TEST(DevelopabilitySeamCutFilter, NoInputIsAnErrorNotACrash)
{
  vtkNew<vtkDevelopabilitySeamCutFilter> filter;
  MessageObserver messages(filter);
  MessageObserver executiveMessages(filter->GetExecutive());
  filter->Update();
  EXPECT_FALSE(messages.Errors.empty() && executiveMessages.Errors.empty());
}

TEST(DevelopabilitySeamCutFilter, EmptyInputGivesEmptyOutputs)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkDevelopabilitySeamCutFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(empty);
  EXPECT_EQ(filter->GetExecutive()->Update(), 1);
  EXPECT_TRUE(messages.Errors.empty());
  for (int port = 0; port < 2; ++port)
  {
    EXPECT_EQ(filter->GetOutput(port)->GetNumberOfPoints(), 0);
    EXPECT_EQ(filter->GetOutput(port)->GetNumberOfCells(), 0);
  }
}

TEST(DevelopabilitySeamCutFilter, InputIsNotModified)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(12);
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(sphere);
  const vtkMTimeType mtime = sphere->GetMTime();
  CutRun run;
  RunCut(run, sphere);
  EXPECT_EQ(sphere->GetMTime(), mtime);
  ExpectSamePoints(sphere, copy);
  EXPECT_EQ(Cells(sphere->GetPolys()), Cells(copy->GetPolys()));
  EXPECT_EQ(sphere->GetPointData()->GetNumberOfArrays(), copy->GetPointData()->GetNumberOfArrays());
  EXPECT_EQ(sphere->GetCellData()->GetNumberOfArrays(), copy->GetCellData()->GetNumberOfArrays());
  EXPECT_EQ(sphere->GetFieldData()->GetNumberOfArrays(), 0);
}

TEST(DevelopabilitySeamCutFilter, SphereWithoutEnergyIsCutIntoDisks)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(12);
  ASSERT_EQ(sphere->GetPointData()->GetArray(names::DevelopabilityEnergy), nullptr);
  CutRun run;
  RunCut(run, sphere);
  ExpectFullContract(run, sphere);
  vtkPolyData* cut = run.Cut;
  // The energy was computed (a sphere is nowhere developable: punctures, so a real cut).
  vtkDoubleArray* energy =
    vtkDoubleArray::SafeDownCast(cut->GetPointData()->GetArray(names::DevelopabilityEnergy));
  ASSERT_NE(energy, nullptr);
  EXPECT_EQ(energy->GetNumberOfTuples(), cut->GetNumberOfPoints());
  EXPECT_GT(energy->GetRange()[1], 1e-3);
  ASSERT_NE(cut->GetPointData()->GetArray(names::RulingDirection), nullptr);
  EXPECT_EQ(cut->GetPointData()->GetArray(names::RulingDirection)->GetNumberOfComponents(), 3);
  EXPECT_GT(FieldValue(cut, names::NumberOfPunctures), 0);
  EXPECT_GT(cut->GetNumberOfPoints(), sphere->GetNumberOfPoints());
  EXPECT_GT(FieldValue(cut, names::SeamLength), 0.0);
  EXPECT_GT(run.Seams->GetNumberOfLines(), 0);
  // Array types of SPEC §4.
  EXPECT_NE(vtkIntArray::SafeDownCast(cut->GetCellData()->GetArray(names::PatchId)), nullptr);
  EXPECT_NE(
    vtkIntArray::SafeDownCast(cut->GetFieldData()->GetArray(names::NumberOfPieces)), nullptr);
  EXPECT_NE(
    vtkDoubleArray::SafeDownCast(cut->GetFieldData()->GetArray(names::SeamLength)), nullptr);
  EXPECT_NE(
    vtkIntArray::SafeDownCast(run.Seams->GetFieldData()->GetArray(names::NumberOfPieces)), nullptr);
  // The sphere is one closed component: in Punctures mode one piece (in Seams mode, the default,
  // the seam curves through its curved points may enclose patches of their own).
  EXPECT_GE(FieldValue(cut, names::NumberOfPieces), 1);
  CutRun punctures;
  RunCut(punctures, sphere, [](vtkDevelopabilitySeamCutFilter* f) { f->SetCutModeToPunctures(); });
  ExpectFullContract(punctures, sphere);
  EXPECT_EQ(FieldValue(punctures.Cut, names::NumberOfPieces), 1);

  // The same energies computed by the cut for every energy type give disks too.
  for (int type = 1; type <= 5; ++type)
  {
    CutRun other;
    RunCut(other, sphere, [type](vtkDevelopabilitySeamCutFilter* f) { f->SetEnergyType(type); });
    ExpectPiecesAreDisks(other.Cut);
  }
}

TEST(DevelopabilitySeamCutFilter, TorusPiecesAreDisks)
{
  // Genus 1: the cut must also open the two handle loops.
  vtkSmartPointer<vtkPolyData> torus = MakeTorus();
  CutRun run;
  RunCut(run, torus);
  ExpectFullContract(run, torus);
  CutRun punctures; // one piece in Punctures mode (Seams mode may cut patches apart)
  RunCut(punctures, torus, [](vtkDevelopabilitySeamCutFilter* f) { f->SetCutModeToPunctures(); });
  ExpectFullContract(punctures, torus);
  EXPECT_EQ(FieldValue(punctures.Cut, names::NumberOfPieces), 1);
}

TEST(DevelopabilitySeamCutFilter, SeamsModeCutsTheCreaseOfACylinderConeAssembly)
{
  // A cylinder and a cone frustum meeting at a crease: Seams cuts the crease circle in full, two
  // pieces, both flat inside (PieceCurvature 0); Punctures leaves them joined.
  // 24 segments; rows 0 … 6 on the cylinder (radius 1, z up to 1.5), rows 7 … 11 on the cone
  // (radius to 0.4 over z 1.5 … 2.5); quads split into two triangles, open at both ends.
  const int segments = 24, rows = 11, creaseRow = 6;
  std::vector<std::array<double, 3>> points;
  for (int j = 0; j <= rows; ++j)
  {
    const double s = j <= creaseRow ? 0.0 : static_cast<double>(j - creaseRow) / (rows - creaseRow);
    const double r = 1.0 - 0.6 * s;
    const double z = j <= creaseRow ? 1.5 * j / creaseRow : 1.5 + s;
    for (int i = 0; i < segments; ++i)
    {
      const double phi = 2.0 * M_PI * i / segments;
      points.push_back({ r * std::cos(phi), r * std::sin(phi), z });
    }
  }
  auto id = [segments](int i, int j)
  { return static_cast<vtkIdType>(j * segments + (i + segments) % segments); };
  std::vector<std::vector<vtkIdType>> triangles;
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < segments; ++i)
    {
      triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  vtkSmartPointer<vtkPolyData> mesh = MakePolyData(points, triangles);
  CutRun run;
  RunCut(run, mesh);
  ExpectFullContract(run, mesh);
  EXPECT_EQ(run.Filter->GetCutMode(), vtkDevelopabilitySeamCutFilter::SEAMS);
  EXPECT_EQ(FieldValue(run.Cut, names::NumberOfPieces), 2);
  vtkDoubleArray* curvature =
    vtkDoubleArray::SafeDownCast(run.Cut->GetFieldData()->GetArray(names::PieceCurvature));
  ASSERT_NE(curvature, nullptr);
  ASSERT_EQ(curvature->GetNumberOfTuples(), 2);
  // (Points in single precision: the flat vertices' angle sums are 2π to about 1e-6.)
  EXPECT_LT(curvature->GetValue(0), 1e-4);
  EXPECT_LT(curvature->GetValue(1), 1e-4);
  CutRun punctures;
  RunCut(punctures, mesh, [](vtkDevelopabilitySeamCutFilter* f) { f->SetCutModeToPunctures(); });
  ExpectFullContract(punctures, mesh);
  EXPECT_EQ(FieldValue(punctures.Cut, names::NumberOfPieces), 1);
  EXPECT_STREQ(vtkDevelopabilitySeamCutFilter::GetCutModeName(1), "Punctures");
  EXPECT_EQ(vtkDevelopabilitySeamCutFilter::GetCutModeFromName("Seams"), 0);
  EXPECT_EQ(vtkDevelopabilitySeamCutFilter::GetCutModeFromName("seams"), -1);
}

TEST(DevelopabilitySeamCutFilter, GivenEnergyPuncturesLieOnTheCut)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(16);
  vtkNew<vtkDoubleArray> energy;
  energy->SetName(names::DevelopabilityEnergy);
  energy->SetNumberOfTuples(sphere->GetNumberOfPoints());
  energy->Fill(0.0);
  // Away from the poles (points 0 and 1 of vtkSphereSource) and from one another.
  const std::vector<vtkIdType> punctures = { 20, 75, 130, 180 };
  for (const vtkIdType p : punctures)
  {
    energy->SetValue(p, 1.0);
  }
  sphere->GetPointData()->AddArray(energy);
  // The sphere's vertices have angle defects above the default AngleDefectThreshold: test the
  // energy criterion alone here.
  CutRun run;
  RunCut(run, sphere, [](vtkDevelopabilitySeamCutFilter* f) { f->SetAngleDefectThreshold(1e9); });
  ExpectFullContract(run, sphere);
  EXPECT_EQ(FieldValue(run.Cut, names::NumberOfPunctures), static_cast<double>(punctures.size()));
  const std::set<vtkIdType> boundary = BoundaryPoints(run.Cut);
  for (const vtkIdType p : punctures)
  {
    bool onCut = false;
    for (const vtkIdType q : boundary)
    {
      onCut = onCut || OriginalId(run.Cut, q) == p;
    }
    EXPECT_TRUE(onCut) << "puncture " << p << " is not on the cut";
  }
  // The given energy is carried over, not recomputed.
  vtkDataArray* carried = run.Cut->GetPointData()->GetArray(names::DevelopabilityEnergy);
  ASSERT_NE(carried, nullptr);
  for (vtkIdType q = 0; q < run.Cut->GetNumberOfPoints(); ++q)
  {
    EXPECT_EQ(carried->GetComponent(q, 0), energy->GetValue(OriginalId(run.Cut, q)));
  }
  // A threshold above every energy: no punctures; the closed sphere is still cut (from its
  // vertex of largest energy) into one disk.
  CutRun high;
  RunCut(high, sphere,
    [](vtkDevelopabilitySeamCutFilter* f)
    {
      f->SetEnergyThreshold(2.0);
      f->SetAngleDefectThreshold(1e9);
    });
  ExpectFullContract(high, sphere);
  EXPECT_EQ(FieldValue(high.Cut, names::NumberOfPunctures), 0);
  // With the default AngleDefectThreshold every vertex of this coarse sphere is a cone point.
  CutRun cones;
  RunCut(cones, sphere, [](vtkDevelopabilitySeamCutFilter* f) { f->SetEnergyThreshold(2.0); });
  ExpectFullContract(cones, sphere);
  EXPECT_GT(FieldValue(cones.Cut, names::NumberOfPunctures), 0);
  EXPECT_LT(FieldValue(high.Cut, names::SeamLength), FieldValue(run.Cut, names::SeamLength));
}

TEST(DevelopabilitySeamCutFilter, InputArraysAreCarriedOver)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(12);
  vtkNew<vtkFloatArray> label;
  label->SetName("Label");
  for (vtkIdType p = 0; p < sphere->GetNumberOfPoints(); ++p)
  {
    label->InsertNextValue(static_cast<float>(p));
  }
  sphere->GetPointData()->AddArray(label);
  vtkNew<vtkIntArray> cellLabel;
  cellLabel->SetName("CellLabel");
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c)
  {
    cellLabel->InsertNextValue(static_cast<int>(1000 + c));
  }
  sphere->GetCellData()->AddArray(cellLabel);
  vtkNew<vtkStringArray> note;
  note->SetName("Note");
  note->InsertNextValue("kept");
  sphere->GetFieldData()->AddArray(note);

  CutRun run;
  RunCut(run, sphere);
  vtkPolyData* cut = run.Cut;
  vtkDataArray* mapped = cut->GetPointData()->GetArray("Label");
  ASSERT_NE(mapped, nullptr);
  ASSERT_EQ(mapped->GetNumberOfTuples(), cut->GetNumberOfPoints());
  for (vtkIdType q = 0; q < cut->GetNumberOfPoints(); ++q)
  {
    EXPECT_EQ(mapped->GetComponent(q, 0), static_cast<double>(OriginalId(cut, q)));
  }
  // Cutting moves nothing: the point normals stay valid and are carried over too.
  vtkDataArray* normals = cut->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  for (vtkIdType q = 0; q < cut->GetNumberOfPoints(); ++q)
  {
    const vtkIdType p = OriginalId(cut, q);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(
        normals->GetComponent(q, c), sphere->GetPointData()->GetNormals()->GetComponent(p, c));
    }
  }
  vtkDataArray* cellMapped = cut->GetCellData()->GetArray("CellLabel");
  ASSERT_NE(cellMapped, nullptr);
  ASSERT_EQ(cellMapped->GetNumberOfTuples(), cut->GetNumberOfCells());
  for (vtkIdType c = 0; c < cut->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(cellMapped->GetComponent(c, 0), 1000.0 + c);
  }
  vtkStringArray* passed =
    vtkStringArray::SafeDownCast(cut->GetFieldData()->GetAbstractArray("Note"));
  ASSERT_NE(passed, nullptr);
  EXPECT_EQ(passed->GetValue(0), "kept");
  // The seams carry the input's point arrays at their points too.
  vtkDataArray* seamLabel = run.Seams->GetPointData()->GetArray("Label");
  ASSERT_NE(seamLabel, nullptr);
  for (vtkIdType q = 0; q < run.Seams->GetNumberOfPoints(); ++q)
  {
    EXPECT_EQ(seamLabel->GetComponent(q, 0), static_cast<double>(OriginalId(run.Seams, q)));
  }
}

TEST(DevelopabilitySeamCutFilter, TwoComponentsAreCutSeparately)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(10);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(sphere);
  append->AddInputData(Translated(MakeTorus(), 3.0));
  append->Update();
  vtkPolyData* both = append->GetOutput();
  CutRun run; // Punctures mode: one piece per component (Seams mode may cut patches apart)
  RunCut(run, both, [](vtkDevelopabilitySeamCutFilter* f) { f->SetCutModeToPunctures(); });
  ExpectFullContract(run, both);
  EXPECT_EQ(FieldValue(run.Cut, names::NumberOfPieces), 2);
  // No piece spans both components (the sphere's points come first).
  vtkIntArray* patchId =
    vtkIntArray::SafeDownCast(run.Cut->GetCellData()->GetArray(names::PatchId));
  std::map<int, std::set<bool>> componentsOfPiece;
  const auto faces = Cells(run.Cut->GetPolys());
  for (size_t f = 0; f < faces.size(); ++f)
  {
    componentsOfPiece[patchId->GetValue(static_cast<vtkIdType>(f))].insert(
      OriginalId(run.Cut, faces[f][0]) >= sphere->GetNumberOfPoints());
  }
  for (const auto& piece : componentsOfPiece)
  {
    EXPECT_EQ(piece.second.size(), 1u) << "piece " << piece.first;
  }
}

TEST(DevelopabilitySeamCutFilter, FlatQuadsNeedNoCut)
{
  // A flat open sheet is already a disk with zero energy: nothing to cut.
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 3);
  plane->Update();
  CutRun run;
  MessageObserver messages(run.Filter);
  run.Filter->SetInputConnection(plane->GetOutputPort());
  ASSERT_EQ(run.Filter->GetExecutive()->Update(), 1);
  ASSERT_TRUE(messages.Errors.empty());
  vtkPolyData* cut = run.Filter->GetOutput(0);
  EXPECT_EQ(cut->GetNumberOfPoints(), 20);
  EXPECT_EQ(cut->GetNumberOfPolys(), 24);
  EXPECT_EQ(FieldValue(cut, names::NumberOfPieces), 1);
  EXPECT_EQ(FieldValue(cut, names::SeamLength), 0.0);
  EXPECT_EQ(run.Filter->GetOutput(1)->GetNumberOfLines(), 0);
  ExpectPiecesAreDisks(cut);
}

TEST(DevelopabilitySeamCutFilter, MergesCoincidentPoints)
{
  // A square split into two triangles with point 2 duplicated as point 4 (as OBJ readers do).
  auto split = MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 1, 1, 0 } },
    { { 0, 1, 2 }, { 0, 4, 3 } });
  CutRun run;
  RunCut(run, split);
  EXPECT_EQ(run.Cut->GetNumberOfPoints(), 4);
  for (vtkIdType q = 0; q < 4; ++q)
  {
    EXPECT_NE(OriginalId(run.Cut, q), 4);
  }
  ExpectPiecesAreDisks(run.Cut);

  vtkNew<vtkDevelopabilitySeamCutFilter> unmerged;
  MessageObserver messages(unmerged);
  unmerged->SetInputData(split);
  unmerged->MergeCoincidentPointsOff();
  EXPECT_EQ(unmerged->GetExecutive()->Update(), 0);
  EXPECT_TRUE(messages.ErrorContains("1 non-manifold vertex (MergeCoincidentPoints is off)"))
    << (messages.Errors.empty() ? "" : messages.Errors[0]);
}

TEST(DevelopabilitySeamCutFilter, NonManifoldInputIsAnError)
{
  // Three triangles on edge (0, 1).
  auto fin = MakePolyData({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },
    { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } });
  vtkNew<vtkDevelopabilitySeamCutFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(fin);
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  EXPECT_TRUE(messages.ErrorContains("1 non-manifold edge"))
    << (messages.Errors.empty() ? "" : messages.Errors[0]);
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetOutput(1)->GetNumberOfPoints(), 0);
}

TEST(DevelopabilitySeamCutFilter, BadEnergyArraysAndWeightsAreErrors)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(8);
  vtkNew<vtkDoubleArray> energy;
  energy->SetName(names::DevelopabilityEnergy);
  energy->SetNumberOfComponents(2);
  energy->SetNumberOfTuples(sphere->GetNumberOfPoints());
  energy->Fill(0.0);
  sphere->GetPointData()->AddArray(energy);
  vtkNew<vtkDevelopabilitySeamCutFilter> filter;
  MessageObserver messages(filter);
  filter->SetInputData(sphere);
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  EXPECT_TRUE(messages.ErrorContains("'DevelopabilityEnergy' has 2 components, expected 1"))
    << (messages.Errors.empty() ? "" : messages.Errors[0]);

  // A NaN energy: the Core rejects it, the filter reports it.
  vtkNew<vtkDoubleArray> nanEnergy;
  nanEnergy->SetName(names::DevelopabilityEnergy);
  nanEnergy->SetNumberOfTuples(sphere->GetNumberOfPoints());
  nanEnergy->Fill(0.0);
  nanEnergy->SetValue(5, std::numeric_limits<double>::quiet_NaN());
  sphere->GetPointData()->AddArray(nanEnergy); // replaces the 2-component array
  messages.Errors.clear();
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  EXPECT_TRUE(messages.ErrorContains("'DevelopabilityEnergy' has NaN/Inf values at 1 point"))
    << (messages.Errors.empty() ? "" : messages.Errors[0]);
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfPoints(), 0);

  // Both weights 0.
  nanEnergy->SetValue(5, 0.0);
  nanEnergy->Modified();
  filter->SetLengthWeight(0.0);
  filter->SetRulingWeight(0.0);
  messages.Errors.clear();
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  EXPECT_FALSE(messages.Errors.empty());
  filter->SetLengthWeight(1.0);
  messages.Errors.clear();
  EXPECT_EQ(filter->GetExecutive()->Update(), 1);
  EXPECT_TRUE(messages.Errors.empty());
}

TEST(DevelopabilitySeamCutFilter, ProgressAndAbort)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(12);
  std::vector<double> fractions;
  vtkNew<vtkCallbackCommand> record;
  record->SetClientData(&fractions);
  record->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData)
    { static_cast<std::vector<double>*>(clientData)->push_back(*static_cast<double*>(callData)); });
  CutRun run;
  run.Filter->AddObserver(vtkCommand::ProgressEvent, record);
  RunCut(run, sphere);
  ASSERT_FALSE(fractions.empty());
  EXPECT_EQ(fractions.front(), 0.0);
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));

  // Aborting (here at the first progress event) gives empty outputs and a warning, no error.
  vtkNew<vtkDevelopabilitySeamCutFilter> filter;
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  MessageObserver messages(filter);
  filter->SetInputData(sphere);
  filter->Update();
  EXPECT_TRUE(messages.Errors.empty());
  ASSERT_EQ(messages.Warnings.size(), 1u);
  EXPECT_NE(messages.Warnings[0].find("aborted before cutting"), std::string::npos);
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfCells(), 0);
  EXPECT_EQ(filter->GetOutput(1)->GetNumberOfCells(), 0);
}

// Abort during the cut itself (the Core polls between its stages): a warning, empty outputs, no
// error; without an abort the progress rises through the cut's share to the end.
TEST(DevelopabilitySeamCutFilter, AbortDuringTheCutEmptiesTheOutputs)
{
  const vtkSmartPointer<vtkPolyData> sphere = FilterTest::MakeSphere(16);
  {
    vtkNew<vtkDevelopabilitySeamCutFilter> cut;
    std::vector<double> fractions;
    vtkNew<vtkCallbackCommand> record;
    record->SetClientData(&fractions);
    record->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData)
      { static_cast<std::vector<double>*>(clientData)->push_back(*static_cast<double*>(callData)); });
    cut->AddObserver(vtkCommand::ProgressEvent, record);
    cut->SetInputData(sphere);
    cut->Update();
    const auto insideTheCut = std::count_if(
      fractions.begin(), fractions.end(), [](double f) { return f > 0.4 && f < 0.9; });
    EXPECT_GE(insideTheCut, 5) << "the Core's stages report their progress";
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    EXPECT_GT(cut->GetOutput(0)->GetNumberOfPoints(), 0);
  }
  vtkNew<vtkDevelopabilitySeamCutFilter> cut;
  FilterTest::MessageObserver messages(cut);
  vtkNew<vtkCallbackCommand> abortInsideTheCut;
  abortInsideTheCut->SetCallback(
    [](vtkObject* caller, unsigned long, void*, void* callData)
    {
      if (*static_cast<double*>(callData) > 0.5)
      {
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
      }
    });
  cut->AddObserver(vtkCommand::ProgressEvent, abortInsideTheCut);
  cut->SetInputData(sphere);
  cut->Update();
  EXPECT_TRUE(messages.Errors.empty());
  ASSERT_EQ(messages.Warnings.size(), 1u);
  EXPECT_NE(messages.Warnings[0].find("Developability Seam Cut aborted: the outputs are empty."),
    std::string::npos)
    << messages.Warnings[0];
  EXPECT_EQ(cut->GetOutput(0)->GetNumberOfPoints(), 0);
  EXPECT_EQ(cut->GetOutput(1)->GetNumberOfPoints(), 0);
}
