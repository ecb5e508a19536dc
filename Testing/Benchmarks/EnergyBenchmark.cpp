// developability-bench: energy-and-gradient evaluation timings for every implemented energy type,
// on perturbed icospheres from 10^3 to over 10^6 vertices, with 1 and 2 threads.
// Prints a table to stdout and writes the JSON records to the file given with --json.
//
//   developability-bench [--json FILE] [--max-level L] [--repetitions R]
//
// A benchmark, not a test: it asserts nothing about time.

#include "developability/energy/Energy.h"
#include "developability/mesh/HalfedgeMesh.h"
#include "developability/mesh/ProceduralMeshes.h"

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace
{

struct Record
{
  std::string energy;
  std::string mesh;
  int vertices;
  int threads;
  double secondsPerEvaluation;
};

double medianSecondsPerEvaluation(
  developability::DevelopabilityEnergy& energy, const Eigen::MatrixX3d& vertices, int repetitions)
{
  Eigen::MatrixX3d gradient;
  energy.evaluate(vertices, &gradient, nullptr); // warm-up (first-touch of the buffers)
  std::vector<double> samples;
  for (int r = 0; r < repetitions; ++r)
  {
    const auto start = std::chrono::steady_clock::now();
    energy.evaluate(vertices, &gradient, nullptr);
    samples.push_back(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(samples.begin(), samples.end());
  return samples[samples.size() / 2];
}

} // namespace

int main(int argc, char* argv[])
{
  std::string jsonFile;
  int maxLevel = 9; // icosphere level 9: 2,621,442 vertices
  int repetitions = 5;
  for (int k = 1; k < argc; ++k)
  {
    const std::string a = argv[k];
    if (a == "--json" && k + 1 < argc)
    {
      jsonFile = argv[++k];
    }
    else if (a == "--max-level" && k + 1 < argc)
    {
      maxLevel = std::atoi(argv[++k]);
    }
    else if (a == "--repetitions" && k + 1 < argc)
    {
      repetitions = std::max(1, std::atoi(argv[++k]));
    }
    else
    {
      std::fprintf(
        stderr, "usage: developability-bench [--json FILE] [--max-level L] [--repetitions R]\n");
      return 2;
    }
  }

  using namespace developability;
  std::vector<Record> records;
  std::printf("%-20s %-12s %10s %7s %14s %14s\n", "energy", "mesh", "vertices", "threads", "s/eval",
    "ns/vertex");
  for (int level = 4; level <= maxLevel; ++level)
  {
    const TriangleMesh sphere = makeIcosphere(level);
    // Noise of a tenth of an edge length keeps every star generic (no exactly repeated
    // eigenvalues).
    const double edge =
      (sphere.vertices.row(sphere.faces(0, 0)) - sphere.vertices.row(sphere.faces(0, 1))).norm();
    const TriangleMesh mesh = perturbVertices(sphere, 0.1 * edge, 1);
    const HalfedgeMesh connectivity(mesh.faces, mesh.numberOfVertices());
    const VertexStars stars = buildVertexStars(connectivity);
    const std::string name = "icosphere" + std::to_string(level);
    const int reps = mesh.numberOfVertices() > 500000 ? std::min(repetitions, 3) : repetitions;
    for (int t = 0; t <= 5; ++t)
    {
      const EnergyType type = static_cast<EnergyType>(t);
      if (!isEnergyTypeImplemented(type))
      {
        continue;
      }
      const auto energy = createEnergy(type, mesh.faces, stars);
      for (int threads : { 1, 2 })
      {
#ifdef _OPENMP
        omp_set_num_threads(threads);
#else
        if (threads > 1)
        {
          continue;
        }
#endif
        const double seconds = medianSecondsPerEvaluation(*energy, mesh.vertices, reps);
        records.push_back(
          { energyTypeName(type), name, mesh.numberOfVertices(), threads, seconds });
        std::printf("%-20s %-12s %10d %7d %14.6g %14.1f\n", energyTypeName(type), name.c_str(),
          mesh.numberOfVertices(), threads, seconds, 1e9 * seconds / mesh.numberOfVertices());
        std::fflush(stdout);
      }
    }
  }

  if (!jsonFile.empty())
  {
    std::ofstream out(jsonFile);
    out << "[\n";
    for (size_t k = 0; k < records.size(); ++k)
    {
      const Record& r = records[k];
      char line[512];
      std::snprintf(line, sizeof line,
        "  {\"benchmark\": \"energy_gradient\", \"energy\": \"%s\", \"mesh\": \"%s\", "
        "\"vertices\": %d, \"threads\": %d, \"seconds_per_eval\": %.9g}%s\n",
        r.energy.c_str(), r.mesh.c_str(), r.vertices, r.threads, r.secondsPerEvaluation,
        k + 1 < records.size() ? "," : "");
      out << line;
    }
    out << "]\n";
    if (!out)
    {
      std::fprintf(stderr, "developability-bench: cannot write %s\n", jsonFile.c_str());
      return 1;
    }
  }
  return 0;
}
