// Reading and writing the files of the `developability` commands: input meshes checked before
// VTK's readers see them, outputs made in memory and written all or nothing.

#include "CommandLine.h"

#include "developability/io/MeshFileCheck.h"
#include "developability/io/OutputFile.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace developability::cli
{

template <class Reader>
vtkSmartPointer<Reader> makeReader(const std::string& path)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

vtkSmartPointer<vtkPolyData> readSurface(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  if (!file.good())
  {
    throw RunError{ "cannot open input file '" + path + "'" };
  }
  const std::string extension = lowerExtension(path);
  // PLY, STL and OBJ files are checked before VTK's readers trust their counts and indices.
  if (extension == ".ply" || extension == ".stl" || extension == ".obj")
  {
    std::string content;
    file.seekg(0, std::ios::end);
    const std::streamoff size = file.tellg();
    file.seekg(0, std::ios::beg);
    if (size < 0)
    {
      throw RunError{ "cannot read input file '" + path + "'" };
    }
    content.resize(static_cast<size_t>(size));
    if (!file.read(content.data(), size))
    {
      throw RunError{ "cannot read input file '" + path + "'" };
    }
    try
    {
      extension == ".ply"   ? developability::checkPlyFile(content, path)
        : extension == ".stl" ? developability::checkStlFile(content, path)
                              : developability::checkObjFile(content, path);
    }
    catch (const std::exception& error)
    {
      throw RunError{ error.what() };
    }
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".obj")
  {
    reader = makeReader<vtkOBJReader>(path);
  }
  else if (extension == ".ply")
  {
    reader = makeReader<vtkPLYReader>(path);
  }
  else if (extension == ".stl")
  {
    auto stl = makeReader<vtkSTLReader>(path);
    stl->MergingOff(); // the filter merges coincident points itself (stable order)
    reader = stl;
  }
  else if (extension == ".vtp")
  {
    reader = makeReader<vtkXMLPolyDataReader>(path);
  }
  else if (extension == ".vtk")
  {
    reader = makeReader<vtkPolyDataReader>(path);
  }
  else
  {
    throw RunError{ "unsupported input format '" + extension + "' of '" + path +
      "' (supported: .obj .ply .stl .vtp .vtk)" };
  }
  MessageCollector messages;
  messages.observe(reader, false);
  reader->Update();
  if (!messages.errors().empty())
  {
    throw RunError{ "cannot read '" + path + "': " + messages.errors().front() };
  }
  vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!surface || surface->GetNumberOfPoints() == 0)
  {
    throw RunError{ "'" + path + "' contains no surface mesh" };
  }
  if (surface->GetNumberOfPolys() + surface->GetNumberOfStrips() == 0)
  {
    throw RunError{ "'" + path + "' has " + std::to_string(surface->GetNumberOfPoints()) +
      " points but no polygons: every command needs a surface of triangles or polygons" };
  }
  return surface;
}

namespace
{

/// Runs @p writer (a vtkXMLPolyDataWriter) on @p surface into a string; its
/// failures are RunErrors naming @p path.
template <class Writer>
std::string writeToString(Writer* writer, vtkPolyData* surface, const std::string& path)
{
  writer->WriteToOutputStringOn();
  writer->SetInputData(surface);
  MessageCollector messages;
  messages.observe(writer, false);
  const int ok = writer->Write();
  if (!ok || !messages.errors().empty())
  {
    throw RunError{ "cannot write '" + path + "'" +
      (messages.errors().empty() ? std::string() : ": " + messages.errors().front()) };
  }
  return writer->GetOutputString();
}

/// @p surface as Wavefront OBJ text: its points (round-trip precision), texture coordinates and
/// normals when it has them, its polygons and lines (1-based indices).
std::string objText(vtkPolyData* surface)
{
  std::ostringstream text;
  text.precision(17);
  text << "# written by developability\n";
  const vtkIdType points = surface->GetNumberOfPoints();
  for (vtkIdType i = 0; i < points; ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    text << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  vtkDataArray* textureCoordinates = surface->GetPointData()->GetTCoords();
  if (textureCoordinates && textureCoordinates->GetNumberOfComponents() < 2)
  {
    textureCoordinates = nullptr;
  }
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  for (vtkIdType i = 0; textureCoordinates && i < points; ++i)
  {
    text << "vt " << textureCoordinates->GetComponent(i, 0) << " "
         << textureCoordinates->GetComponent(i, 1) << "\n";
  }
  for (vtkIdType i = 0; normals && i < points; ++i)
  {
    const double* n = normals->GetTuple3(i);
    text << "vn " << n[0] << " " << n[1] << " " << n[2] << "\n";
  }
  auto corner = [&](vtkIdType id)
  {
    const std::string index = std::to_string(id + 1);
    return normals ? index + "/" + (textureCoordinates ? index : "") + "/" + index
      : textureCoordinates ? index + "/" + index
                           : index;
  };
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    text << "f";
    for (vtkIdType k = 0; k < count; ++k)
    {
      text << " " << corner(ids[k]);
    }
    text << "\n";
  }
  vtkCellArray* lines = surface->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(count, ids);)
  {
    text << "l";
    for (vtkIdType k = 0; k < count; ++k)
    {
      text << " " << ids[k] + 1;
    }
    text << "\n";
  }
  return text.str();
}

/// Appends the little-endian bytes of @p value to @p bytes.
/// Whether this machine stores numbers little-endian.
bool littleEndianHost()
{
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

template <class T>
void appendLittleEndian(std::string& bytes, T value)
{
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (!littleEndianHost())
  {
    std::reverse(raw, raw + sizeof(T));
  }
  bytes.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

/// @p surface as binary little-endian PLY: its points (float x y z, as VTK's PLY writer), normals
/// (nx ny nz) and texture coordinates (u v) when it has them, and its polygons. A polygon of more
/// than 255 corners (a PLY list count is one byte here) is a RunError naming @p path.
std::string plyBytes(vtkPolyData* surface, const std::string& path)
{
  const vtkIdType points = surface->GetNumberOfPoints();
  vtkDataArray* textureCoordinates = surface->GetPointData()->GetTCoords();
  if (textureCoordinates && textureCoordinates->GetNumberOfComponents() < 2)
  {
    textureCoordinates = nullptr;
  }
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  vtkCellArray* polys = surface->GetPolys();
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\ncomment written by developability\n"
         << "element vertex " << points << "\nproperty float x\nproperty float y\n"
         << "property float z\n";
  if (normals)
  {
    header << "property float nx\nproperty float ny\nproperty float nz\n";
  }
  if (textureCoordinates)
  {
    header << "property float u\nproperty float v\n";
  }
  header << "element face " << polys->GetNumberOfCells()
         << "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string bytes = header.str();
  for (vtkIdType i = 0; i < points; ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    for (double x : p)
    {
      appendLittleEndian(bytes, static_cast<float>(x));
    }
    for (int c = 0; normals && c < 3; ++c)
    {
      appendLittleEndian(bytes, static_cast<float>(normals->GetComponent(i, c)));
    }
    for (int c = 0; textureCoordinates && c < 2; ++c)
    {
      appendLittleEndian(bytes, static_cast<float>(textureCoordinates->GetComponent(i, c)));
    }
  }
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
  {
    if (count > 255)
    {
      throw RunError{ "cannot write '" + path + "': a polygon has " + std::to_string(count) +
        " corners, more than PLY's 255 here (write .vtp)" };
    }
    bytes.push_back(static_cast<char>(static_cast<unsigned char>(count)));
    for (vtkIdType k = 0; k < count; ++k)
    {
      appendLittleEndian(bytes, static_cast<std::int32_t>(ids[k]));
    }
  }
  return bytes;
}

/// Writes @p bytes to @p path all or nothing (developability::writeFileAtomically); failures are
/// RunErrors.
void writeBytes(const std::string& path, const std::string& bytes)
{
  try
  {
    developability::writeFileAtomically(path, bytes);
  }
  catch (const std::exception& error)
  {
    throw RunError{ error.what() };
  }
}

} // namespace

void writeSurface(vtkPolyData* surface, const std::string& path)
{
  // The file is made in memory first and written all or nothing: VTK's writers neither report a
  // full disk nor remove what they wrote before it (the XML writer even crashes on one).
  const std::string extension = lowerExtension(path);
  std::string bytes;
  if (extension == ".vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    // Inline base64 rather than the default appended block: Debian 12's expat (2.5.0+deb12u5,
    // with reparse deferral) makes VTK's XML readers fail on appended data of more than a few kB.
    writer->SetDataModeToBinary();
    bytes = writeToString(writer.Get(), surface, path);
  }
  else if (extension == ".obj")
  {
    bytes = objText(surface);
  }
  else if (extension == ".ply")
  {
    bytes = plyBytes(surface, path);
  }
  else
  {
    throw RunError{ "unsupported output format '" + extension + "' of '" + path +
      "' (supported: .vtp .obj .ply)" };
  }
  writeBytes(path, bytes);
}

/// Writes @p text to @p path; a file that cannot be written is a RunError.
void writeTextFile(const std::string& path, const std::string& text)
{
  writeBytes(path, text);
}

} // namespace developability::cli
