// The peer of bench_fluid's BM_FluidStep: the same n^3 periodic D3Q19 box in
// Palabos (Debian's libplb-dev, an MPI build), BGK or BGK with Guo forcing,
// tau = 0.68 as in the paper. Prints one line, "palabos <bgk|guo> n=<n>
// ranks=<r> MLUPS=<rate>", for bench/peers/run to read.
// Usage: mpirun -np R palabos_box [n=128] [steps=40] [bgk|guo]
#include <cstdlib>
#include <string>

// Debian's Palabos 1.5 declares its (CUDA) co-processor with Python types and
// the lattice's collideAndStream references it, so it needs Python's headers.
#include <Python.h>

#include "palabos3D.h"
// The generic code of the parts this box uses; Debian's palabos3D.hh also pulls
// in multiGrid/, whose templates do not compile with GCC 12.
#include "algorithm/headers3D.hh"
#include "atomicBlock/headers3D.hh"
#include "basicDynamics/headers3D.hh"
#include "coProcessors/headers3D.hh"
#include "core/headers3D.hh"
#include "dataProcessors/headers3D.hh"
#include "io/headers3D.hh"
#include "latticeBoltzmann/headers3D.hh"
#include "multiBlock/headers3D.hh"
#include "parallelism/headers3D.hh"

using namespace plb;

namespace {

template <template <typename> class Descriptor>
double mlups(plint n, int steps, Dynamics<double, Descriptor>* dynamics, bool forced) {
  MultiBlockLattice3D<double, Descriptor> lattice(n, n, n, dynamics);
  lattice.periodicity().toggleAll(true);
  if (forced) {
    setExternalVector(lattice, lattice.getBoundingBox(),
                      Descriptor<double>::ExternalField::forceBeginsAt,
                      Array<double, 3>(1e-6, 0.0, 0.0));
  }
  initializeAtEquilibrium(lattice, lattice.getBoundingBox(), 1.0, Array<double, 3>(0.0, 0.0, 0.0));
  lattice.initialize();
  for (int warm = 0; warm < 2; ++warm) lattice.collideAndStream();
  global::timer("steps").restart();
  for (int s = 0; s < steps; ++s) lattice.collideAndStream();
  const double seconds = global::timer("steps").stop();
  return double(n) * n * n * steps * 1e-6 / seconds;
}

}  // namespace

int main(int argc, char* argv[]) {
  plbInit(&argc, &argv);
  const plint n = argc > 1 ? std::atoi(argv[1]) : 128;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 40;
  const std::string model = argc > 3 ? argv[3] : "bgk";
  if (n < 2 || steps < 1 || (model != "bgk" && model != "guo")) {
    pcout << "usage: palabos_box [n >= 2] [steps >= 1] [bgk|guo]; got n=" << n << " steps=" << steps
          << " model=" << model << std::endl;
    return 2;
  }
  const double omega = 1.0 / 0.68;
  const double rate =
      model == "bgk"
          ? mlups<descriptors::D3Q19Descriptor>(
                n, steps, new BGKdynamics<double, descriptors::D3Q19Descriptor>(omega), false)
          : mlups<descriptors::ForcedD3Q19Descriptor>(
                n, steps,
                new GuoExternalForceBGKdynamics<double, descriptors::ForcedD3Q19Descriptor>(omega),
                true);
  pcout << "palabos " << model << " n=" << n << " ranks=" << global::mpi().getSize()
        << " MLUPS=" << rate << std::endl;
  return 0;
}
