// Checks of PLY, STL and OBJ bytes before a reader trusts their counts (see MeshFileCheck.h).

#include "developability/io/MeshFileCheck.h"

#include "developability/Errors.h"

#include <cctype>
#include <climits>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace developability
{

namespace
{

[[noreturn]] void refuse(const std::string& name, const std::string& format, const std::string& why)
{
  throw InvalidInputError("'" + name + "' is not a valid " + format + " file: " + why);
}

/// The next line of @p bytes from @p position (without its "\n" or "\r\n"); advances @p position.
std::string_view nextLine(std::string_view bytes, size_t& position)
{
  const size_t end = bytes.find('\n', position);
  std::string_view line =
    bytes.substr(position, end == std::string_view::npos ? std::string_view::npos : end - position);
  position = end == std::string_view::npos ? bytes.size() : end + 1;
  if (!line.empty() && line.back() == '\r')
  {
    line.remove_suffix(1);
  }
  return line;
}

/// The whitespace-separated words of @p line.
std::vector<std::string_view> wordsOf(std::string_view line)
{
  std::vector<std::string_view> words;
  size_t k = 0;
  while (k < line.size())
  {
    while (k < line.size() && std::isspace(static_cast<unsigned char>(line[k])))
    {
      ++k;
    }
    const size_t start = k;
    while (k < line.size() && !std::isspace(static_cast<unsigned char>(line[k])))
    {
      ++k;
    }
    if (k > start)
    {
      words.push_back(line.substr(start, k - start));
    }
  }
  return words;
}

/// @p word as a decimal integer (an optional sign, then digits) that fits in int64; false when it
/// is not one.
bool parseInteger(std::string_view word, std::int64_t& value)
{
  size_t k = 0;
  const bool negative = !word.empty() && word[0] == '-';
  if (!word.empty() && (word[0] == '-' || word[0] == '+'))
  {
    k = 1;
  }
  if (k == word.size() || word.size() - k > 18)
  {
    return false;
  }
  std::int64_t result = 0;
  for (; k < word.size(); ++k)
  {
    if (word[k] < '0' || word[k] > '9')
    {
      return false;
    }
    result = 10 * result + (word[k] - '0');
  }
  value = negative ? -result : result;
  return true;
}

// --- PLY -------------------------------------------------------------------------------------

enum class PlyFormat
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

struct PlyType
{
  const char* name;
  const char* alias;
  int size;
  bool isInteger;
  bool isSigned;
};

const PlyType kPlyTypes[] = {
  { "char", "int8", 1, true, true },
  { "uchar", "uint8", 1, true, false },
  { "short", "int16", 2, true, true },
  { "ushort", "uint16", 2, true, false },
  { "int", "int32", 4, true, true },
  { "uint", "uint32", 4, true, false },
  { "float", "float32", 4, false, true },
  { "double", "float64", 8, false, true },
};

const PlyType* plyType(std::string_view word)
{
  for (const PlyType& type : kPlyTypes)
  {
    if (word == type.name || word == type.alias)
    {
      return &type;
    }
  }
  return nullptr;
}

struct PlyProperty
{
  std::string name;
  const PlyType* type = nullptr;  ///< the value's type (a list's items)
  const PlyType* count = nullptr; ///< a list's count type; null for a scalar
};

struct PlyElement
{
  std::string name;
  std::int64_t count = 0;
  std::vector<PlyProperty> properties;
};

/// The integer of type @p type at @p data in byte order @p format; false for a non-integer type.
std::int64_t readBinaryInteger(const unsigned char* data, const PlyType& type, PlyFormat format)
{
  unsigned char raw[8] = { 0 };
  for (int k = 0; k < type.size; ++k)
  {
    raw[k] = format == PlyFormat::BinaryLittleEndian ? data[k] : data[type.size - 1 - k];
  }
  std::uint64_t value = 0;
  for (int k = type.size - 1; k >= 0; --k)
  {
    value = (value << 8) | raw[k];
  }
  if (type.isSigned && type.size < 8 && (value >> (8 * type.size - 1)) != 0)
  {
    return static_cast<std::int64_t>(value) - (std::int64_t{ 1 } << (8 * type.size));
  }
  return static_cast<std::int64_t>(value);
}

bool isVertexIndexList(const PlyElement& element, const PlyProperty& property)
{
  return element.name == "face" && property.count &&
    (property.name == "vertex_indices" || property.name == "vertex_index");
}

} // namespace

void checkPlyFile(std::string_view bytes, const std::string& name)
{
  const std::string format = "PLY";
  size_t position = 0;
  if (nextLine(bytes, position) != "ply")
  {
    refuse(name, format, "it does not begin with the line \"ply\"");
  }
  PlyFormat encoding = PlyFormat::Ascii;
  bool formatSeen = false;
  bool ended = false;
  std::vector<PlyElement> elements;
  int lineNumber = 1;
  while (position < bytes.size())
  {
    const std::string_view line = nextLine(bytes, position);
    ++lineNumber;
    const std::vector<std::string_view> words = wordsOf(line);
    const std::string where = "header line " + std::to_string(lineNumber);
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info")
    {
      continue;
    }
    if (words[0] == "end_header")
    {
      ended = true;
      break;
    }
    if (words[0] == "format")
    {
      if (words.size() < 2)
      {
        refuse(name, format, where + ": a format line without its format");
      }
      formatSeen = true;
      if (words[1] == "ascii")
      {
        encoding = PlyFormat::Ascii;
      }
      else if (words[1] == "binary_little_endian")
      {
        encoding = PlyFormat::BinaryLittleEndian;
      }
      else if (words[1] == "binary_big_endian")
      {
        encoding = PlyFormat::BinaryBigEndian;
      }
      else
      {
        refuse(name, format, where + ": unknown format '" + std::string(words[1]) + "'");
      }
    }
    else if (words[0] == "element")
    {
      std::int64_t count = 0;
      if (words.size() < 3 || !parseInteger(words[2], count) || count < 0)
      {
        refuse(name, format, where + ": an element needs a name and a count of 0 or more");
      }
      if (count > INT_MAX)
      {
        refuse(name, format, where + ": element '" + std::string(words[1]) + "' claims " +
            std::string(words[2]) + " records, more than a reader can count (2147483647)");
      }
      elements.push_back({ std::string(words[1]), count, {} });
    }
    else if (words[0] == "property")
    {
      if (elements.empty())
      {
        refuse(name, format, where + ": a property before any element");
      }
      PlyProperty property;
      if (words.size() >= 2 && words[1] == "list")
      {
        if (words.size() < 5 || !plyType(words[2]) || !plyType(words[3]) ||
          !plyType(words[2])->isInteger)
        {
          refuse(name, format, where + ": a list property needs an integer count type, a type "
                                       "and a name");
        }
        property.count = plyType(words[2]);
        property.type = plyType(words[3]);
        property.name = std::string(words[4]);
      }
      else
      {
        if (words.size() < 3 || !plyType(words[1]))
        {
          refuse(name, format, where + ": a property needs a known type and a name");
        }
        property.type = plyType(words[1]);
        property.name = std::string(words[2]);
      }
      elements.back().properties.push_back(property);
    }
    else
    {
      refuse(name, format, where + ": unknown keyword '" + std::string(words[0]) + "'");
    }
  }
  if (!ended)
  {
    refuse(name, format, "its header has no end_header line");
  }
  if (!formatSeen)
  {
    refuse(name, format, "its header has no format line");
  }
  // What a mesh reader needs: a vertex element with scalar x, y and z, and faces (when there are)
  // with a list of vertex indices.
  std::int64_t vertexCount = 0;
  bool vertexSeen = false;
  for (const PlyElement& element : elements)
  {
    auto scalar = [&element](const char* property)
    {
      for (const PlyProperty& p : element.properties)
      {
        if (p.name == property && !p.count)
        {
          return true;
        }
      }
      return false;
    };
    if (element.name == "vertex")
    {
      vertexCount = element.count;
      vertexSeen = true;
      if (!scalar("x") || !scalar("y") || !scalar("z"))
      {
        refuse(name, format, "its vertex element lacks one of the scalar properties x, y, z");
      }
    }
    if (element.name == "face")
    {
      bool indices = false;
      for (const PlyProperty& p : element.properties)
      {
        indices = indices || isVertexIndexList(element, p);
      }
      if (!indices)
      {
        refuse(name, format, "its face element has no list vertex_indices");
      }
    }
  }
  if (!vertexSeen)
  {
    refuse(name, format, "it has no vertex element");
  }
  const size_t bodyStart = position;
  const std::int64_t body = static_cast<std::int64_t>(bytes.size() - bodyStart);
  // Each record's smallest size (ASCII: one character and a separator per value) against the
  // bytes left, before any record is looked at: no count may claim more than the file holds.
  std::int64_t needed = 0;
  for (const PlyElement& element : elements)
  {
    std::int64_t record = 0;
    for (const PlyProperty& property : element.properties)
    {
      record += encoding == PlyFormat::Ascii ? 2 : (property.count ? property.count->size : property.type->size);
    }
    needed += element.count * record;
    if (needed > body)
    {
      refuse(name, format, "element '" + element.name + "' claims " +
          std::to_string(element.count) + " records, which need at least " +
          std::to_string(needed) + " bytes after the header; the file has " +
          std::to_string(body));
    }
  }
  // Every record, list counts and vertex indices included.
  position = bodyStart;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  for (const PlyElement& element : elements)
  {
    for (std::int64_t r = 0; r < element.count; ++r)
    {
      const std::string where =
        element.name + " " + std::to_string(r) + " (0-based) of " + std::to_string(element.count);
      if (encoding == PlyFormat::Ascii)
      {
        if (position >= bytes.size())
        {
          refuse(name, format, "the file ends before " + where);
        }
        if (bytes.find('\n', position) == std::string_view::npos)
        {
          refuse(name, format, "the line of " + where + " has no line end (the file is cut short?)");
        }
        const std::vector<std::string_view> words = wordsOf(nextLine(bytes, position));
        size_t w = 0;
        for (const PlyProperty& property : element.properties)
        {
          std::int64_t items = 0;
          if (property.count)
          {
            if (w >= words.size() || !parseInteger(words[w], items) || items < 0)
            {
              refuse(name, format, where + ": its line lacks the count of list '" +
                  property.name + "'");
            }
            ++w;
          }
          else
          {
            items = 1;
          }
          if (items > static_cast<std::int64_t>(words.size() - w))
          {
            refuse(name, format, where + ": its line has fewer values than its properties need (" +
                property.name + ")");
          }
          for (std::int64_t k = 0; k < items; ++k, ++w)
          {
            std::int64_t index = 0;
            if (isVertexIndexList(element, property) &&
              (!parseInteger(words[w], index) || index < 0 || index >= vertexCount))
            {
              refuse(name, format, where + " names vertex " + std::string(words[w]) + "; there are " +
                  std::to_string(vertexCount));
            }
          }
        }
      }
      else
      {
        for (const PlyProperty& property : element.properties)
        {
          std::int64_t items = 1;
          if (property.count)
          {
            if (position + property.count->size > bytes.size())
            {
              refuse(name, format, "the file ends inside " + where);
            }
            items = readBinaryInteger(data + position, *property.count, encoding);
            position += property.count->size;
            if (items < 0 || items > static_cast<std::int64_t>(bytes.size() - position) /
                  property.type->size)
            {
              refuse(name, format, where + ": list '" + property.name + "' claims " +
                  std::to_string(items) + " values, past the end of the file");
            }
          }
          if (position + items * property.type->size > bytes.size())
          {
            refuse(name, format, "the file ends inside " + where);
          }
          if (isVertexIndexList(element, property))
          {
            if (!property.type->isInteger)
            {
              refuse(name, format, "the vertex indices of the faces are not integers");
            }
            for (std::int64_t k = 0; k < items; ++k)
            {
              const std::int64_t index =
                readBinaryInteger(data + position + k * property.type->size, *property.type, encoding);
              if (index < 0 || index >= vertexCount)
              {
                refuse(name, format, where + " names vertex " + std::to_string(index) +
                    "; there are " + std::to_string(vertexCount));
              }
            }
          }
          position += items * property.type->size;
        }
      }
    }
  }
}

// --- STL -------------------------------------------------------------------------------------

void checkStlFile(std::string_view bytes, const std::string& name)
{
  bool text = true;
  for (const char c : bytes)
  {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 127 || (u < 32 && !std::isspace(u)))
    {
      text = false;
      break;
    }
  }
  if (text && bytes.substr(0, 5) == "solid")
  {
    return; // ASCII: read line by line, nothing allocated ahead
  }
  const std::string format = "STL";
  if (bytes.size() < 84)
  {
    refuse(name, format, "a binary STL holds at least 84 bytes (header and triangle count); it has " +
        std::to_string(bytes.size()) + (text ? " (and as text it does not begin with \"solid\")" : ""));
  }
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint64_t count = std::uint64_t{ data[80] } | (std::uint64_t{ data[81] } << 8) |
    (std::uint64_t{ data[82] } << 16) | (std::uint64_t{ data[83] } << 24);
  const std::uint64_t needed = 84 + 50 * count;
  if (needed > bytes.size())
  {
    refuse(name, format, "as binary STL it claims " + std::to_string(count) +
        " triangles, which need " + std::to_string(needed) + " bytes; the file has " +
        std::to_string(bytes.size()) +
        (text ? " (and as text it does not begin with \"solid\")" : ""));
  }
}

// --- OBJ -------------------------------------------------------------------------------------

void checkObjFile(std::string_view bytes, const std::string& name)
{
  const std::string format = "OBJ";
  // Every index may name any vertex of the file (positive ones) or one before it (negative).
  std::int64_t totals[3] = { 0, 0, 0 }; // v, vt, vn
  size_t position = 0;
  while (position < bytes.size())
  {
    const std::string_view line = nextLine(bytes, position);
    const std::vector<std::string_view> words = wordsOf(line);
    if (!words.empty())
    {
      totals[0] += words[0] == "v";
      totals[1] += words[0] == "vt";
      totals[2] += words[0] == "vn";
    }
  }
  std::int64_t sofar[3] = { 0, 0, 0 };
  const char* kinds[3] = { "vertex", "texture coordinate", "normal" };
  position = 0;
  int lineNumber = 0;
  while (position < bytes.size())
  {
    const std::string_view line = nextLine(bytes, position);
    ++lineNumber;
    const std::vector<std::string_view> words = wordsOf(line);
    if (words.empty())
    {
      continue;
    }
    sofar[0] += words[0] == "v";
    sofar[1] += words[0] == "vt";
    sofar[2] += words[0] == "vn";
    if (words[0] != "f" && words[0] != "l" && words[0] != "p")
    {
      continue;
    }
    for (size_t w = 1; w < words.size(); ++w)
    {
      std::string_view corner = words[w];
      for (int part = 0; part < 3 && !corner.empty(); ++part)
      {
        const size_t slash = corner.find('/');
        const std::string_view field = corner.substr(0, slash);
        corner = slash == std::string_view::npos ? std::string_view() : corner.substr(slash + 1);
        if (field.empty() && part > 0)
        {
          continue; // v//vn
        }
        std::int64_t index = 0;
        const std::string where = "line " + std::to_string(lineNumber) + ": '" +
          std::string(words[w]) + "'";
        if (!parseInteger(field, index))
        {
          refuse(name, format, where + " is not an index (or it overflows)");
        }
        if (index == 0 || index > totals[part] || -index > sofar[part])
        {
          refuse(name, format, where + " names " + kinds[part] + " " + std::string(field) +
              "; the file has " + std::to_string(totals[part]) + " (indices count from 1)");
        }
      }
    }
  }
}

} // namespace developability
