#pragma once
/// @file OutputFile.h
/// Writing result files so that a failure never leaves a half-written file, and telling whether
/// two paths name the same file (so that an output never overwrites an input or another output).

#include <string>

namespace developability
{

/// Writes @p bytes to @p path all or nothing: into a new file beside it (in the same directory),
/// flushed to the disk and renamed over @p path only when every byte was written. A failure (a
/// full disk, no permission, a missing directory) throws FileError naming @p path and the cause;
/// @p path then keeps its old content and no temporary file remains. A symbolic link is
/// followed: the file it points to is replaced and the link stays. A path that names a device or
/// a pipe (e.g. /dev/null) is written directly, every write checked.
void writeFileAtomically(const std::string& path, const std::string& bytes);

/// True when @p first and @p second name the same file: for existing files the same device and
/// inode (symbolic and hard links included); otherwise the same absolute path once "." and ".."
/// and the links of its existing directories are resolved.
bool sameFile(const std::string& first, const std::string& second);

} // namespace developability
