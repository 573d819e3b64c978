#include "physics/static_film_contact.hpp"

#include <algorithm>
#include <cmath>

namespace particula {

double StaticFilmContact::face_shepard_sum(const Kernel& kernel, double dx) {
  return std::visit(
      [&](const auto& w) {
        const int n = static_cast<int>(std::ceil(w.support * w.h / dx)) + 1;
        double sum = 0.0;
        // the solid particle at (0, -dx/2), the fluid at (i dx, (j + 1/2) dx), j >= 0
        for (int i = -n; i <= n; ++i)
          for (int j = 0; j <= n; ++j) sum += w.W(std::hypot(i * dx, (j + 1.0) * dx)) * dx * dx;
        return sum;
      },
      kernel);
}

namespace {
// The film contact of body b with the solid other, or nullptr.
template <class C>
auto* find_contact(C& contacts, std::int32_t b, std::int32_t other) {
  for (auto& c : contacts)
    if (c.body == b && c.other == other) return &c;
  return static_cast<decltype(&contacts[0])>(nullptr);
}
}  // namespace

std::vector<FilmContact> StaticFilmContact::film_pressures(BodyParticles& B, WallParticles& Wl, const CellList& wall_cells,
                                            const CellList& body_cells, const PairList& body_fluid,
                                            const std::vector<double>& shepard_bodies,
                                            const std::vector<double>& shepard_walls, Reciprocals& RB,
                                            Reciprocals& RW) const {
  return std::visit(
      [&](const auto& kernel_) {
        return film_pressures_with(kernel_, B, Wl, wall_cells, body_cells, body_fluid, shepard_bodies, shepard_walls, RB, RW);
      },
      kernel);
}

template <class K>
std::vector<FilmContact> StaticFilmContact::film_pressures_with(const K& kernel_, BodyParticles& B, WallParticles& Wl,
                                                 const CellList& wall_cells, const CellList& body_cells,
                                                 const PairList& body_fluid,
                                                 const std::vector<double>& shepard_bodies,
                                                 const std::vector<double>& shepard_walls, Reciprocals& RB,
                                                 Reciprocals& RW) const {
  std::vector<FilmContact> contacts;
  const std::size_t n = B.size();
  if (!wet || n == 0) return contacts;
  const double reach = kernel_.support * kernel_.h;
  const double gap = (distance + 0.5) * dx;
  // each body's contacts with the walls and with each other body within its support, and their
  // normals: - sum grad_k W over the pairs, toward the body (the tangential parts of a flat
  // face's rows cancel whatever the lattices' registration); which particles take the film's
  // pressure: those of a pair closer than the gap, and the dry ones in another solid's support; a
  // wall particle notes the body it meets
  std::vector<unsigned char> film_b(n, 0), film_w(Wl.size(), 0);
  std::vector<std::int32_t> body_of_wall(Wl.size(), -1);
  const bool several = std::any_of(B.body.begin(), B.body.end(), [&](std::int32_t b) { return b != B.body.front(); });
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t own = B.body[k];
    const bool dry_k = shepard_bodies[k] <= 0.0;
    auto near = [&](std::int32_t other, const Vec& xkj, double r) {
      FilmContact* c = find_contact(contacts, own, other);
      if (c == nullptr) {
        contacts.push_back({own, other});
        c = &contacts.back();
      }
      c->normal -= grad_W(kernel_, xkj, r);
      if (r < gap || dry_k) film_b[k] = 1;
    };
    wall_cells.for_each_neighbour(B.x[k], reach, [&](std::uint32_t j, const Vec& xkj, double r) {
      near(-1, xkj, r);
      if (r < gap || shepard_walls[j] <= 0.0) {
        film_w[j] = 1;
        if (body_of_wall[j] < 0) body_of_wall[j] = own;
      }
    });
    if (several)
      body_cells.for_each_neighbour(B.x[k], reach, [&](std::uint32_t j, const Vec& xkj, double r) {
        if (B.body[j] != own) near(B.body[j], xkj, r);
      });
  }
  if (contacts.empty()) return contacts;
  for (auto& c : contacts) {
    const double norm = c.normal.norm();
    c.normal = norm > 0.0 ? Vec(c.normal / norm) : Vec::Zero();
  }
  // the opening: the least distance along the normal between the two solids' particles
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t own = B.body[k];
    auto along = [&](std::int32_t other, const Vec& xkj, double) {
      FilmContact* c = find_contact(contacts, own, other);
      c->normal_gap = std::min(c->normal_gap, xkj.dot(c->normal));
    };
    wall_cells.for_each_neighbour(B.x[k], reach, [&](std::uint32_t, const Vec& xkj, double r) { along(-1, xkj, r); });
    if (several)
      body_cells.for_each_neighbour(B.x[k], reach, [&](std::uint32_t j, const Vec& xkj, double r) {
        if (B.body[j] != own) along(B.body[j], xkj, r);
      });
  }
  // the wetted particles outside the gaps, whose q the film continues
  const double V = dx * dx;  // a fluid particle's volume at rest
  std::vector<std::size_t> wetted;
  for (std::size_t k = 0; k < n; ++k)
    if (!film_b[k] && shepard_bodies[k] * V >= 0.5 * face_shepard) wetted.push_back(k);
  // the flooded contacts: pressed by the body's apparent weight, with fluid in the gap of one of
  // their particles more than a support from the body's wetted particles (the gap's rims)
  std::vector<double> excess_mass;  // per body: m - rho0 V
  for (std::size_t k = 0; k < n; ++k) {
    const auto b = static_cast<std::size_t>(B.body[k]);
    if (b >= excess_mass.size()) excess_mass.resize(b + 1, 0.0);
    excess_mass[b] += B.m[k] - eos.rho0 * B.volume[k];
  }
  std::vector<unsigned char> pressed(contacts.size(), 0);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const FilmContact& c = contacts[i];
    pressed[i] = c.normal_gap < gap && excess_mass[static_cast<std::size_t>(c.body)] * gravity.dot(c.normal) < 0.0;
  }
  // a contact still to test: pressed, of body b, and not yet found flooded
  auto open_to_test = [&](std::size_t i, std::int32_t b) {
    return pressed[i] && contacts[i].body == b && !contacts[i].flooded;
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (!film_b[k] || body_fluid.pairs_of(k) == 0) continue;
    const std::int32_t own = B.body[k];
    bool any = false;  // the rim search below only where some contact of this body is to test
    for (std::size_t i = 0; i < contacts.size() && !any; ++i) any = open_to_test(i, own);
    if (!any) continue;
    bool rim = false;
    for (std::size_t j : wetted)
      if (B.body[j] == own && wall_cells.domain().separation(B.x[j], B.x[k]).squaredNorm() <= reach * reach) {
        rim = true;
        break;
      }
    if (rim) continue;
    body_fluid.for_each(k, [&](std::uint32_t, const Vec& xkj, double, const Vec&) {
      for (std::size_t i = 0; i < contacts.size(); ++i) {
        if (!open_to_test(i, own)) continue;
        FilmContact& c = contacts[i];
        const double d = xkj.dot(c.normal);
        if (d > 0.25 * dx && d < c.normal_gap && (xkj - d * c.normal).norm() < 0.5 * dx) c.flooded = true;
      }
    });
  }
  auto flooded = [&](std::int32_t b, std::int32_t other) {
    const FilmContact* c = find_contact(contacts, b, other);
    return c != nullptr && c->flooded;
  };
  // a flooded contact's particles keep their ghost states (unless dry, with another contact)
  if (std::any_of(contacts.begin(), contacts.end(), [](const FilmContact& c) { return c.flooded; })) {
    for (std::size_t k = 0; k < n; ++k) {
      if (!film_b[k] || shepard_bodies[k] <= 0.0) continue;
      const std::int32_t own = B.body[k];
      bool other_film = false;
      wall_cells.for_each_neighbour(B.x[k], gap, [&](std::uint32_t, const Vec&, double r) {
        if (r < gap && !flooded(own, -1)) other_film = true;
      });
      if (several)
        body_cells.for_each_neighbour(B.x[k], gap, [&](std::uint32_t j, const Vec&, double r) {
          if (r < gap && B.body[j] != own && !flooded(own, B.body[j])) other_film = true;
        });
      if (!other_film) film_b[k] = 0;
    }
    for (std::size_t j = 0; j < Wl.size(); ++j)
      if (film_w[j] && shepard_walls[j] > 0.0 && flooded(body_of_wall[j], -1)) film_w[j] = 0;
  }
  // p = q + rho0 g . x at x, q averaged over the wetted particles of body b by 1/|x_j - x|^2
  auto film = [&](std::int32_t b, const Vec& x, double& p) {
    double sq = 0.0, sw = 0.0;
    for (std::size_t j : wetted) {
      if (B.body[j] != b) continue;
      const double wj = 1.0 / std::max(wall_cells.domain().separation(B.x[j], x).squaredNorm(), 1e-12 * dx * dx);
      sq += wj * (B.p[j] - eos.rho0 * gravity.dot(B.x[j]));
      sw += wj;
    }
    if (sw <= 0.0) return false;
    p = std::max(sq / sw + eos.rho0 * gravity.dot(x), eos.background);
    return true;
  };
  auto set = [&](SolidParticles& s, Reciprocals& R, std::size_t k, double p) {
    s.p[k] = p;
    s.rho[k] = eos.density(p);
    set_reciprocals(R, static_cast<std::int64_t>(k), s.rho[k], p);
  };
  for (std::size_t k = 0; k < n; ++k) {
    double p;
    if (film_b[k] && film(B.body[k], B.x[k], p)) set(B, RB, k, p);
  }
  for (std::size_t j = 0; j < Wl.size(); ++j) {
    double p;
    if (film_w[j] && film(body_of_wall[j], Wl.x[j], p)) set(Wl, RW, j, p);
  }
  return contacts;
}

void StaticFilmContact::add_solid_pressure_forces(BodyParticles& B, const WallParticles& Wl, const CellList& wall_cells,
                                                  const CellList& body_cells,
                                                  const std::vector<FilmContact>& contacts) const {
  const std::size_t n = B.size();
  // no contacts: no body particle has another solid's particle in its support
  if (!wet || n == 0 || contacts.empty()) return;
  const double d0 = distance * dx;
  const double gap = (distance + 0.5) * dx;
  // the shift that brings a film contact's opening to the contact distance: the other solid's
  // particles moved along the normal, toward the body across a gap, away from it where the
  // solids have pressed closer; none for a contact open wide enough to hold fluid, or flooded
  auto closing = [&](std::int32_t b, std::int32_t other) -> Vec {
    const FilmContact* c = find_contact(contacts, b, other);
    if (c == nullptr || c->flooded || c->normal.squaredNorm() == 0.0 || c->normal_gap >= gap)
      return Vec::Zero();
    return (c->normal_gap - d0) * c->normal;
  };
  std::visit(
      [&](const auto& w) {
        const double reach = w.support * w.h;
        for (std::size_t k = 0; k < n; ++k) {
          const std::int32_t own = B.body[k];
          const Vec shift_walls = closing(own, -1);
          const double rho_k = B.rho[k], m_k = rho_k * B.volume[k], p_rho2_k = B.p[k] / (rho_k * rho_k);
          Vec f = Vec::Zero();
          auto pair = [&](const SolidParticles& s, std::uint32_t j, const Vec& xkj) {
            const double rho_j = s.rho[j];
            f -= (m_k * rho_j * s.volume[j] * (p_rho2_k + s.p[j] / (rho_j * rho_j))) * grad_W(w, xkj, xkj.norm());
          };
          wall_cells.for_each_neighbour(B.x[k], reach, [&](std::uint32_t j, const Vec& xkj, double) {
            pair(Wl, j, Vec(xkj - shift_walls));
          });
          body_cells.for_each_neighbour(B.x[k], reach, [&](std::uint32_t j, const Vec& xkj, double) {
            if (B.body[j] != own) pair(B, j, Vec(xkj - closing(own, B.body[j])));
          });
          B.force[k] += f;
        }
      },
      kernel);
}

}  // namespace particula
