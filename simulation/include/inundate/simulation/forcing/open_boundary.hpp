#pragma once
// Open boundaries on vertical faces of the domain: buffer zones of Kind::Open particles (water with prescribed
// velocity and pressure) just inside the face: the buffer-zone open boundaries of SPH (Lastiwka, Basa & Quinlan
// 2009, IJNMF 61:709; Federico et al. 2012, Eur. J. Mech. B 34:35), with the pressure of the buffer as a
// Dirichlet condition of the PPE as in incompressible SPH (Leroy et al. 2016, Comput. Math. Appl. 72:2417).
//
// Inflow: buffer particles on the lattice move into the domain at the prescribed velocity U(t); their pressure is
// hydrostatic under the prescribed level η(t), p = ρ0 g (η − Δx/2 − z) (see hydrostatic()). A buffer particle that crosses the buffer's inner
// edge becomes fluid, keeping its velocity; empty lattice cells of the buffer below η are filled (new slabs
// at the face as the buffer advances, and more rows when the level rises); buffer particles whose cell lies
// wholly above η are removed (the level falls); with U < 0 the buffer drains through the face.
// Outflow: fluid that enters the buffer becomes buffer; the buffer moves out at the velocity of the fluid
// just inside it (zero-gradient extrapolation per lattice cell of the face, never inwards), with hydrostatic
// pressure under the buffer's own level (or a fixed one); buffer particles past the face are removed.
//
// In the PPE the buffer particles' pressure is a Dirichlet value and their velocity enters the fluid's
// divergence (isph/pressure_poisson.cpp, predictor.cpp), so the fluid next to an inflow is pushed in by
// exactly the buffer's motion.
//
// Time levels, as for the pistons (forcing/piston.hpp): before the step from t to t + Δt `prepare_step` sets
// the buffers' velocities (inflow: U(t + Δt/2)) and pressures; after the step `finish_step` moves the buffer
// particles by Δt at those velocities and converts, inserts and removes. Everything but the slabs' offset, the
// next free id and the counters is a function of the particles and the time, and those are the `state()` a
// checkpoint keeps, so a resumed run repeats the uninterrupted one bit for bit.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "inundate/simulation/forcing/inflow_series.hpp"
#include "inundate/simulation/particles.hpp"

namespace inundate::sim::forcing {

enum class OpenFlow { Inflow, Outflow };

struct OpenFace {
  std::string name;              // for messages: "inflow (line 12) on xmin"
  OpenFlow flow = OpenFlow::Inflow;
  int axis = 0;                  // the face's normal axis: 0 = x, 1 = y (3D only)
  double inward = 1.0;           // +1: the domain's min face (the domain lies towards +axis); −1: the max face
  double face = 0.0;             // the face's coordinate along `axis`
  double width = 0.0;            // m of buffer inside the face (at least the kernel support)
  Vec3 domain_min, domain_max;   // the domain: the buffer spans it across the face
  InflowSeries inflow;           // inflow: level and velocity over time
  std::optional<double> level;   // outflow: a fixed level for the buffer's pressure; none: the buffer's own
};

class OpenBoundaries {
 public:
  OpenBoundaries() = default;
  // The faces' lattice cross-sections are found from `seeded` (lattice x = (i + ½)Δx): a cell of the face is
  // open when no solid particle lies in it anywhere across the buffer, nor above it in its column (the ground
  // under the lowest solid layer holds no particles). Throws std::invalid_argument naming the face when a face
  // has no open cell, a buffer is thinner than Δx, or two buffers overlap.
  // Buffer pressures are hydrostatic below a level plus `surface_pressure`, the solver's free-surface value
  // (IsphConfig::surface_pressure), so that they meet the interior's pressures.
  OpenBoundaries(std::vector<OpenFace> faces, const Particles& seeded, double dx, int dimension, const Vec3& gravity,
                 double density, double surface_pressure = 0.0);

  bool empty() const { return faces_.empty(); }
  std::size_t size() const { return faces_.size(); }
  const OpenFace& face(std::size_t f) const { return faces_[f].spec; }
  // Open lattice cells across face f (for messages and tests).
  std::size_t open_cells(std::size_t f) const;

  // A fresh run at time t: fluid in a buffer becomes buffer, the buffers are filled to their levels, and
  // velocities and pressures are set as for a step starting at t.
  void attach(Particles& p, double t);
  void prepare_step(Particles& p, double t, double dt) const;
  void finish_step(Particles& p, double t, double dt);

  // Particles that entered through inflow faces (inserted) and that left through any face (removed), in total.
  std::int64_t inserted() const;
  std::int64_t removed() const;

  // [next id, then per face: slab offset, inserted, removed]: restored with `restore`, which throws
  // std::invalid_argument when the length does not match the faces.
  std::vector<double> state() const;
  void restore(const std::vector<double>& state);

 private:
  struct Face {
    OpenFace spec;
    int tangential = -1;          // the other horizontal axis (3D), −1 in 2D
    std::int64_t jt0 = 0, jv0 = 0;  // lattice index of the cross-section's first cell (tangential, vertical)
    int nt = 1, nv = 0;
    std::vector<std::uint8_t> open;  // nt × nv, 1 where water may be
    double rear = 0.0;               // distance from the face of the slab nearest to it, in [0, Δx)
    std::int64_t inserted = 0, removed = 0;
  };

  double distance_inside(const Face& f, const Vec3& x) const;  // ξ: from the face inwards
  // ρ0 g (η − Δx/2 − z), zero above, plus the solver's surface pressure: the solver prescribes that at the centres
  // of the free-surface particles, which lie Δx/2 below the water's surface η, so the fluid's own hydrostatic
  // pressure is the same there.
  double hydrostatic(double level, double z) const;
  // The face's cross-section cell of x (index into Face::open), −1 outside it.
  std::int64_t cell_of(const Face& f, const Vec3& x) const;
  int face_of_buffer(const Vec3& x) const;  // the face whose buffer (0 ≤ ξ < width) holds x, −1 none
  void set_inflow_state(const Face& f, Particles& p, std::size_t i, const InflowSample& s) const;
  void prepare_outflow(const Face& f, Particles& p) const;
  void fill_inflow(Face& f, Particles& p, const InflowSample& s);

  std::vector<Face> faces_;
  double dx_ = 0.0;
  int dimension_ = 2;
  double g_ = 9.81;       // |gravity|
  double density_ = 1000.0;
  double surface_pressure_ = 0.0;  // the solver's free-surface pressure (IsphConfig::surface_pressure)
  std::int64_t next_id_ = 0;
};

}  // namespace inundate::sim::forcing
