#pragma once
/// @file EvaluationAbort.h
/// Cooperative abort inside the parallel loops of one energy evaluation, without splitting them:
/// the team's thread 0 (the thread that called evaluate(), so the caller's callback runs on its
/// own thread) polls the callback every few items of its share; once it returns true, every
/// thread skips the rest of its items, and the evaluation throws OperationAborted after the loop.
/// Only statically scheduled loops poll inside: thread 0's share, and so the sequence of polls,
/// is then the same in every run with the same thread count.

#include "developability/Errors.h"
#include "developability/mesh/HalfedgeMesh.h"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <atomic>
#include <functional>
#include <string>

namespace developability
{

class EvaluationAbort
{
public:
  /// @p shouldAbort may be empty (never polled).
  explicit EvaluationAbort(const std::function<bool()>& shouldAbort)
    : shouldAbort_(shouldAbort)
  {
  }

  /// Called by every thread before item @p item of a parallel loop: true when the item is to be
  /// skipped. Thread 0 polls the callback when @p item is a multiple of kPollInterval.
  bool skip(Index item)
  {
    if (stopped_.load(std::memory_order_relaxed))
    {
      return true;
    }
    if (shouldAbort_ && item % kPollInterval == 0 && callingThread() && shouldAbort_())
    {
      stopped_.store(true, std::memory_order_relaxed);
      return true;
    }
    return false;
  }

  /// Between parallel loops (outside a parallel region): polls the callback; true when the
  /// evaluation is to stop.
  bool stopHere()
  {
    if (!stopped_.load(std::memory_order_relaxed) && shouldAbort_ && shouldAbort_())
    {
      stopped_.store(true, std::memory_order_relaxed);
    }
    return stopped_.load(std::memory_order_relaxed);
  }

  /// After a loop (outside the parallel region): throws OperationAborted if the loop was stopped.
  void throwIfStopped(const char* energyName) const
  {
    if (stopped_.load(std::memory_order_relaxed))
    {
      throw OperationAborted(std::string("aborted while evaluating the ") + energyName + " energy");
    }
  }

private:
  /// 1,024 vertices: about 0.5–2.5 ms of work, by the energy.
  static constexpr Index kPollInterval = 1024;

  static bool callingThread()
  {
#ifdef _OPENMP
    return omp_get_thread_num() == 0;
#else
    return true;
#endif
  }

  const std::function<bool()>& shouldAbort_;
  std::atomic<bool> stopped_{ false };
};

} // namespace developability
