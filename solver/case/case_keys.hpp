#pragma once
// Every key of a case file, each declared once (core/case_key.hpp). The parser reads each key
// through its declaration, case/case.hpp takes its defaults from here, the live viewer builds its
// controls from the keys it may change, and `particula keys` prints the table that
// docs/case-files.md holds (unit.test_case_keys fails when the two disagree).
#include <array>
#include <span>
#include <string>
#include <string_view>

#include "core/case_key.hpp"
#include "kernels/kernels.hpp"
#include "physics/density_diffusion.hpp"
#include "physics/models.hpp"
#include "physics/viscosity_models.hpp"

namespace particula::keys {

inline constexpr std::array<std::string_view, 2> negative_pressure_choices{"allow", "clamp"};
inline constexpr std::array<std::string_view, 2> negative_probe_choices{"keep", "clip"};
inline constexpr std::array<std::string_view, 3> initial_choices{"rest", "hydrostatic", "rigid_rotation"};
inline constexpr std::array<std::string_view, 2> motion_choices{"fixed", "rotation"};
inline constexpr std::array<std::string_view, 2> film_choices{"wet", "sealed"};
inline constexpr std::array<std::string_view, 5> shape_choices{"rectangle", "circle", "annulus", "polygon", "tank"};
inline constexpr auto density_choices = names_of(density_model_names);
inline constexpr auto diffusion_choices = DensityDiffusionModels::names;
inline constexpr auto viscosity_choices = ViscosityModels::names;
inline constexpr auto wall_choices = names_of(wall_condition_names);

// [case]
inline constexpr CaseKey case_name{.table = "case",
                                   .name = "name",
                                   .type = KeyType::text,
                                   .meaning = "the case's name (labels, output)",
                                   .fallback_text = "case"};
inline constexpr CaseKey case_description{
    .table = "case", .name = "description", .type = KeyType::text, .meaning = "one line on what the case is"};
inline constexpr CaseKey case_family{.table = "case",
                                     .name = "family",
                                     .type = KeyType::text,
                                     .meaning = "the family of flows whose numerics it shares (docs/numerics.md)"};

// [fluid]
inline constexpr CaseKey rho0{.table = "fluid",
                              .name = "rho0",
                              .type = KeyType::number,
                              .meaning = "reference density",
                              .unit = "kg/m^3",
                              .fallback = 1000.0,
                              .range = Range::positive()};
inline constexpr CaseKey sound_speed{
    .table = "fluid",
    .name = "sound_speed",
    .type = KeyType::number,
    .meaning = "reference sound speed c_s; about 10 x the largest expected speed (Mach <= 0.1)",
    .unit = "m/s",
    .range = Range::positive(),
    .required = true,
    .live = {.offered = true, .label = "sound speed c_s", .slider_min = 0.5, .slider_max = 500.0, .log_scale = true}};
inline constexpr CaseKey gamma{.table = "fluid",
                               .name = "gamma",
                               .type = KeyType::number,
                               .meaning = "Tait exponent",
                               .fallback = 7.0,
                               .range = Range::closed(1.0, 10.0)};
inline constexpr CaseKey mu{
    .table = "fluid",
    .name = "mu",
    .type = KeyType::number,
    .meaning = "dynamic viscosity",
    .unit = "Pa s",
    .range = Range::non_negative(),
    .live = {.offered = true, .label = "viscosity \xce\xbc", .slider_min = 0.0, .slider_max = 10.0, .log_scale = true}};
inline constexpr CaseKey background_pressure{.table = "fluid",
                                             .name = "background_pressure",
                                             .type = KeyType::number,
                                             .meaning = "uniform pressure added to the Tait law (internal flows only)",
                                             .unit = "Pa",
                                             .range = Range::non_negative()};
inline constexpr CaseKey negative_pressure{.table = "fluid",
                                           .name = "negative_pressure",
                                           .type = KeyType::choice,
                                           .meaning = "a negative pressure kept or set to 0",
                                           .fallback_text = "allow",
                                           .choices = negative_pressure_choices};

// [numerics]
inline constexpr CaseKey dx{.table = "numerics",
                            .name = "dx",
                            .type = KeyType::number,
                            .meaning = "particle spacing",
                            .unit = "m",
                            .range = Range::positive(),
                            .required = true};
inline constexpr CaseKey h_over_dx{.table = "numerics",
                                   .name = "h_over_dx",
                                   .type = KeyType::number,
                                   .meaning = "smoothing length h / dx",
                                   .fallback = 1.3,
                                   .range = Range::closed(0.9, 3.0)};
inline constexpr CaseKey kernel{.table = "numerics",
                                .name = "kernel",
                                .type = KeyType::choice,
                                .meaning = "the kernel",
                                .fallback_text = "wendland_c2",
                                .choices = kernel_choices,
                                .live = {.offered = true, .label = "kernel"}};
inline constexpr CaseKey density{.table = "numerics",
                                 .name = "density",
                                 .type = KeyType::choice,
                                 .meaning = "density by the continuity equation or by summation",
                                 .fallback_text = "continuity",
                                 .choices = density_choices,
                                 .live = {.offered = true, .label = "density model"}};
inline constexpr CaseKey density_diffusion{.table = "numerics",
                                           .name = "density_diffusion",
                                           .type = KeyType::number,
                                           .meaning = "delta of the density-diffusion term (continuity only)",
                                           .fallback = 0.1,
                                           .range = Range::closed(0.0, 1.0),
                                           .live = {.offered = true,
                                                    .label = "density diffusion \xce\xb4",
                                                    .slider_min = 0.0,
                                                    .slider_max = 1.0,
                                                    .log_scale = false}};
inline constexpr CaseKey diffusion_model{.table = "numerics",
                                         .name = "diffusion_model",
                                         .type = KeyType::choice,
                                         .meaning = "the density-diffusion term",
                                         .fallback_text = "antuono2010",
                                         .choices = diffusion_choices};
inline constexpr CaseKey viscosity{.table = "numerics",
                                   .name = "viscosity",
                                   .type = KeyType::choice,
                                   .meaning = "physical viscosity: full_stress (paper, Eqs. 17-18), morris1997, none",
                                   .fallback_text = "full_stress",
                                   .choices = viscosity_choices,
                                   .live = {.offered = true, .label = "viscosity model"}};
inline constexpr CaseKey particle_scale_stabilisation{
    .table = "numerics",
    .name = "particle_scale_stabilisation",
    .type = KeyType::number,
    .meaning =
        "factor of the full stress model's particle-scale stabilisation (docs/method.md); 0 gives Eqs. 17-18 alone",
    .fallback = 1.0,
    .range = Range::closed(0.0, 2.0),
    .live = {.offered = true,
             .label = "full-stress stabilisation",
             .slider_min = 0.0,
             .slider_max = 2.0,
             .log_scale = false}};
inline constexpr CaseKey artificial_alpha{.table = "numerics",
                                          .name = "artificial_alpha",
                                          .type = KeyType::number,
                                          .meaning = "alpha of Monaghan 1992's artificial viscosity",
                                          .range = Range::closed(0.0, 10.0),
                                          .live = {.offered = true,
                                                   .label = "artificial viscosity \xce\xb1",
                                                   .slider_min = 0.0,
                                                   .slider_max = 2.0,
                                                   .log_scale = false}};
inline constexpr CaseKey artificial_beta{.table = "numerics",
                                         .name = "artificial_beta",
                                         .type = KeyType::number,
                                         .meaning = "beta of Monaghan 1992's artificial viscosity",
                                         .range = Range::closed(0.0, 10.0)};
inline constexpr CaseKey artificial_solid_factor{.table = "numerics",
                                                 .name = "artificial_solid_factor",
                                                 .type = KeyType::number,
                                                 .meaning =
                                                     "factor on the artificial viscosity of fluid-solid pairs (walls "
                                                     "and bodies); 1 treats a solid neighbour as a fluid one, "
                                                     "0 leaves it out (docs/numerics.md)",
                                                 .fallback = 1.0,
                                                 .range = Range::closed(0.0, 1.0),
                                                 .live = {.offered = true,
                                                          .label = "\xce\xb1 factor against solids",
                                                          .slider_min = 0.0,
                                                          .slider_max = 1.0,
                                                          .log_scale = false}};
inline constexpr CaseKey wall{.table = "numerics",
                              .name = "wall",
                              .type = KeyType::choice,
                              .meaning = "wall condition for the physical viscosity",
                              .fallback_text = "no_slip",
                              .choices = wall_choices};
inline constexpr CaseKey cfl{
    .table = "numerics",
    .name = "cfl",
    .type = KeyType::number,
    .meaning = "acoustic time-step factor: dt = cfl h / (c_s + max|v|)",
    .fallback = 0.25,
    .range = Range::open_closed(0.0, 1.0),
    .live = {.offered = true, .label = "CFL factor", .slider_min = 0.01, .slider_max = 1.0, .log_scale = false}};
inline constexpr CaseKey cfl_viscous{.table = "numerics",
                                     .name = "cfl_viscous",
                                     .type = KeyType::number,
                                     .meaning = "viscous time-step factor: dt = cfl_viscous h^2 / nu",
                                     .fallback = 0.125,
                                     .range = Range::open_closed(0.0, 1.0)};
inline constexpr CaseKey cfl_force{.table = "numerics",
                                   .name = "cfl_force",
                                   .type = KeyType::number,
                                   .meaning = "force time-step factor: dt = cfl_force sqrt(h / max|a|)",
                                   .fallback = 0.25,
                                   .range = Range::open_closed(0.0, 1.0)};
inline constexpr CaseKey dt_max{.table = "numerics",
                                .name = "dt_max",
                                .type = KeyType::number,
                                .meaning = "the largest step",
                                .unit = "s",
                                .fallback = 1.0,
                                .range = Range::positive()};
inline constexpr CaseKey dt_min{.table = "numerics",
                                .name = "dt_min",
                                .type = KeyType::number,
                                .meaning = "below this step the run is unstable",
                                .unit = "s",
                                .fallback = 1e-12,
                                .range = Range::non_negative()};

// [physics]
inline constexpr CaseKey gravity{
    .table = "physics",
    .name = "gravity",
    .type = KeyType::vector,
    .meaning = "[gx, gy]",
    .unit = "m/s^2",
    .fallback_vector = {0.0, -9.81, 0.0},
    .live = {.offered = true, .label = "gravity g_y", .slider_min = -100.0, .slider_max = 100.0, .log_scale = false}};

// [domain]
inline constexpr CaseKey domain_lo{
    .table = "domain",
    .name = "lo",
    .type = KeyType::vector,
    .meaning = "the box's lower corner; without [domain]: the particles' bounding box with margins",
    .unit = "m",
    .required = true};
inline constexpr CaseKey domain_hi{.table = "domain",
                                   .name = "hi",
                                   .type = KeyType::vector,
                                   .meaning = "the box's upper corner",
                                   .unit = "m",
                                   .required = true};
inline constexpr CaseKey domain_periodic{.table = "domain",
                                         .name = "periodic",
                                         .type = KeyType::boolean,
                                         .meaning = "per direction: periodic (wraps) or closed",
                                         .fallback_text = "[false, false]"};

// shape keys, in [[fluid_region]], [[wall]] and [[body]]
inline constexpr CaseKey shape{.table = "shape",
                               .name = "shape",
                               .type = KeyType::choice,
                               .meaning = "rectangle, circle, annulus, polygon; tank for walls only",
                               .fallback_text = "rectangle",
                               .choices = shape_choices};
inline constexpr CaseKey shape_lo{.table = "shape",
                                  .name = "lo",
                                  .type = KeyType::vector,
                                  .meaning = "rectangle or tank (inner box): lower corner",
                                  .unit = "m",
                                  .required = true};
inline constexpr CaseKey shape_hi{.table = "shape",
                                  .name = "hi",
                                  .type = KeyType::vector,
                                  .meaning = "rectangle or tank: upper corner",
                                  .unit = "m",
                                  .required = true};
inline constexpr CaseKey shape_angle{.table = "shape",
                                     .name = "angle",
                                     .type = KeyType::number,
                                     .meaning = "rectangle: rotation about its centre",
                                     .unit = "rad",
                                     .range = Range::closed(-7.0, 7.0)};
inline constexpr CaseKey shape_layers{.table = "shape",
                                      .name = "layers",
                                      .type = KeyType::integer,
                                      .meaning = "tank: wall thickness in particles; 0: one kernel support",
                                      .range = Range::closed(0.0, 50.0)};
inline constexpr CaseKey shape_closed_top{
    .table = "shape", .name = "closed_top", .type = KeyType::boolean, .meaning = "tank: close the top as well"};
inline constexpr CaseKey shape_centre{.table = "shape",
                                      .name = "centre",
                                      .type = KeyType::vector,
                                      .meaning = "circle or annulus: centre",
                                      .unit = "m",
                                      .required = true};
inline constexpr CaseKey shape_radius{.table = "shape",
                                      .name = "radius",
                                      .type = KeyType::number,
                                      .meaning = "circle: radius",
                                      .unit = "m",
                                      .range = Range::positive(),
                                      .required = true};
inline constexpr CaseKey shape_polar_circle{
    .table = "shape",
    .name = "polar",
    .type = KeyType::boolean,
    .meaning = "circle: fill on rings (default false); annulus: on rings (default true)"};
inline constexpr CaseKey shape_polar_annulus{
    .table = "shape", .name = "polar", .type = KeyType::boolean, .meaning = "annulus: fill on rings", .fallback = 1.0};
inline constexpr CaseKey shape_r_inner{.table = "shape",
                                       .name = "r_inner",
                                       .type = KeyType::number,
                                       .meaning = "annulus: inner radius",
                                       .unit = "m",
                                       .range = Range::non_negative(),
                                       .required = true};
inline constexpr CaseKey shape_r_outer{.table = "shape",
                                       .name = "r_outer",
                                       .type = KeyType::number,
                                       .meaning = "annulus: outer radius (above r_inner)",
                                       .unit = "m",
                                       .range = Range::positive(),
                                       .required = true};
inline constexpr CaseKey shape_vertices{.table = "shape",
                                        .name = "vertices",
                                        .type = KeyType::points,
                                        .meaning = "polygon: at least 3 vertices, counter-clockwise",
                                        .unit = "m",
                                        .required = true};

// [[fluid_region]]
inline constexpr CaseKey region_initial{
    .table = "fluid_region",
    .name = "initial",
    .type = KeyType::choice,
    .meaning =
        "rest; hydrostatic (the fluid's own rest state under gravity: the Tait column, "
        "heavier than rho0 g (surface - y) by its compressibility); rigid_rotation",
    .fallback_text = "rest",
    .choices = initial_choices};
inline constexpr CaseKey region_surface{.table = "fluid_region",
                                        .name = "surface",
                                        .type = KeyType::number,
                                        .meaning = "hydrostatic: the free-surface height",
                                        .unit = "m",
                                        .required = true};
inline constexpr CaseKey region_velocity{.table = "fluid_region",
                                         .name = "velocity",
                                         .type = KeyType::vector,
                                         .meaning = "initial velocity (rigid_rotation: added to the rotation)",
                                         .unit = "m/s"};
inline constexpr CaseKey region_omega{.table = "fluid_region",
                                      .name = "omega",
                                      .type = KeyType::number,
                                      .meaning = "rigid_rotation: v = velocity + omega e_z x (x - centre_of_rotation)",
                                      .unit = "rad/s",
                                      .required = true};
inline constexpr CaseKey region_centre_of_rotation{.table = "fluid_region",
                                                   .name = "centre_of_rotation",
                                                   .type = KeyType::vector,
                                                   .meaning = "rigid_rotation: the rotation centre",
                                                   .unit = "m",
                                                   .fallback_text = "the shape's centroid"};
inline constexpr CaseKey region_pressure_at_centre{.table = "fluid_region",
                                                   .name = "pressure_at_centre",
                                                   .type = KeyType::number,
                                                   .meaning =
                                                       "rigid_rotation: p = pressure_at_centre + rho0 omega^2 r^2 / 2; "
                                                       "for a free surface at r = R, -rho0 omega^2 R^2 / 2",
                                                   .unit = "Pa"};

// [[wall]]
inline constexpr CaseKey wall_motion{.table = "wall",
                                     .name = "motion",
                                     .type = KeyType::choice,
                                     .meaning =
                                         "fixed, or rotation (the wall keeps its place and moves "
                                         "tangentially)",
                                     .fallback_text = "fixed",
                                     .choices = motion_choices};
inline constexpr CaseKey wall_omega{.table = "wall",
                                    .name = "omega",
                                    .type = KeyType::number,
                                    .meaning = "rotation: angular velocity",
                                    .unit = "rad/s",
                                    .required = true};
inline constexpr CaseKey wall_centre_of_rotation{.table = "wall",
                                                 .name = "centre_of_rotation",
                                                 .type = KeyType::vector,
                                                 .meaning = "rotation: the centre",
                                                 .unit = "m",
                                                 .fallback_text = "the shape's centroid"};

// [[body]]
inline constexpr CaseKey body_name{.table = "body",
                                   .name = "name",
                                   .type = KeyType::text,
                                   .meaning = "its name in the series",
                                   .fallback_text = "body0, body1, ..."};
inline constexpr CaseKey body_density{.table = "body",
                                      .name = "density",
                                      .type = KeyType::number,
                                      .meaning = "the body's density",
                                      .unit = "kg/m^3",
                                      .range = Range::positive(),
                                      .required = true};
inline constexpr CaseKey body_velocity{
    .table = "body", .name = "velocity", .type = KeyType::vector, .meaning = "initial velocity", .unit = "m/s"};
inline constexpr CaseKey body_angular_velocity{.table = "body",
                                               .name = "angular_velocity",
                                               .type = KeyType::number,
                                               .meaning = "initial angular velocity",
                                               .unit = "rad/s"};
inline constexpr CaseKey body_fixed{.table = "body",
                                    .name = "fixed",
                                    .type = KeyType::boolean,
                                    .meaning = "kinematic: keeps its initial motion, still reports its loads"};
inline constexpr CaseKey body_density_relative{
    .table = "body",
    .name = "density_relative_to_fluid",
    .type = KeyType::boolean,
    .meaning = "starting under a hydrostatic region's surface: the mass is density x area x "
               "rho_f(d) / rho0, the model fluid's density at its centre's depth d, so that density "
               "rho0 floats neutrally as in water (false: density x area)",
    .fallback = 1.0};

// [[probe]]
inline constexpr CaseKey probe_name{.table = "probe",
                                    .name = "name",
                                    .type = KeyType::text,
                                    .meaning = "its name in the series",
                                    .fallback_text = "probe0, probe1, ..."};
inline constexpr CaseKey probe_position{.table = "probe",
                                        .name = "position",
                                        .type = KeyType::vector,
                                        .meaning = "a point probe (or give line)",
                                        .unit = "m",
                                        .required = true};
inline constexpr CaseKey probe_line{.table = "probe",
                                    .name = "line",
                                    .type = KeyType::points,
                                    .meaning = "a segment [[x0, y0], [x1, y1]] sampled at points, averaged",
                                    .unit = "m"};
inline constexpr CaseKey probe_points{.table = "probe",
                                      .name = "points",
                                      .type = KeyType::integer,
                                      .meaning = "line: sample points, both ends included",
                                      .fallback = 10.0,
                                      .range = Range::closed(2.0, 1000.0)};
inline constexpr CaseKey probe_offset_dx{.table = "probe",
                                         .name = "offset_dx",
                                         .type = KeyType::vector,
                                         .meaning = "every point shifted by this many spacings",
                                         .unit = "dx"};
inline constexpr CaseKey probe_smoothing{.table = "probe",
                                         .name = "smoothing",
                                         .type = KeyType::number,
                                         .meaning = "the interpolation's smoothing length over the run's h",
                                         .fallback = 1.0,
                                         .range = Range::closed(0.25, 8.0)};
inline constexpr CaseKey probe_negative{.table = "probe",
                                        .name = "negative",
                                        .type = KeyType::choice,
                                        .meaning = "negative particle pressures kept, or read as 0",
                                        .fallback_text = "keep",
                                        .choices = negative_probe_choices};

// [contact]
inline constexpr CaseKey contact_stiffness{.table = "contact",
                                           .name = "stiffness",
                                           .type = KeyType::number,
                                           .meaning = "spring stiffness per particle pair; 0: m (c_s/h)^2",
                                           .unit = "N/m per m",
                                           .range = Range::non_negative()};
inline constexpr CaseKey contact_distance{.table = "contact",
                                          .name = "distance",
                                          .type = KeyType::number,
                                          .meaning = "contact at distance * dx between centres",
                                          .fallback = 1.0,
                                          .range = Range::closed(0.5, 3.0)};
inline constexpr CaseKey contact_restitution{.table = "contact",
                                             .name = "restitution",
                                             .type = KeyType::number,
                                             .meaning = "normal restitution",
                                             .fallback = 0.2,
                                             .range = Range::open_closed(0.0, 1.0)};
inline constexpr CaseKey contact_friction{.table = "contact",
                                          .name = "friction",
                                          .type = KeyType::number,
                                          .meaning = "Coulomb friction coefficient",
                                          .fallback = 0.3,
                                          .range = Range::closed(0.0, 2.0)};
inline constexpr CaseKey contact_film{.table = "contact",
                                      .name = "film",
                                      .type = KeyType::choice,
                                      .meaning = "wet: the fluid's pressure reaches under a contact (a static film) "
                                                 "and solids near each other feel each other's ghost pressure "
                                                 "(physics/static_film_contact.hpp); sealed: the ghost-fluid coupling "
                                                 "alone, and a contact seals as a suction cup",
                                      .fallback_text = "wet",
                                      .choices = film_choices};

// [output]
inline constexpr CaseKey end_time{.table = "output",
                                  .name = "end_time",
                                  .type = KeyType::number,
                                  .meaning = "the run's end",
                                  .unit = "s",
                                  .range = Range::positive(),
                                  .required = true};
inline constexpr CaseKey interval{.table = "output",
                                  .name = "interval",
                                  .type = KeyType::number,
                                  .meaning = "snapshots and checkpoints every interval, the series ten times as often",
                                  .unit = "s",
                                  .fallback_text = "end_time / 20",
                                  .range = Range::positive()};
inline constexpr CaseKey snapshots{.table = "output",
                                   .name = "snapshots",
                                   .type = KeyType::boolean,
                                   .meaning = "write particle snapshots",
                                   .fallback = 1.0};

// [limits]
inline constexpr CaseKey density_ratio_max{.table = "limits",
                                           .name = "density_ratio_max",
                                           .type = KeyType::number,
                                           .meaning = "the run stops when rho/rho0 leaves [1/r, r]",
                                           .fallback = 1.3,
                                           .range = Range::open_closed(1.0, 10.0)};

inline constexpr CaseKey memory_gb{.table = "limits",
                                   .name = "memory_gb",
                                   .type = KeyType::number,
                                   .meaning = "the most memory a run may take, estimated before any particle is made; 0: 80 % of "
                                              "this machine's memory",
                                   .unit = "GB",
                                   .range = Range::non_negative()};
inline constexpr CaseKey allow_overlaps{.table = "limits",
                                        .name = "allow_overlaps",
                                        .type = KeyType::boolean,
                                        .meaning = "bodies may overlap each other or a wall at the start (else an error)"};

// Every key, in the order of docs/case-files.md.
inline constexpr auto all = std::to_array<const CaseKey*>({&case_name,
                                                           &case_description,
                                                           &case_family,
                                                           &rho0,
                                                           &sound_speed,
                                                           &gamma,
                                                           &mu,
                                                           &background_pressure,
                                                           &negative_pressure,
                                                           &dx,
                                                           &h_over_dx,
                                                           &kernel,
                                                           &density,
                                                           &density_diffusion,
                                                           &diffusion_model,
                                                           &viscosity,
                                                           &particle_scale_stabilisation,
                                                           &artificial_alpha,
                                                           &artificial_beta,
                                                           &artificial_solid_factor,
                                                           &wall,
                                                           &cfl,
                                                           &cfl_viscous,
                                                           &cfl_force,
                                                           &dt_max,
                                                           &dt_min,
                                                           &gravity,
                                                           &domain_lo,
                                                           &domain_hi,
                                                           &domain_periodic,
                                                           &shape,
                                                           &shape_lo,
                                                           &shape_hi,
                                                           &shape_angle,
                                                           &shape_layers,
                                                           &shape_closed_top,
                                                           &shape_centre,
                                                           &shape_radius,
                                                           &shape_polar_circle,
                                                           &shape_r_inner,
                                                           &shape_r_outer,
                                                           &shape_vertices,
                                                           &region_initial,
                                                           &region_surface,
                                                           &region_velocity,
                                                           &region_omega,
                                                           &region_centre_of_rotation,
                                                           &region_pressure_at_centre,
                                                           &wall_motion,
                                                           &wall_omega,
                                                           &wall_centre_of_rotation,
                                                           &body_name,
                                                           &body_density,
                                                           &body_velocity,
                                                           &body_angular_velocity,
                                                           &body_fixed,
                                                           &body_density_relative,
                                                           &probe_name,
                                                           &probe_position,
                                                           &probe_line,
                                                           &probe_points,
                                                           &probe_offset_dx,
                                                           &probe_smoothing,
                                                           &probe_negative,
                                                           &contact_stiffness,
                                                           &contact_distance,
                                                           &contact_restitution,
                                                           &contact_friction,
                                                           &contact_film,
                                                           &end_time,
                                                           &interval,
                                                           &snapshots,
                                                           &density_ratio_max,
                                                           &memory_gb,
                                                           &allow_overlaps});

}  // namespace particula::keys

namespace particula {

// The table of every key as docs/case-files.md holds it (Markdown): table, key, type, meaning
// with unit, default, accepted range or choices, and whether the live viewer changes it.
std::string case_keys_markdown();

}  // namespace particula
