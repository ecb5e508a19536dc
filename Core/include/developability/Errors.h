#pragma once
/// @file Errors.h
/// Typed errors of the engine. Broken preconditions throw; expected outcomes ("did not converge",
/// "aborted") are reported in result structs instead.

#include <stdexcept>
#include <string>

namespace developability
{

/// The input violates a documented precondition (bad indices, NaN coordinates, wrong shapes, ...).
class InvalidInputError : public std::invalid_argument
{
public:
  explicit InvalidInputError(const std::string& what)
    : std::invalid_argument(what)
  {
  }
};

/// The mesh connectivity is not what an algorithm requires (non-manifold, inconsistent orientation,
/// a topology edit that would break the manifold), or a connectivity invariant was found broken.
class TopologyError : public std::runtime_error
{
public:
  explicit TopologyError(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

/// A numerical solver failed in a way that leaves no meaningful result (e.g. a factorization).
class SolverError : public std::runtime_error
{
public:
  explicit SolverError(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

/// The caller asked a long computation to stop (Progress::shouldAbort) where no partial result
/// makes sense (Flatten, Seam Cut): the caller's outputs stay empty.
class OperationAborted : public std::runtime_error
{
public:
  explicit OperationAborted(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

/// A file could not be read or written (no permission, a full disk, a missing directory).
class FileError : public std::runtime_error
{
public:
  explicit FileError(const std::string& what)
    : std::runtime_error(what)
  {
  }
};

} // namespace developability
