#include "pattern/DxfWriter.h"
#include "pattern/Units.h"

#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>

namespace developability
{
namespace pattern
{

namespace
{

/// Group codes and values, one per line as DXF wants them, numbers with '.' decimals whatever
/// the global locale; entity handles counted from the first free one.
class DxfStream
{
public:
  explicit DxfStream(std::ostream& out)
    : out_(out)
  {
  }

  void text(int code, const std::string& value) { out_ << code << "\n" << value << "\n"; }
  void integer(int code, long long value) { out_ << code << "\n" << value << "\n"; }
  void real(int code, double value)
  {
    if (std::abs(value) < 1e-300)
    {
      value = 0.0;
    }
    std::ostringstream number;
    number.imbue(std::locale::classic());
    number << std::setprecision(15) << value;
    text(code, number.str());
  }
  void handle(int code, unsigned value)
  {
    std::ostringstream hex;
    hex << std::uppercase << std::hex << value;
    text(code, hex.str());
  }
  /// A new handle for an entity or object.
  unsigned next() { return nextHandle_++; }
  unsigned peek() const { return nextHandle_; }

private:
  std::ostream& out_;
  unsigned nextHandle_ = 0x100; // below: the fixed handles of the tables and blocks
};

// Fixed handles of the document's structure.
constexpr unsigned vportTable = 0x8, ltypeTable = 0x5, layerTable = 0x2, styleTable = 0x3,
                   viewTable = 0x6, ucsTable = 0x7, appidTable = 0x9, dimstyleTable = 0xA,
                   blockRecordTable = 0x1, rootDictionary = 0xC, groupDictionary = 0xD,
                   vportActive = 0x20, ltypeByBlock = 0x14, ltypeByLayer = 0x15,
                   ltypeContinuous = 0x16, styleStandard = 0x11, appidAcad = 0x12,
                   modelSpaceRecord = 0x1F, paperSpaceRecord = 0x1B, modelSpaceBlock = 0x21,
                   modelSpaceEnd = 0x22, paperSpaceBlock = 0x1C, paperSpaceEnd = 0x1D,
                   firstLayer = 0x30;

struct Layer
{
  const char* name;
  int colour; // AutoCAD colour index
};
// 0 first (every drawing has it), then the pattern's layers.
constexpr Layer layers[] = { { "0", 7 }, { "CUT", 7 }, { "SCORE", 3 }, { "TAB", 8 },
  { "LABEL", 1 } };

void beginTable(DxfStream& dxf, const char* name, unsigned handle, int entries)
{
  dxf.text(0, "TABLE");
  dxf.text(2, name);
  dxf.handle(5, handle);
  dxf.handle(330, 0);
  dxf.text(100, "AcDbSymbolTable");
  dxf.integer(70, entries);
}

void beginRecord(DxfStream& dxf, const char* type, unsigned handle, unsigned table,
  const char* subclass, const std::string& name)
{
  dxf.text(0, type);
  dxf.handle(5, handle);
  dxf.handle(330, table);
  dxf.text(100, "AcDbSymbolTableRecord");
  dxf.text(100, subclass);
  dxf.text(2, name);
  dxf.integer(70, 0);
}

void writeHeader(DxfStream& dxf, const CuttingPattern& pattern,
  const CuttingPatternOptions& options, unsigned handleSeed)
{
  dxf.text(0, "SECTION");
  dxf.text(2, "HEADER");
  dxf.text(9, "$ACADVER");
  dxf.text(1, "AC1015");
  dxf.text(9, "$HANDSEED");
  dxf.handle(5, handleSeed);
  dxf.text(9, "$INSUNITS");
  dxf.integer(70, findPatternUnit(options.units)->dxfInsertionUnits);
  dxf.text(9, "$MEASUREMENT");
  dxf.integer(70, options.units == "in" ? 0 : 1);
  dxf.text(9, "$EXTMIN");
  dxf.real(10, pattern.drawingLo[0] * pattern.scale);
  dxf.real(20, pattern.drawingLo[1] * pattern.scale);
  dxf.real(30, 0.0);
  dxf.text(9, "$EXTMAX");
  dxf.real(10, pattern.drawingHi[0] * pattern.scale);
  dxf.real(20, pattern.drawingHi[1] * pattern.scale);
  dxf.real(30, 0.0);
  dxf.text(0, "ENDSEC");
  dxf.text(0, "SECTION");
  dxf.text(2, "CLASSES");
  dxf.text(0, "ENDSEC");
}

void writeTables(DxfStream& dxf)
{
  dxf.text(0, "SECTION");
  dxf.text(2, "TABLES");

  beginTable(dxf, "VPORT", vportTable, 1);
  beginRecord(dxf, "VPORT", vportActive, vportTable, "AcDbViewportTableRecord", "*Active");
  dxf.text(0, "ENDTAB");

  beginTable(dxf, "LTYPE", ltypeTable, 3);
  const std::pair<unsigned, const char*> linetypes[] = { { ltypeByBlock, "ByBlock" },
    { ltypeByLayer, "ByLayer" }, { ltypeContinuous, "Continuous" } };
  for (const auto& [handle, name] : linetypes)
  {
    beginRecord(dxf, "LTYPE", handle, ltypeTable, "AcDbLinetypeTableRecord", name);
    dxf.text(3, handle == ltypeContinuous ? "Solid line" : "");
    dxf.integer(72, 65);
    dxf.integer(73, 0);
    dxf.real(40, 0.0);
  }
  dxf.text(0, "ENDTAB");

  beginTable(dxf, "LAYER", layerTable, static_cast<int>(std::size(layers)));
  unsigned layerHandle = firstLayer;
  for (const Layer& layer : layers)
  {
    beginRecord(dxf, "LAYER", layerHandle++, layerTable, "AcDbLayerTableRecord", layer.name);
    dxf.integer(62, layer.colour);
    dxf.text(6, "Continuous");
  }
  dxf.text(0, "ENDTAB");

  beginTable(dxf, "STYLE", styleTable, 1);
  beginRecord(dxf, "STYLE", styleStandard, styleTable, "AcDbTextStyleTableRecord", "Standard");
  dxf.real(40, 0.0);
  dxf.real(41, 1.0);
  dxf.real(50, 0.0);
  dxf.integer(71, 0);
  dxf.real(42, 1.0);
  dxf.text(3, "txt");
  dxf.text(4, "");
  dxf.text(0, "ENDTAB");

  beginTable(dxf, "VIEW", viewTable, 0);
  dxf.text(0, "ENDTAB");
  beginTable(dxf, "UCS", ucsTable, 0);
  dxf.text(0, "ENDTAB");

  beginTable(dxf, "APPID", appidTable, 1);
  beginRecord(dxf, "APPID", appidAcad, appidTable, "AcDbRegAppTableRecord", "ACAD");
  dxf.text(0, "ENDTAB");

  beginTable(dxf, "DIMSTYLE", dimstyleTable, 0);
  dxf.text(100, "AcDbDimStyleTable");
  dxf.text(0, "ENDTAB");

  beginTable(dxf, "BLOCK_RECORD", blockRecordTable, 2);
  beginRecord(dxf, "BLOCK_RECORD", modelSpaceRecord, blockRecordTable, "AcDbBlockTableRecord",
    "*Model_Space");
  beginRecord(dxf, "BLOCK_RECORD", paperSpaceRecord, blockRecordTable, "AcDbBlockTableRecord",
    "*Paper_Space");
  dxf.text(0, "ENDTAB");

  dxf.text(0, "ENDSEC");
}

void writeBlock(
  DxfStream& dxf, const char* name, unsigned record, unsigned begin, unsigned end, bool paperSpace)
{
  const auto head = [&](const char* type, unsigned handle, const char* subclass)
  {
    dxf.text(0, type);
    dxf.handle(5, handle);
    dxf.handle(330, record);
    dxf.text(100, "AcDbEntity");
    if (paperSpace)
    {
      dxf.integer(67, 1);
    }
    dxf.text(8, "0");
    dxf.text(100, subclass);
  };
  head("BLOCK", begin, "AcDbBlockBegin");
  dxf.text(2, name);
  dxf.integer(70, 0);
  dxf.real(10, 0.0);
  dxf.real(20, 0.0);
  dxf.real(30, 0.0);
  dxf.text(3, name);
  dxf.text(1, "");
  head("ENDBLK", end, "AcDbBlockEnd");
}

void writeBlocks(DxfStream& dxf)
{
  dxf.text(0, "SECTION");
  dxf.text(2, "BLOCKS");
  writeBlock(dxf, "*Model_Space", modelSpaceRecord, modelSpaceBlock, modelSpaceEnd, false);
  writeBlock(dxf, "*Paper_Space", paperSpaceRecord, paperSpaceBlock, paperSpaceEnd, true);
  dxf.text(0, "ENDSEC");
}

/// The start of an entity of model space on @p layer.
void beginEntity(DxfStream& dxf, const char* type, const char* layer, const char* subclass)
{
  dxf.text(0, type);
  dxf.handle(5, dxf.next());
  dxf.handle(330, modelSpaceRecord);
  dxf.text(100, "AcDbEntity");
  dxf.text(8, layer);
  dxf.text(100, subclass);
}

/// A closed LWPOLYLINE through @p points (in layout units, drawn at @p scale).
void closedPolyline(
  DxfStream& dxf, const char* layer, const std::vector<Point>& points, double scale)
{
  beginEntity(dxf, "LWPOLYLINE", layer, "AcDbPolyline");
  dxf.integer(90, static_cast<long long>(points.size()));
  dxf.integer(70, 1);
  for (const Point& p : points)
  {
    dxf.real(10, p[0] * scale);
    dxf.real(20, p[1] * scale);
  }
}

/// A TEXT on @p at (layout units), @p height and @p degrees (counter-clockwise) drawn, centred
/// on it or (@p left) starting there, vertically centred.
void centredText(DxfStream& dxf, const std::string& value, const Point& at, double height,
  double degrees, double scale, bool left = false)
{
  beginEntity(dxf, "TEXT", "LABEL", "AcDbText");
  for (const int code : { 10, 11 })
  {
    dxf.real(code, at[0] * scale);
    dxf.real(code + 10, at[1] * scale);
    dxf.real(code + 20, 0.0);
    if (code == 10)
    {
      dxf.real(40, height * scale);
      dxf.text(1, value);
      dxf.real(50, degrees);
      dxf.text(7, "Standard");
      dxf.integer(72, left ? 0 : 1); // horizontally centred (or left-aligned) …
    }
  }
  dxf.text(100, "AcDbText");
  dxf.integer(73, 2); // … and vertically: on the alignment point (11, 21)
}

void writeEntities(DxfStream& dxf, const CuttingPattern& pattern, const std::vector<Point>& uv,
  const CuttingPatternOptions& options, CuttingPatternSummary& summary)
{
  const double scale = pattern.scale;
  dxf.text(0, "SECTION");
  dxf.text(2, "ENTITIES");
  for (const GlueTab& tab : pattern.tabs)
  {
    closedPolyline(dxf, "TAB", tab.polygon(), scale);
  }
  for (int piece = 0; piece < pattern.pieces; ++piece)
  {
    if (pattern.loopsOfPiece[piece].empty())
    {
      continue;
    }
    for (const int l : pattern.loopsOfPiece[piece])
    {
      std::vector<Point> points;
      for (const int e : pattern.loops[l])
      {
        points.push_back(uv[pattern.edges[e].tail]);
      }
      closedPolyline(dxf, "CUT", points, scale);
      ++summary.boundaryLoops;
    }
    ++summary.outlines;
  }
  for (const ScoreLine& line : pattern.lines)
  {
    for (size_t k = 1; k < line.points.size(); ++k)
    {
      beginEntity(dxf, "LINE", "SCORE", "AcDbLine");
      dxf.real(10, line.points[k - 1][0] * scale);
      dxf.real(20, line.points[k - 1][1] * scale);
      dxf.real(30, 0.0);
      dxf.real(11, line.points[k][0] * scale);
      dxf.real(21, line.points[k][1] * scale);
      dxf.real(31, 0.0);
    }
  }
  if (options.labels)
  {
    for (int piece = 0; piece < pattern.pieces; ++piece)
    {
      if (!pattern.loopsOfPiece[piece].empty())
      {
        centredText(dxf, "P" + std::to_string(piece), pattern.labelPoint[piece],
          pattern.labelSize[piece], 0.0, scale);
      }
    }
    for (const SeamLabel& label : pattern.seamLabels)
    {
      // The SVG turns the label clockwise by label.angle (its y points down); DXF's y points up.
      centredText(
        dxf, "a" + std::to_string(label.label), label.at, label.size, -label.angle, scale);
    }
  }
  if (pattern.hasLegend)
  {
    // The scale bar (with its end ticks) and the legend's lines, left-aligned.
    const Legend& legend = pattern.legend;
    const auto line = [&](const Point& a, const Point& b)
    {
      beginEntity(dxf, "LINE", "LABEL", "AcDbLine");
      dxf.real(10, a[0] * scale);
      dxf.real(20, a[1] * scale);
      dxf.real(30, 0.0);
      dxf.real(11, b[0] * scale);
      dxf.real(21, b[1] * scale);
      dxf.real(31, 0.0);
    };
    line(legend.barFrom, legend.barTo);
    line(legend.barFrom, { legend.barFrom[0], legend.barFrom[1] + legend.tick });
    line(legend.barTo, { legend.barTo[0], legend.barTo[1] + legend.tick });
    centredText(dxf, legend.barText, legend.barTextAt, legend.textSize, 0.0, scale, true);
    for (size_t k = 0; k < legend.lines.size(); ++k)
    {
      centredText(dxf, legend.lines[k],
        { legend.firstLine[0], legend.firstLine[1] - static_cast<double>(k) * legend.lineSpacing },
        legend.textSize, 0.0, scale, true);
    }
  }
  dxf.text(0, "ENDSEC");
}

void writeObjects(DxfStream& dxf)
{
  dxf.text(0, "SECTION");
  dxf.text(2, "OBJECTS");
  dxf.text(0, "DICTIONARY");
  dxf.handle(5, rootDictionary);
  dxf.handle(330, 0);
  dxf.text(100, "AcDbDictionary");
  dxf.integer(281, 1);
  dxf.text(3, "ACAD_GROUP");
  dxf.handle(350, groupDictionary);
  dxf.text(0, "DICTIONARY");
  dxf.handle(5, groupDictionary);
  dxf.handle(330, rootDictionary);
  dxf.text(100, "AcDbDictionary");
  dxf.integer(281, 1);
  dxf.text(0, "ENDSEC");
}

} // namespace

CuttingPatternSummary writeDxf(const CuttingPattern& pattern, const std::vector<Point>& uv,
  const CuttingPatternOptions& options, std::ostream& out)
{
  CuttingPatternSummary summary = pattern.summary;
  // The entities first, into a buffer: the header's $HANDSEED is the first handle left free.
  std::ostringstream entities;
  DxfStream entityStream(entities);
  writeEntities(entityStream, pattern, uv, options, summary);
  DxfStream dxf(out);
  writeHeader(dxf, pattern, options, entityStream.peek());
  writeTables(dxf);
  writeBlocks(dxf);
  out << entities.str();
  writeObjects(dxf);
  dxf.text(0, "EOF");
  if (!out)
  {
    throw std::runtime_error("writing the cutting pattern failed");
  }
  return summary;
}

} // namespace pattern
} // namespace developability
