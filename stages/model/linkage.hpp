#pragma once
// Geometry of the stiff-limbed 4-bar linkage (Model construction, Fig. 1): a massless hind leg
// of length L_hind, a rigid back of length B carrying the body mass, a massless fore leg of
// length L_fore, and the ground between the two stance feet.
//
// Conventions: x forward, z up, ground at z = 0. Leg angles are measured from the vertical and
// are positive when the joint (hip, shoulder) is ahead of its foot, so every stance leg sweeps
// from a negative to a positive angle. The hind leg angle theta is the model's coordinate.

#include <Eigen/Core>

#include <span>
#include <string>
#include <vector>

namespace quadwalk::model {

struct Morphology {
  double hindlimb_m = 0.46;  // L_hind: floor to hip, standing
  double forelimb_m = 0.47;  // L_fore: floor to shoulder, standing
  double back_m = 0.52;      // B: hip to shoulder
  double mass_kg = 21.7;     // m_b
  double p = 0.6;            // COM position as a fraction of B from hip towards shoulder

  std::vector<std::string> validate() const;
};

// Moment of inertia about the COM from the paper's assumption: mass spread evenly behind the
// COM (over p B, mass (1 - p) m) and evenly in front of it (over (1 - p) B, mass p m), the
// masses set so the COM sits at p B. Two uniform rods about their common end:
// I = (1 - p) m (p B)^2 / 3 + p m ((1 - p) B)^2 / 3 = m B^2 p (1 - p) / 3.
double body_inertia_kgm2(const Morphology& m);

// The linkage and its first and second derivatives with respect to theta, for one pair of
// stance feet. All positions in metres in the frame where the ground is z = 0.
struct LinkageState {
  double theta_rad = 0;    // hind leg angle
  double fore_foot_m = 0;  // x of the fore foot the state was closed on
  double dphi = 0;         // d(phi)/d(theta)
  Eigen::Vector2d hip_m{0, 0}, shoulder_m{0, 0};
  Eigen::Vector2d com_m{0, 0}, dcom{0, 0}, d2com{0, 0};  // r, dr/dtheta, d2r/dtheta2
  double dbeta = 0, d2beta = 0;                          // of the back pitch beta

  // The two angles, from the positions when asked: the closure itself needs neither (it works
  // with the fore leg's direction, without an inverse trigonometric call), and the model's
  // scans evaluate the linkage about a thousand times per run for positions and derivatives
  // alone.
  double phi_rad() const;   // fore leg angle from the vertical (the shoulder ahead of the foot > 0)
  double beta_rad() const;  // back pitch (shoulder up > 0)
};

// Closes the linkage at hind angle theta with the hind foot at x = hind_foot_m and the fore
// foot at x = fore_foot_m. Throws NumericsError("model", ...) when it cannot close.
LinkageState eval_linkage(const Morphology& m, double hind_foot_m, double fore_foot_m,
                          double theta_rad);
// The same at every angle of theta_rad, into out (cleared first): bit for bit the one-angle
// results, computed four angles at a time. A scan's closures are independent of one another, so
// their square roots and divisions overlap instead of each waiting on the one before, as they
// do one angle at a time.
void eval_linkage(const Morphology& m, double hind_foot_m, double fore_foot_m,
                  std::span<const double> theta_rad, std::vector<LinkageState>& out);

// The geometry of one step (hind contact to the next hind contact), with the hind foot at
// x = 0. Segment 0 runs from theta = -theta_hind to theta_contact with the fore foot at
// foot_gap_m; segment 1 from theta_contact to +theta_hind with the next fore foot at
// foot_gap_m + step_m. The second step of a stride is the first shifted by step_m (left and
// right are identical in this model).
struct StepGeometry {
  double theta_hind_rad = 0;  // hind sweep, -theta_hind .. +theta_hind (Eq. 2)
  double theta_fore_rad = 0;  // fore sweep: L_fore sin(theta_fore) = L_hind sin(theta_hind)
  // Fore leg angle at hind contact, in this file's convention. The paper's theta_fore* of Eq. 3
  // is measured the other way (positive while the fore foot is ahead of the shoulder):
  // theta_fore*_paper = -theta_fore_star_rad.
  double theta_fore_star_rad = 0;
  double phase_geom_pct = 0;     // Eq. 3, reduced to [0, 50)
  double step_m = 0;             // S = 2 L_hind sin(theta_hind) = V T / 2
  double foot_gap_m = 0;         // D: fore foot ahead of hind foot at hind contact
  double theta_contact_rad = 0;  // hind angle at fore-foot contact
};

// Eq. 3: phi_geom = (theta_fore + theta_fore*) / (4 theta_fore). phase_pct may be any value:
// phi and phi + 50% are the same footfall pattern (left and right are indistinguishable).
StepGeometry step_geometry(const Morphology& m, double theta_hind_rad, double phase_pct);

// The two stance-feet positions of segment k (0 or 1) of a step.
inline double segment_fore_foot_m(const StepGeometry& g, int k) {
  return k == 0 ? g.foot_gap_m : g.foot_gap_m + g.step_m;
}

}  // namespace quadwalk::model
