/// @file TestFileIO.cpp
/// Writing files all or nothing (io/OutputFile.h) and the checks of mesh files before a reader
/// trusts them (io/MeshFileCheck.h).

#include "developability/Errors.h"
#include "developability/io/MeshFileCheck.h"
#include "developability/io/OutputFile.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace developability;

namespace
{

/// A fresh directory for one test, removed at the end.
class FileIO : public ::testing::Test
{
protected:
  void SetUp() override
  {
    directory_ = std::filesystem::temp_directory_path() /
      ("developability-fileio-" + std::to_string(::getpid()) + "-" +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::string path(const std::string& name) const { return (directory_ / name).string(); }
  static std::string contentOf(const std::string& file)
  {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  /// The number of entries in the test's directory.
  size_t entries() const
  {
    size_t count = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(directory_))
    {
      ++count;
    }
    return count;
  }
  std::filesystem::path directory_;
};

std::string asciiPly(const std::string& faces, int vertices = 3)
{
  std::string text = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(vertices) +
    "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
    "property list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < vertices; ++i)
  {
    text += std::to_string(i) + " 0 0\n";
  }
  return text + faces;
}

/// A binary PLY of one triangle (0 1 2) in the given byte order, its face's count @p count.
std::string binaryPly(bool littleEndian, unsigned char count = 3, int lastIndex = 2)
{
  std::string text = std::string("ply\nformat ") +
    (littleEndian ? "binary_little_endian" : "binary_big_endian") +
    " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  text += std::string(36, '\0');
  text.push_back(static_cast<char>(count));
  for (const std::int32_t index : { 0, 1, lastIndex })
  {
    unsigned char raw[4];
    for (int k = 0; k < 4; ++k)
    {
      raw[littleEndian ? k : 3 - k] = static_cast<unsigned char>((index >> (8 * k)) & 0xff);
    }
    text.append(reinterpret_cast<const char*>(raw), 4);
  }
  return text;
}

std::string binaryStl(std::uint32_t count, size_t triangles)
{
  std::string text(80, ' ');
  for (int k = 0; k < 4; ++k)
  {
    text.push_back(static_cast<char>((count >> (8 * k)) & 0xff));
  }
  return text + std::string(50 * triangles, '\0');
}

} // namespace

TEST_F(FileIO, WritesAndReplacesAllOrNothing)
{
  const std::string file = path("out.txt");
  writeFileAtomically(file, "first");
  EXPECT_EQ(contentOf(file), "first");
  ::chmod(file.c_str(), 0640);
  writeFileAtomically(file, std::string("second\0with a zero", 18));
  EXPECT_EQ(contentOf(file), std::string("second\0with a zero", 18));
  struct stat status;
  ASSERT_EQ(::stat(file.c_str(), &status), 0);
  EXPECT_EQ(status.st_mode & 0777, 0640u) << "the replaced file's mode is kept";
  EXPECT_EQ(entries(), 1u) << "no temporary file remains";
}

TEST_F(FileIO, FailureNamesThePathAndLeavesNothing)
{
  try
  {
    writeFileAtomically(path("missing/out.txt"), "text");
    FAIL() << "a write into a missing directory succeeded";
  }
  catch (const FileError& error)
  {
    EXPECT_NE(std::string(error.what()).find("missing/out.txt"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("No such file or directory"), std::string::npos)
      << error.what();
  }
  EXPECT_THROW(writeFileAtomically(directory_.string(), "text"), FileError) << "a directory";
  EXPECT_THROW(writeFileAtomically("", "text"), FileError);
  EXPECT_EQ(entries(), 0u);
}

TEST_F(FileIO, FullDeviceIsAnError)
{
  if (::access("/dev/full", W_OK) != 0)
  {
    GTEST_SKIP() << "no /dev/full here";
  }
  const std::string link = path("full.txt");
  std::filesystem::create_symlink("/dev/full", link);
  try
  {
    writeFileAtomically(link, "text");
    FAIL() << "writing to /dev/full succeeded";
  }
  catch (const FileError& error)
  {
    EXPECT_NE(std::string(error.what()).find("No space left on device"), std::string::npos)
      << error.what();
  }
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_NO_THROW(writeFileAtomically("/dev/null", "thrown away"));
}

TEST_F(FileIO, LinksAreFollowed)
{
  const std::string target = path("target.txt");
  const std::string link = path("link.txt");
  writeFileAtomically(target, "old");
  std::filesystem::create_symlink("target.txt", link);
  writeFileAtomically(link, "new");
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(contentOf(target), "new");
}

TEST_F(FileIO, SameFileSeesThroughSpellingsAndLinks)
{
  const std::string file = path("a.vtp");
  writeFileAtomically(file, "mesh");
  EXPECT_TRUE(sameFile(file, file));
  std::filesystem::create_directories(path("sub"));
  EXPECT_TRUE(sameFile(file, path("./sub/../a.vtp")));
  std::filesystem::create_symlink("a.vtp", path("soft.vtp"));
  EXPECT_TRUE(sameFile(file, path("soft.vtp")));
  std::filesystem::create_hard_link(file, path("hard.vtp"));
  EXPECT_TRUE(sameFile(path("hard.vtp"), file));
  writeFileAtomically(path("b.vtp"), "mesh");
  EXPECT_FALSE(sameFile(file, path("b.vtp"))) << "equal content, other file";
  EXPECT_FALSE(sameFile(file, path("new.vtp")));
  EXPECT_TRUE(sameFile(path("new.vtp"), path("./sub/../new.vtp")))
    << "two spellings of a file to come";
  EXPECT_FALSE(sameFile(path("new.vtp"), path("other.vtp")));
}

TEST(MeshFileCheck, ValidFilesPass)
{
  EXPECT_NO_THROW(checkPlyFile(asciiPly("3 0 1 2\n"), "a.ply"));
  EXPECT_NO_THROW(checkPlyFile(asciiPly("3 0 1 2\r\n"), "crlf.ply"));
  EXPECT_NO_THROW(checkPlyFile(binaryPly(true), "le.ply"));
  EXPECT_NO_THROW(checkPlyFile(binaryPly(false), "be.ply"));
  EXPECT_NO_THROW(checkStlFile("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                               "vertex 0 1 0\nendloop\nendfacet\nendsolid a\n",
    "a.stl"));
  EXPECT_NO_THROW(checkStlFile(binaryStl(2, 2), "b.stl"));
  EXPECT_NO_THROW(checkObjFile("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf -3 -2 -1\n"
                               "f 1//1 2//1 3//1\nvn 0 0 1\nl 1 2\n",
    "a.obj"));
}

TEST(MeshFileCheck, PlyCountsMustFitTheFile)
{
  EXPECT_THROW(checkPlyFile(asciiPly("9 0 1 2\n"), "a.ply"), InvalidInputError)
    << "a list count past its line's values";
  EXPECT_THROW(checkPlyFile(asciiPly("3 0 1 3\n"), "a.ply"), InvalidInputError)
    << "a vertex index past the vertices";
  EXPECT_THROW(checkPlyFile(asciiPly("3 0 1 -1\n"), "a.ply"), InvalidInputError);
  EXPECT_THROW(checkPlyFile(asciiPly(""), "a.ply"), InvalidInputError) << "a missing face";
  EXPECT_THROW(checkPlyFile(binaryPly(true, 255), "a.ply"), InvalidInputError)
    << "a binary list past the end of the file";
  EXPECT_THROW(checkPlyFile(binaryPly(false, 3, 5), "a.ply"), InvalidInputError);
  const std::string huge = "ply\nformat binary_little_endian 1.0\nelement vertex 2147483647\n"
                           "property float x\nproperty float y\nproperty float z\nend_header\n";
  try
  {
    checkPlyFile(huge + std::string(12, '\0'), "huge.ply");
    FAIL() << "2^31 - 1 vertices in 12 bytes passed";
  }
  catch (const InvalidInputError& error)
  {
    EXPECT_NE(std::string(error.what()).find("'huge.ply'"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("the file has 12"), std::string::npos) << error.what();
  }
  EXPECT_THROW(checkPlyFile("ply\nformat ascii 1.0\nelement vertex 2147483648\nend_header\n", "a"),
    InvalidInputError);
  EXPECT_THROW(checkPlyFile("ply\nformat ascii 1.0\nelement vertex 1\n", "a"), InvalidInputError)
    << "no end_header";
  EXPECT_THROW(checkPlyFile("ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\n"
                            "end_header\n1\n",
                 "a"),
    InvalidInputError);
  EXPECT_THROW(checkPlyFile("PK\x03\x04", "a.ply"), InvalidInputError);
  // Found by BadInput.MutatedFiles: VTK's ASCII reader asserts on a last record without a line
  // end, and crashes on a vertex element without x, y, z.
  std::string cut = asciiPly("3 0 1 2\n");
  cut.pop_back();
  EXPECT_THROW(checkPlyFile(cut, "a.ply"), InvalidInputError);
  std::string renamed = asciiPly("3 0 1 2\n");
  renamed.replace(renamed.find("property float x"), 16, "property float q");
  EXPECT_THROW(checkPlyFile(renamed, "a.ply"), InvalidInputError);
  EXPECT_THROW(checkPlyFile("ply\nformat ascii 1.0\nend_header\n", "a.ply"), InvalidInputError);
}

TEST(MeshFileCheck, StlTrianglesMustFitTheFile)
{
  EXPECT_THROW(checkStlFile(binaryStl(3, 2), "a.stl"), InvalidInputError);
  EXPECT_THROW(checkStlFile(binaryStl(0xffffffffu, 0), "a.stl"), InvalidInputError);
  EXPECT_THROW(checkStlFile("solid\xff", "a.stl"), InvalidInputError)
    << "not text: read as binary, too short";
  EXPECT_THROW(checkStlFile("hello world", "a.stl"), InvalidInputError);
}

TEST(MeshFileCheck, ObjIndicesMustNameVertices)
{
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  EXPECT_THROW(checkObjFile(vertices + "f 1 2 4\n", "a.obj"), InvalidInputError);
  EXPECT_THROW(checkObjFile(vertices + "f 0 1 2\n", "a.obj"), InvalidInputError);
  EXPECT_THROW(checkObjFile(vertices + "f 1 2 99999999999999999999\n", "a.obj"),
    InvalidInputError);
  EXPECT_THROW(checkObjFile("f -1 -2 -3\n" + vertices, "a.obj"), InvalidInputError)
    << "negative indices count back from the vertices so far";
  EXPECT_THROW(checkObjFile(vertices + "vt 0 0\nf 1/2 2/1 3/1\n", "a.obj"), InvalidInputError);
  EXPECT_THROW(checkObjFile(vertices + "f 1 2 x\n", "a.obj"), InvalidInputError);
}
