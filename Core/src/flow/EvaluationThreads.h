#pragma once
/// @file EvaluationThreads.h
/// How many OpenMP threads the flow's evaluations use (private to Core): all of them, unless the
/// machine is busy. Beside another busy process two threads wait for each other at every parallel
/// region and end slower than one; so every kPeriod evaluations two are timed on one thread and
/// two on all, and all threads are used until the next probe only when they were clearly faster
/// (kRequiredGain). The results do not depend on the count (every parallel sum of the flow has a
/// fixed order), only the time does.

#include <algorithm>
#include <chrono>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace developability
{

class EvaluationThreads
{
public:
  /// Evaluations between the starts of two probes, and the probe's length (alternately one thread
  /// and all threads).
  static constexpr int kPeriod = 64;
  static constexpr int kProbe = 4;
  /// All threads only when their faster probe took less than this share of one thread's: beside
  /// a busy process they are about as fast as one (and cost twice the processor time), unloaded
  /// they take 0.6–0.75 of its time on meshes of 3,000 vertices and more.
  static constexpr double kRequiredGain = 0.85;

  /// Takes the thread count the caller allows (omp_get_max_threads()) and restores it when
  /// destroyed.
  EvaluationThreads()
  {
#ifdef _OPENMP
    allowed_ = omp_get_max_threads();
#endif
    chosen_ = allowed_;
  }
  ~EvaluationThreads()
  {
#ifdef _OPENMP
    omp_set_num_threads(allowed_);
#endif
  }
  EvaluationThreads(const EvaluationThreads&) = delete;
  EvaluationThreads& operator=(const EvaluationThreads&) = delete;

  /// Starts a probe with the next evaluation when the mesh has @p vertices, more than 1.5 times as
  /// many as (or fewer than 2/3 of) the mesh of the last probe: its evaluations take another time.
  void startMesh(long vertices)
  {
    if (2 * vertices > 3 * probedVertices_ || 3 * vertices < 2 * probedVertices_)
    {
      evaluation_ = 0;
      probedVertices_ = vertices;
    }
  }

  /// Times one evaluation with the thread count chosen for it (the count stays set afterwards, for
  /// the work between evaluations too).
  class Scope
  {
  public:
    explicit Scope(EvaluationThreads& threads)
      : threads_(threads)
      , probing_(threads.allowed_ > 1 && threads.evaluation_ % kPeriod < kProbe)
      , start_(std::chrono::steady_clock::now())
    {
#ifdef _OPENMP
      omp_set_num_threads(threads.countForThisEvaluation());
#endif
    }
    ~Scope()
    {
      if (probing_)
      {
        const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        threads_.record(seconds);
      }
      ++threads_.evaluation_;
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

  private:
    EvaluationThreads& threads_;
    const bool probing_;
    const std::chrono::steady_clock::time_point start_;
  };

private:
  int countForThisEvaluation() const
  {
    const int phase = evaluation_ % kPeriod;
    if (allowed_ <= 1 || phase >= kProbe)
    {
      return chosen_;
    }
    return phase % 2 == 0 ? 1 : allowed_;
  }
  void record(double seconds)
  {
    const int phase = evaluation_ % kPeriod;
    double& fastest = phase % 2 == 0 ? fastestOne_ : fastestAll_;
    fastest = phase < 2 ? seconds : std::min(fastest, seconds);
    if (phase == kProbe - 1)
    {
      chosen_ = fastestAll_ < kRequiredGain * fastestOne_ ? allowed_ : 1;
    }
  }

  int allowed_ = 1;
  int chosen_ = 1;
  long evaluation_ = 0;
  long probedVertices_ = 0;
  double fastestOne_ = 0.0;
  double fastestAll_ = 0.0;
};

} // namespace developability
