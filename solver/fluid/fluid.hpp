#pragma once
// The D3Q19 lattice-Boltzmann fluid, in lattice units (agrid = dt = 1, rho0 = 1).
// Node (i, j, k) sits at ((i, j, k) + 1/2) agrid. Walls are halfway bounce-back
// planes on the faces of the box; axes without walls are periodic.
//
// The contract the rest of the solver relies on (implementation in this folder):
//  - step(): one fused stream-collide with Guo forcing, using the body force
//    density plus the force field accumulated since the previous step; the
//    next add_force() or spread_force() starts a new field from zero.
//  - the fields read by velocity(), mean_velocity(), density() and the totals are
//    those of the last step()'s collision (or of the initial condition), with
//    u = (sum_i c_i f_i + F/2) / rho (the half-force correction): after step n
//    they describe time n - 1 with the force of step n. They are computed when
//    read, from the populations and the force that step used, so forces added
//    or a body force set since then do not change them.
//  - interpolate_velocity() instead reads j / rho of the populations the next
//    step() will collide (streamed, no half-force term), which keeps the friction
//    coupling stable (lb_streamed_velocity.cpp).
#include <array>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <span>
#include <string>

#include "solver/core/vec.hpp"
#include "solver/fluid/point_stencils.hpp"

namespace cytosol {

enum class Collision { bgk, trt };
enum class Precision { f64, f32 };

struct WallPlanes {
  bool present = false;
  Vec3 u_low = Vec3::Zero();   // velocity of the wall at coordinate 0 (lattice units)
  Vec3 u_high = Vec3::Zero();  // velocity of the wall at coordinate n (lattice units)
};

struct FluidParams {
  std::array<int, 3> n{16, 16, 16};  // nodes per axis
  double tau = 0.68;                 // relaxation time of the shear modes, > 1/2
  Collision collision = Collision::trt;
  double magic = 3.0 / 16.0;  // TRT: (tau+ - 1/2)(tau- - 1/2); 3/16 puts walls half-way exactly
  Precision precision = Precision::f64;
  std::array<WallPlanes, 3> walls{};  // walls normal to x, y, z
};

// The point side of Fluid::exchange: the force each stencil's point spreads, given the
// velocity interpolated there.
class PointExchange {
 public:
  virtual ~PointExchange() = default;
  // For entries begin .. begin + u.size() of `at` (slab order), u[j] the streamed
  // velocity at entry begin + j: F[j], the force it spreads (lattice units). Called
  // from the threads with disjoint entries.
  virtual void forces(const PointStencils& at, std::size_t begin, std::span<const Vec3> u,
                      std::span<Vec3> F) = 0;
};

class Fluid {
 public:
  virtual ~Fluid() = default;
  virtual const FluidParams& params() const = 0;
  std::int64_t nodes() const {
    const auto& n = params().n;
    return std::int64_t{n[0]} * n[1] * n[2];
  }

  // Functions taking a node (i, j, k) throw std::out_of_range outside the lattice.
  virtual void step() = 0;
  // Uniform force density on every node (persistent until changed).
  virtual void set_body_force(const Vec3& f) = 0;
  // Adds to the force field of the coming step() (cleared by it).
  virtual void add_force(int i, int j, int k, const Vec3& f) = 0;

  // Macroscopic fields of the last step.
  virtual double density(int i, int j, int k) const = 0;
  virtual Vec3 velocity(int i, int j, int k) const = 0;
  // Mean u over the plane `index` normal to `axis` (0, 1, 2): a flow profile sample.
  virtual Vec3 mean_velocity(int axis, int index) const = 0;
  // The trilinear stencils of the points x (lattice coordinates, so node centres at
  // integer + 1/2): the 8 nodes around each and their weights. Periodic axes wrap,
  // walled axes clamp to the outermost nodes: between a wall and the first node
  // centre, and beyond the wall, a point sees (and spreads onto) that first layer
  // only, so no force is lost in a wall. Locate once per step, then interpolate
  // and spread with the same stencils. Throws std::invalid_argument for a
  // non-finite x.
  void locate(std::span<const Vec3> x, PointStencils& out) const;
  // Trilinear interpolation of the streamed velocity j / rho (see above). Throws
  // std::invalid_argument when u and the stencils differ in size.
  virtual void interpolate_velocity(const PointStencils& at, std::span<Vec3> u) const = 0;
  // Spreads each force F (lattice units) onto its stencil's nodes with the same
  // weights, in an order that does not depend on the thread count.
  virtual void spread_force(const PointStencils& at, std::span<const Vec3> F) = 0;
  // interpolate_velocity, then spread_force of the forces `rule` makes of the velocities,
  // with the same result, in one pass: slab by slab, a few hundred entries at a time, so
  // the stencils are read once and the velocities and forces never leave the cache.
  virtual void exchange(const PointStencils& at, PointExchange& rule) = 0;
  // The same for points located just for this call.
  void interpolate_velocity(std::span<const Vec3> x, std::span<Vec3> u) const;
  void spread_force(std::span<const Vec3> x, std::span<const Vec3> F);

  // Conservation diagnostics: sum of rho, and sum of rho u (with the half-force correction).
  virtual double total_mass() const = 0;
  virtual Vec3 total_momentum() const = 0;
  // Sets every node to the equilibrium of (rho, u).
  virtual void initialise(double rho, const Vec3& u) = 0;
  // Sets one node to the equilibrium of (rho, u): an initial condition node by node,
  // before the first step (the fields then read every node's own populations).
  virtual void initialise_node(int i, int j, int k, double rho, const Vec3& u) = 0;
  // Empty when healthy, else what is wrong (non-finite populations, Mach number).
  virtual std::string health() const = 0;

  // Checkpoint of the whole lattice state (populations, fields, body force), bit-exact
  // on the same machine; forces added since the last step() are not saved. load()
  // throws std::runtime_error when the stream is not a checkpoint of this lattice.
  virtual void save(std::ostream& out) const = 0;
  virtual void load(std::istream& in) = 0;
};

// Throws std::invalid_argument for tau <= 1/2, a non-positive size, magic <= 0 or a
// wall velocity that is not finite or not in the wall's plane.
std::unique_ptr<Fluid> make_fluid(const FluidParams& p);

}  // namespace cytosol
