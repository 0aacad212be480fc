#pragma once
// Tunables of the stiff-limbed 4-bar linkage model (docs/stages/model.md).
// Every default is the paper's choice where it states one.

#include <string>
#include <vector>

namespace quadwalk::model {

// How the time spent on each increment of hind-leg angle is found.
enum class Integrator {
  // The paper's scheme: the hind angle advances in steps of theta_hind / increments_per_theta,
  // each step's duration chosen so the kinetic energies from the chord velocities make the
  // total mechanical energy constant (Model construction; Usherwood and Bertram 2003).
  increments,
  // Continuous formulation: d(theta)/dt from the energy equation, integrated by SUNDIALS
  // CVODE, contact events by CVODE's rootfinding.
  cvode,
};

// When the energy lost in the collisions is put back (Model powering strategies).
enum class Strategy {
  immediate,   // each loss replaced directly after its own collision (constant energy)
  after_fore,  // both losses replaced directly after the fore-foot contact
  after_hind,  // both losses replaced directly after the hind-foot contact
};

// What the phase input means.
enum class PhaseInput {
  // The paper: the input phase is used as the geometric phase phi_geom of Eq. 3.
  geometric,
  // The input phase is the timing phase of Eq. 1; phi_geom is solved so that the model's
  // own hind-to-fore contact interval over its stride equals it.
  timing,
};

struct ModelParams {
  // Increments of hind-leg angle per theta_hind (the paper: 125, about 0.18 deg).
  int increments_per_theta = 125;
  Integrator integrator = Integrator::increments;
  Strategy strategy = Strategy::immediate;
  PhaseInput phase_input = PhaseInput::geometric;
  // The total energy is solved until |V_model / V - 1| <= this (mean horizontal speed match).
  double speed_rel_tol = 1e-9;
  // CVODE tolerances on the hind angle (relative, absolute in rad).
  double cvode_rtol = 1e-11;
  double cvode_atol_rad = 1e-13;
  // Body moment of inertia about the COM. <= 0: from the paper's assumption (uniform mass
  // behind and in front of the COM, I = m B^2 p (1 - p) / 3; docs/stages/model.md).
  double inertia_kgm2 = 0.0;
  // Rate of the uniform series in ModelOutput (the pipeline resamples onto its own base).
  double sample_rate_hz = 1000.0;
  // Points per segment for the scans that locate extrema (amplitudes, minimum a_z); each
  // extremum is then refined by golden-section search on the continuous model.
  int scan_points = 64;

  // One sentence per problem; empty when valid.
  std::vector<std::string> validate() const;
};

std::string to_string(Integrator v);
std::string to_string(Strategy v);
std::string to_string(PhaseInput v);
// Parse the names above; throw std::invalid_argument naming the allowed values.
Integrator parse_integrator(const std::string& s);
Strategy parse_strategy(const std::string& s);
PhaseInput parse_phase_input(const std::string& s);

}  // namespace quadwalk::model
