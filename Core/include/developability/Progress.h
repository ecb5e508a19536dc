#pragma once
/// @file Progress.h
/// The one small interface through which long-running algorithms report progress and learn that
/// the caller wants them to stop (TTK's split, without its base-class inheritance).

#include <functional>
#include <string>

namespace developability
{

/// Progress reporting and cooperative abort. Both callbacks are optional.
struct Progress
{
  /// Called with a fraction in [0, 1] as the work advances.
  std::function<void(double fraction)> report;
  /// Polled at safe points (at least once per iteration); returning true asks the algorithm to stop
  /// and return the best result reached so far.
  std::function<bool()> shouldAbort;
  /// Called with the name of the stage the work enters (e.g. "level 2 of 3"), for a progress
  /// text.
  std::function<void(const std::string& stage)> stage;

  void reportFraction(double fraction) const
  {
    if (report)
    {
      report(fraction < 0.0 ? 0.0 : (fraction > 1.0 ? 1.0 : fraction));
    }
  }
  bool abortRequested() const { return shouldAbort ? shouldAbort() : false; }
  void reportStage(const std::string& name) const
  {
    if (stage)
    {
      stage(name);
    }
  }
};

} // namespace developability
