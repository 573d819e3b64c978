#pragma once
// The fluid's pressure between solids: a body near a wall or another body, and a body resting on
// one. A body particle's support reaches past its surface into whatever lies there; where that is
// fluid, the ghost-fluid coupling (paper, section 5) puts the fluid's pressure on it, and where it
// is another solid's particles the coupling alone puts nothing. Those particles stand for fluid
// too (Adami, Hu & Adams 2012: a solid particle carries the pressure the fluid around it implies),
// so the body feels them as it feels the fluid: the symmetric pressure term of the momentum
// equation, -m_k m_j (p_k / rho_k^2 + p_j / rho_j^2) grad_k W, with m = rho V, between each body
// particle and every wall particle and particle of another body within its support. Without it a
// 0.2 x 0.1 m block held 2 dx above the floor, with fluid under it, feels 18 % less buoyancy than
// rho g A.
//
// Where the solids touch, the contact leaves no room for fluid between them. Water does reach
// under a real body: the film between two rough faces in contact carries the pressure of the
// fluid at its rim. In the static limit of Reynolds' lubrication equation (no flow along the film)
// that pressure is hydrostatic, p = q + rho0 g . x, with the piezometric pressure q of the fluid at
// the rims. With film = wet, the solid particles of a pair closer than (contact.distance + 1/2) dx
// (a fluid particle squeezed in there stands for no resolved fluid) and those without fluid
// neighbours in another solid's support take that pressure, not below the background; the fluid
// sees it as their ghost pressure. (Keeping a squeezed particle's own ghost pressure where it is
// the higher was tried: the resting body's contact load then read 6.0-9.2 % from its apparent
// weight, against 3.8-6.9 %.) q is the inverse-square-distance average of q = p - rho0 g . x
// over the body's wetted particles outside those pairs (a Shepard sum of at least half a flat
// face's), which in hydrostatics is the same everywhere and between two rims interpolates them; a
// wall particle takes the q of the body it meets. The film is static: it continues with gravity
// alone, where the ghost states take the solid's own acceleration too.
//
// A body is in film contact with the walls or another body while its opening from them (the
// least distance along the contact's normal, -sum grad_k W over their pairs, between its
// particles and theirs) lies between the contact distance and (contact.distance + 1/2) dx: a gap
// too thin for a fluid particle, or below it. The pressure terms across a film contact are then
// taken with the other solid's particles moved along the normal to bring that opening to the
// contact distance: the film's load does not depend on how far such a gap has opened, as the
// plain sums would (a light block lifting off loses a tenth of the film's load within an opening
// of dx/6, and hovers there), nor on how far the two lattices have pressed into each other (a
// block held in the troughs between the floor's particles, half a spacing across and 0.134 dx
// down, felt 113 N/m more than on their crests, 58 % of its buoyancy, and a body resting there
// had its contact carry less than half its apparent weight). The plain sums do not depend on how
// the two lattices register: a block held on the floor an eighth, a quarter and half a spacing
// across the floor's lattice feels 196.6-196.7 N/m. As the fluid flows into a widening gap the
// particles it wets leave the film. All walls count as one solid: a body touching the floor and a
// side wall at once gets one normal between the two.
//
// A film contact is flooded, and has no film, where the body's apparent weight presses it onto
// the other solid ((m - rho0 V) g . n < 0, n the contact's normal toward the body) and a fluid
// particle lies in its gap (between a body particle of the contact and the other solid: more
// than a quarter spacing toward the other, within half a spacing across) more than a support
// from every wetted particle of the body, i.e. away from the gap's rims. Water left under a body
// its weight presses down is resolved fluid, which the film would count a second time (a
// rectangle of density 2000 at dx = 0.01 came to rest on such a layer, 0.5 dx up, its contact
// carrying nothing); a flooded contact's particles keep their ghost states, and the coupling
// alone presses the layer out, as without the film. Under a light body, whose
// apparent weight lifts it, the water drawn in at the rims as the gap widens is what the film
// stands for (without that condition a block of density 800 stayed on the floor at dx = 1 mm:
// the water crossed a support of its gap before the gap had opened).
// With film = sealed a body feels the fluid through the ghost-fluid coupling alone, as before the
// film: no pressure between solids, none under a contact, which seals it as a suction cup.
#include <limits>
#include <vector>

#include "core/particles.hpp"
#include "kernels/kernels.hpp"
#include "neighbours/cell_list.hpp"
#include "neighbours/pair_list.hpp"
#include "physics/pair_terms.hpp"
#include "physics/tait.hpp"

namespace particula {

// A body's particles within a support of the walls (other = -1) or of another body: the
// contact's normal toward the body, and the opening along it.
struct FilmContact {
  std::int32_t body = 0, other = -1;
  Vec normal = Vec::Zero();
  double normal_gap = std::numeric_limits<double>::infinity();  // the pairs' least distance along the normal
  bool flooded = false;  // fluid is trapped in the gap of a pressed contact, away from its rims: no film
};


struct StaticFilmContact {
  bool wet = true;  // contact.film: "wet" or "sealed"
  Kernel kernel = WendlandC2(1.0);
  double dx = 0.0;
  TaitEOS eos{1000.0, 10.0, 7.0};
  Vec gravity = Vec::Zero();
  double face_shepard = 0.0;  // sum_f W V_f at a flat wetted face's particle (face_shepard_sum)

  // sum_f W V_f at a solid particle dx/2 inside a flat face, with the fluid on the lattice of
  // spacing dx from the face on (the scene's arrangement).
  static double face_shepard_sum(const Kernel& kernel, double dx);

  double distance = 1.0;      // contact.distance [dx]: a film's gap is narrower than (distance + 1/2) dx

  // With film = wet, the film's pressure (with density and reciprocals) for the solid particles
  // of a contact and for those without fluid neighbours in another solid's support, from the
  // ghost states and the Shepard sums sum_f W of the bodies and the walls. Serial: its cost is
  // the film's particles times the body's wetted ones.
  // Returns the contacts.
  std::vector<FilmContact> film_pressures(BodyParticles& B, WallParticles& walls, const CellList& wall_cells,
                                          const CellList& body_cells, const PairList& body_fluid,
                                          const std::vector<double>& shepard_bodies,
                                          const std::vector<double>& shepard_walls, Reciprocals& body_recip,
                                          Reciprocals& wall_recip) const;
  template <class K>
  std::vector<FilmContact> film_pressures_with(const K& kernel, BodyParticles& B, WallParticles& walls, const CellList& wall_cells,
                                const CellList& body_cells, const PairList& body_fluid, const std::vector<double>& shepard_bodies,
                                const std::vector<double>& shepard_walls, Reciprocals& body_recip,
                                Reciprocals& wall_recip) const;

  // With film = wet, adds to every body particle's force the pressure terms with the wall
  // particles and the other bodies' particles in its support (wall_cells, body_cells), across a
  // film contact with its opening closed. Serial.
  void add_solid_pressure_forces(BodyParticles& B, const WallParticles& walls, const CellList& wall_cells,
                                 const CellList& body_cells,
                                 const std::vector<FilmContact>& contacts) const;
};

}  // namespace particula
