//! The battery's cases: an example, its flags (full and quick), and what is checked, each
//! bound with the reason it is what it is. The quick flags (coarse, short) are what
//! `cargo test` runs on both backends; their bounds are the same, so a quick FAIL is a
//! real one at that resolution.

use crate::examples::Summary;

/// A bound on a measured value.
#[derive(Clone, Copy, Debug)]
pub enum Bound {
    AtMost(f64),
    AtLeast(f64),
    Between(f64, f64),
    /// Measured and shown only.
    Report,
}

impl Bound {
    pub fn holds(&self, v: f64) -> bool {
        match *self {
            Bound::AtMost(b) => v <= b,
            Bound::AtLeast(b) => v >= b,
            Bound::Between(a, b) => (a..=b).contains(&v),
            Bound::Report => true,
        }
    }
    pub fn describe(&self) -> String {
        match *self {
            Bound::AtMost(b) => format!("<= {b}"),
            Bound::AtLeast(b) => format!(">= {b}"),
            Bound::Between(a, b) => format!("in [{a}, {b}]"),
            Bound::Report => "reported".into(),
        }
    }
}

pub type Value = Box<dyn Fn(&Summary) -> Option<f64> + Send + Sync>;

pub struct Check {
    pub what: &'static str,
    pub value: Value,
    pub bound: Bound,
}

/// What a case must do: run and meet its checks, or stop with an error naming one of
/// these words.
pub enum Outcome {
    Runs(Vec<Check>),
    /// Stops with an error naming one of the words, or runs and fails one of the checks:
    /// either way the run does not pass for a good one (nor hang: `--wall-limit`).
    StopsOrFlagged(Vec<&'static str>, Vec<Check>),
}

pub struct Case {
    pub name: &'static str,
    pub example: &'static str,
    pub about: &'static str,
    full: Vec<&'static str>,
    /// The flags `--quick` adds (None: the case is not in the quick battery, where it
    /// would repeat another).
    quick: Option<Vec<&'static str>>,
    /// Flags the full battery's GPU run adds (a coarser resolution where lavapipe would
    /// take too long).
    gpu_full: Vec<&'static str>,
    /// Whether the full and the quick battery run the case on the GPU too.
    pub gpu: (bool, bool),
    pub outcome: Outcome,
}

impl Case {
    pub fn in_quick(&self) -> bool {
        self.quick.is_some()
    }
    pub fn on_gpu(&self, quick: bool) -> bool {
        if quick {
            self.gpu.1
        } else {
            self.gpu.0
        }
    }
    pub fn flags(&self, quick: bool, gpu: bool) -> Vec<String> {
        let mut f: Vec<String> = self.full.iter().map(|s| s.to_string()).collect();
        if quick {
            f.extend(self.quick.iter().flatten().map(|s| s.to_string()));
        } else if gpu {
            f.extend(self.gpu_full.iter().map(|s| s.to_string()));
        }
        if gpu {
            f.extend(["--backend".into(), "gpu".into()]);
        }
        f
    }
}

/// The number at a JSON pointer of the summary (`/energy/max_rise_relative`).
pub fn at(pointer: &'static str) -> Value {
    Box::new(move |s: &Summary| {
        serde_json::Value::Object(s.clone())
            .pointer(pointer)
            .and_then(|v| v.as_f64())
    })
}

fn check(what: &'static str, value: Value, bound: Bound) -> Check {
    Check { what, value, bound }
}

/// The column at rest's checks (any scheme).
fn column_checks(drift: Bound) -> Vec<Check> {
    vec![
        // At rest the only motion is the start's settling: the column compresses by
        // g H / c0^2 = 1/400 of its height within the acoustic time H / c0, a speed of
        // g H / c0 = sqrt(g H) / 20. Twice that is the bound.
        check(
            "largest speed / sqrt(g H)",
            at("/max_speed_over_sqrt_gh"),
            Bound::AtMost(0.1),
        ),
        // "Stays where it started": the end's pressure error exceeds the error at t = 1 s
        // (the settled start) by at most 1 point of percentage, the scatter of the error
        // between samples at this resolution. Molteni-Colagrossi's drift is reported only.
        check(
            "pressure L2 growth after t = 1 s",
            Box::new(|s: &Summary| {
                let end = at("/errors/pressure_l2")(s)?;
                let start = at("/pressure_l2_at_1s")(s)?;
                Some(end - start)
            }),
            drift,
        ),
        check(
            "particles out of the tank",
            at("/escaped_particles"),
            Bound::AtMost(0.0),
        ),
    ]
}

/// The dam break's checks (either scheme, any resolution).
fn dam_break_checks(edac: bool) -> Vec<Check> {
    vec![
        check(
            "particles out of the tank",
            at("/escaped_particles"),
            Bound::AtMost(0.0),
        ),
        // The water hammer of the impact, rho0 c0 v at the front's speed 2 sqrt(g H) =
        // c0 / 10, compresses the fluid by v / c0 = 0.1: no particle should go further.
        // EDAC's density is the kernel sum, which is deficient at the free surface (a
        // splash particle alone sums to a fraction of rho0): shown, not bounded.
        check(
            "largest |rho / rho0 - 1|",
            at("/max_density_deviation"),
            if edac {
                Bound::Report
            } else {
                Bound::AtMost(0.1)
            },
        ),
        // Viscosity and density diffusion only take energy out: the total (kinetic +
        // gravitational + compressive) may rise only by the time integration's error and
        // the walls' pressure extrapolation, which is not exactly conservative. 1 % of
        // the energy exchanged is what a converged run keeps to.
        check(
            "energy rise / energy exchanged",
            at("/energy/max_rise_relative"),
            Bound::AtMost(0.01),
        ),
        // Lobovsky et al. (2014), the experiment whose gauges these are (same tank, 5.366
        // H long): the front reaches P1 at t sqrt(g/H) = 2.4 to 2.5 across repeats; 0.3
        // either side for the front's dependence on resolution.
        check(
            "P1 first arrival, t sqrt(g/H)",
            at("/pressure_sensors/signals/P1/arrival"),
            Bound::Between(2.1, 2.8),
        ),
        // Sampled every 0.01 sqrt(H/g), an impact rises over several samples (Lobovsky's
        // peaks are 0.05 to 0.1 time units wide); a single sample above both neighbours by
        // half the hydrostatic pressure scale is acoustic noise, not the flow.
        check(
            "P1 largest isolated spike / (rho0 g H)",
            at("/pressure_sensors/signals/P1/largest_spike"),
            Bound::AtMost(0.5),
        ),
        check(
            "P2 largest isolated spike / (rho0 g H)",
            at("/pressure_sensors/signals/P2/largest_spike"),
            Bound::AtMost(0.5),
        ),
    ]
}

/// t sqrt(g / H) = 6.45 for H = 0.6 m: the impact, the plunging jet, the second impact.
const DAM_BREAK_END: &str = "1.5950";

#[rustfmt::skip]
pub fn cases() -> Vec<Case> {
    let column = |name, about, extra: Vec<&'static str>, drift, gpu| Case {
        name,
        example: "hydrostatic_water_column_2d",
        about,
        full: [
            vec!["--particles-per-height", "40", "--t-end", "20"],
            extra.clone(),
        ]
        .concat(),
        quick: Some(vec!["--particles-per-height", "12", "--t-end", "1.5"]),
        gpu_full: vec!["--particles-per-height", "20"],
        gpu: (gpu, gpu),
        outcome: Outcome::Runs(column_checks(drift)),
    };
    let dam_break = |name, about, extra: Vec<&'static str>, pph: &'static str| Case {
        name,
        example: "dam_break_2d",
        about,
        full: [
            vec!["--particles-per-height", pph, "--t-end", DAM_BREAK_END],
            extra.clone(),
        ]
        .concat(),
        // The quick battery runs each scheme once (at 10 particles per height).
        quick: (pph == "40").then(|| vec!["--particles-per-height", "10", "--t-end", "0.8"]),
        gpu_full: vec!["--particles-per-height", "20"],
        gpu: (pph == "40", pph == "40" && !extra.contains(&"edac")),
        outcome: Outcome::Runs(dam_break_checks(extra.contains(&"edac"))),
    };
    let plate_large = |name, about, extra: Vec<&'static str>| Case {
        name,
        example: "oscillating_plate_2d",
        about,
        full: [vec!["--velocity-factor", "0.1", "--particles-across", "7"], extra.clone()].concat(),
        quick: Some(vec!["--particles-across", "5", "--periods", "2"]),
        gpu_full: vec![],
        gpu: (false, false),
        outcome: Outcome::Runs(vec![
            // Nothing to dissipate energy: it may not rise by more than the integration's
            // error (the hourglass penalty's own energy is not counted, so its run is
            // held to the same bound with that in it).
            check("energy rise / energy exchanged", at("/energy/max_rise_relative"), Bound::AtMost(0.01)),
            // The residual follows the amplitude, which is constant: over the first and
            // the last period it differs by the sampling's few per cent (1.05 at
            // V_f = 0.01, 0.98 with the penalty); hourglass modes make it grow.
            check(
                "non-affine residual, last period / first",
                at("/non_affine_residual/growth"),
                Bound::AtMost(1.1),
            ),
            check("period error against thin-plate theory", at("/errors/period"), Bound::Report),
        ]),
    };
    vec![
        column(
            "column_at_rest_wcsph",
            "the hydrostatic column for 20 s, WCSPH with Antuono's diffusion",
            vec![],
            Bound::AtMost(0.01),
            true,
        ),
        column(
            "column_at_rest_edac",
            "the hydrostatic column for 20 s, EDAC",
            vec!["--scheme", "edac"],
            Bound::AtMost(0.01),
            false,
        ),
        column(
            "column_at_rest_molteni_colagrossi",
            "the hydrostatic column for 20 s, Molteni-Colagrossi diffusion (known to drift)",
            vec!["--diffusion", "molteni-colagrossi"],
            Bound::Report,
            false,
        ),
        dam_break(
            "dam_break_wcsph_40",
            "TrixiParticles' dam break to t sqrt(g/H) = 6.45, 40 particles per height, WCSPH",
            vec![],
            "40",
        ),
        dam_break(
            "dam_break_wcsph_80",
            "the same at 80 particles per height",
            vec![],
            "80",
        ),
        dam_break(
            "dam_break_edac_40",
            "the dam break, 40 particles per height, EDAC",
            vec!["--scheme", "edac"],
            "40",
        ),
        dam_break(
            "dam_break_edac_80",
            "the dam break, 80 particles per height, EDAC",
            vec!["--scheme", "edac"],
            "80",
        ),
        Case {
            name: "step_limit_cfl_1",
            example: "dam_break_2d",
            about: "the dam break at CFL 1.0 (2N54, 20 particles per height): runs",
            full: vec!["--particles-per-height", "20", "--cfl", "1.0", "--t-end", DAM_BREAK_END],
            quick: Some(vec!["--particles-per-height", "10", "--t-end", "0.8"]),
            gpu_full: vec![],
            gpu: (true, true),
            outcome: Outcome::Runs(vec![
                check(
                    "particles out of the tank",
                    at("/escaped_particles"),
                    Bound::AtMost(0.0),
                ),
                check(
                    "largest |rho / rho0 - 1|",
                    at("/max_density_deviation"),
                    Bound::AtMost(0.1),
                ),
            ]),
        },
        Case {
            name: "step_limit_cfl_3",
            example: "dam_break_2d",
            about: "the dam break at CFL 3: stopped by the watchdog or the crawl guard, or flagged by the dam break's checks; never hangs",
            full: vec![
                "--particles-per-height", "20", "--cfl", "3", "--t-end", DAM_BREAK_END,
                "--wall-limit", "600",
            ],
            quick: Some(vec!["--particles-per-height", "10"]),
            gpu_full: vec![],
            gpu: (true, false),
            outcome: Outcome::StopsOrFlagged(
                vec!["crawling", "non-finite", "wall-time limit"],
                dam_break_checks(false),
            ),
        },
        Case {
            name: "elliptic_drop",
            example: "elliptic_drop_2d",
            about: "Monaghan's elliptic drop (free surface, no gravity) to t = 0.0076 s, 40 particles per radius",
            full: vec!["--particles-per-radius", "40"],
            quick: Some(vec!["--particles-per-radius", "15"]),
            gpu_full: vec![],
            gpu: (true, true),
            outcome: Outcome::Runs(vec![
                // The bound: the semi-major axis against the incompressible
                // solution at t = 0.0076 s within 2 % (Monaghan's own SPH was within
                // about 1 %).
                check(
                    "semi-major axis error at t = 0.0076 s",
                    at("/errors/major_axis"),
                    Bound::AtMost(0.02),
                ),
                // The flow squeezes the lattice along x to minor / R of the spacing; two
                // particles at less than half of that are clumped (the tensile
                // instability at a stretching free surface), not strained.
                check(
                    "smallest pair distance / strained spacing",
                    at("/min_pair_distance_over_strained_spacing"),
                    Bound::AtLeast(0.5),
                ),
                // Inviscid and free: the incompressible solution keeps its kinetic energy;
                // the artificial viscosity and the diffusion only take energy out.
                check(
                    "energy rise / energy exchanged",
                    at("/energy/max_rise_relative"),
                    Bound::AtMost(0.01),
                ),
                check(
                    "energy lost / initial energy",
                    Box::new(|s: &Summary| {
                        let start = at("/energy/initial/total")(s)?;
                        Some((start - at("/energy/final/total")(s)?) / start)
                    }),
                    Bound::Report,
                ),
            ]),
        },
        Case {
            name: "taylor_green_re1000",
            example: "taylor_green_vortex_2d",
            about: "the Taylor-Green vortex at Re = 1000, 50 x 50, to t = 5",
            full: vec!["--reynolds", "1000", "--particles-per-side", "50", "--t-end", "5"],
            quick: Some(vec!["--particles-per-side", "20", "--t-end", "1"]),
            gpu_full: vec!["--particles-per-side", "30"],
            gpu: (true, true),
            // Adami et al. (2013)'s transport velocity follows the exact decay at
            // Re = 1000 within the width of their plotted line, and exists to prevent
            // the clumping of the tensile instability.
            outcome: taylor_green_checks(),
        },
        Case {
            name: "taylor_green_re1000_shifting",
            example: "taylor_green_vortex_2d",
            about: "the same vortex with particle shifting instead of the transport velocity",
            full: vec![
                "--reynolds",
                "1000",
                "--particles-per-side",
                "50",
                "--t-end",
                "5",
                "--shifting",
                "on",
                "--transport-velocity",
                "off",
                "--average-pressure",
                "off",
            ],
            quick: Some(vec!["--particles-per-side", "20", "--t-end", "1"]),
            gpu_full: vec!["--particles-per-side", "30"],
            gpu: (true, true),
            // The transport velocity's case's bounds: shifting is what keeps the
            // distribution uniform here (Sun et al. 2017).
            outcome: taylor_green_checks(),
        },
        Case {
            name: "cavity_re1000",
            example: "lid_driven_cavity_2d",
            about: "the lid-driven cavity at Re = 1000 against Ghia et al.'s centre line",
            full: vec!["--reynolds", "1000", "--particles-per-side", "50", "--t-end", "30"],
            quick: Some(vec!["--particles-per-side", "20", "--t-end", "2"]),
            gpu_full: vec![],
            gpu: (false, false),
            outcome: Outcome::Runs(vec![
                // Ghia's u within 0.1 U everywhere on the centre line: SPH at 50 x 50 is
                // within 0.05 U at Re = 100 (this example); the thin wall layers at
                // Re = 1000 need more particles, so twice that.
                check(
                    "centre-line u, largest difference / U",
                    at("/errors/centerline_u_max"),
                    Bound::AtMost(0.1),
                ),
            ]),
        },
        Case {
            name: "beam_5_across",
            example: "oscillating_beam_2d",
            about: "the Turek-Hron beam at 5 particles across for 10 s (TLSPH)",
            full: vec!["--particles-across", "5", "--t-end", "10"],
            quick: Some(vec!["--particles-across", "3", "--t-end", "1.2"]),
            gpu_full: vec![],
            gpu: (false, true),
            outcome: Outcome::Runs(vec![
                // TrixiParticles at 5 across: amplitude 62.49 mm against the FEM's
                // 65.16 mm (4.1 %), 1.110 Hz against 1.0995 Hz (1.0 %): the bounds are
                // theirs, rounded up.
                check(
                    "tip amplitude error",
                    at("/errors/uy_amplitude"),
                    Bound::AtMost(0.05),
                ),
                check(
                    "tip period error",
                    at("/errors/uy_period"),
                    Bound::AtMost(0.01),
                ),
                // No damping in the model: the budget (kinetic + gravitational + strain)
                // closes to the time integration's error (2N54 at CFL 0.9: far below 1 %
                // of the energy exchanged per period); the hourglass penalty is off.
                check(
                    "energy budget deviation / energy exchanged",
                    at("/energy/max_deviation_relative"),
                    Bound::AtMost(0.02),
                ),
            ]),
        },
        Case {
            name: "plate_vf_0.01",
            example: "oscillating_plate_2d",
            about: "Gray et al.'s oscillating plate, V_f = 0.01 (small amplitude), 7 across, 10 periods (TLSPH)",
            full: vec!["--velocity-factor", "0.01", "--particles-across", "7"],
            quick: Some(vec!["--particles-across", "5", "--periods", "2"]),
            gpu_full: vec![],
            gpu: (true, true),
            outcome: Outcome::Runs(vec![
                // Thin-plate theory leaves out shear and rotary inertia (0.6 % on the period
                // at H / L = 0.1, Timoshenko's correction) and the root's flexibility; SPH
                // adds the smoothing of the clamp and of the surfaces, a particle layer
                // thick (dp = H / 6 at 7 across). Measured here: 0.05 %, 2.9 % and 3.4 %
                // at 5, 7 and 11 across. 5 % is that spread with room for the precision.
                check("period error against thin-plate theory", at("/errors/period"), Bound::AtMost(0.05)),
                check("amplitude error against thin-plate theory", at("/errors/amplitude"), Bound::Report),
                // No damping: the budget (kinetic + strain) closes to the integration's
                // error, far below 1 % with 2N54 at CFL 0.9.
                check(
                    "energy budget deviation / energy exchanged",
                    at("/energy/max_deviation_relative"),
                    Bound::AtMost(0.01),
                ),
            ]),
        },
        plate_large("plate_vf_0.1", "the plate at V_f = 0.1 (tip swings about its own length), no hourglass penalty", vec![]),
        plate_large(
            "plate_vf_0.1_hourglass",
            "the plate at V_f = 0.1 with Ganzenmueller's hourglass penalty (0.05)",
            vec!["--hourglass", "0.05"],
        ),
        Case {
            name: "elastic_plate_water",
            example: "elastic_plate_2d",
            about: "water 0.5 m deep on O'Connor & Rogers' clamped elastic plate, 3 thick, damped to rest (TLSPH + WCSPH)",
            full: vec!["--particles-thick", "3", "--water-height", "0.5", "--periods", "3"],
            quick: Some(vec!["--water-height", "0.25", "--periods", "1.25"]),
            gpu_full: vec![],
            gpu: (false, false),
            outcome: Outcome::Runs(vec![
                // What the water adds to the plate's deflection, over what the analytic
                // plate says it should (the plate's own under-resolution cancels): the
                // hydrostatic load on a wall by Adami's extrapolation is within 1 to 2 %
                // of rho0 g H (the column at rest's pressure error), hence 2 %.
                check("load carried, error", at("/errors/load_carried"), Bound::AtMost(0.02)),
                // At 3 particles through the thickness the plate bends 2 to 3 times too
                // far, with or without water (see the plate alone): reported.
                check("mid-span deflection error", at("/errors/deflection"), Bound::Report),
                check("deflection swing over the last acoustic period / analytic", at("/errors/deflection_swing"), Bound::Report),
                // Damped: the total may not rise beyond the integration's error.
                check("energy rise / energy exchanged", at("/energy/max_rise_relative"), Bound::AtMost(0.01)),
            ]),
        },
        Case {
            name: "elastic_plate_alone_9",
            example: "elastic_plate_2d",
            about: "the same plate alone under its own weight, 9 thick, damped to rest (the structure's own resolution)",
            full: vec!["--particles-thick", "9", "--water-height", "0", "--periods", "20"],
            quick: None,
            gpu_full: vec![],
            gpu: (false, false),
            outcome: Outcome::Runs(vec![
                // Measured here: 194 %, 55 % and 20 % too far at 3, 5 and 9 thick, so the
                // bending converges about as dp^2; no published figure for TLSPH at these
                // resolutions to hold it to: reported.
                check("mid-span deflection error", at("/errors/deflection"), Bound::Report),
            ]),
        },
        Case {
            name: "pipe_flow_10_throughs",
            example: "pipe_flow_2d",
            about: "a uniform inflow into a channel between no-slip walls, 20 across, ten flow-through times: the open ends balance",
            full: vec!["--particles-across", "20", "--t-end", "20"],
            quick: Some(vec!["--particles-across", "10", "--t-end", "6"]),
            // The GPU at the CPU's 20 across (10 minutes on lavapipe): at 10 across ten
            // flow-through times are beyond the characteristic pipe on either backend (the
            // CPU: L2 18.5 %; in f32 the mass in the channel falls by 6 %). Not in the
            // quick battery on the GPU: the host's exchange every step makes it 25 s
            // there, and tests/suite/open_boundaries.rs runs a channel on the GPU already.
            gpu_full: vec![],
            gpu: (true, false),
            outcome: Outcome::Runs(vec![
                // Over the last third the mass that came in left: a zone that drains or
                // piles up shows here first. At 10 across a third of the quick run
                // brings some 200 particles, so 2 % is four of them.
                check(
                    "mass in vs out, last third",
                    at("/errors/mass_balance"),
                    Bound::AtMost(0.02),
                ),
                check(
                    "mass in the channel, change over the last third",
                    Box::new(|s: &Summary| at("/mass_change_last_third")(s).map(f64::abs)),
                    Bound::AtMost(0.01),
                ),
                // The developed parabola in the last quarter, the mean over the last third:
                // 10.8 % at 10 across, 8.9 to 9.1 % at 20 (the characteristic inflow's J3
                // lets the profile sag, README); 15 % says it has not come apart.
                check(
                    "velocity L2 error, last quarter",
                    at("/errors/velocity_l2"),
                    Bound::AtMost(0.15),
                ),
                // Measured -1.3 % at 10 across, -5.0 to -5.3 % at 20.
                check(
                    "flow rate error",
                    at("/errors/flow_rate"),
                    Bound::AtMost(0.1),
                ),
            ]),
        },
        Case {
            name: "vortex_street_re100",
            example: "vortex_street_2d",
            about: "flow past a cylinder at Re = 100 between open ends, 10 particles per diameter, 60 D / U (EDAC, zeroth-order mirroring, transport velocity)",
            full: vec![],
            // Some 30 minutes on two cores: the full battery's alone.
            quick: None,
            gpu_full: vec![],
            gpu: (false, false),
            outcome: Outcome::Runs(vec![
                // The domain holds its fluid: the drain this case had before the transport
                // velocity reached the zones (a tenth per 12 D / U) is what this catches.
                // Measured: -2.2 %, all of it in the first 1.5 s as the wake forms.
                check(
                    "fluid particles, change over the run",
                    Box::new(|s: &Summary| at("/fluid_particle_change")(s).map(f64::abs)),
                    Bound::AtMost(0.05),
                ),
                // Williamson's 0.165 for a cylinder alone, raised by the blockage of 1/8
                // (REFERENCES.md); the range for Re = 100 to 200. Measured: 0.180.
                check("Strouhal number", at("/strouhal"), Bound::Between(0.16, 0.2)),
            ]),
        },
        Case {
            name: "granular_pile_5000",
            example: "dem_rectangular_tank_2d",
            about: "5,040 grains (2D) poured into the tank and settled for 2 s",
            full: vec!["--columns", "80", "--rows", "63", "--radii", "0.0015", "0.0025", "--t-end", "2"],
            // Softer contacts (a tenth of the stiffness) make the quick run's contact time
            // three times longer. Its largest overlap is one collision's, and chaotic: 3 of
            // 32 trajectories reach 1.5 to 1.8 % (README, "The FAILs, explained"). It runs
            // 0.5 s: the contact history's springs give back part of what they store, and at
            // 0.4 s the pile had not settled (late energy 0.0089 on the CPU, 0.0102 on the
            // GPU, against 0.0076 with the regularised forms; 0.0044 and 0.0034 at 0.5 s).
            quick: Some(vec!["--columns", "12", "--rows", "8", "--t-end", "0.5", "--stiffness", "5e5"]),
            gpu_full: vec![],
            // Not on the GPU in the quick battery: lavapipe took 107 to 196 s for it (the
            // CPU 4 s), the largest share of CI's time; the 3D column below keeps DEM on
            // the GPU in the battery, and the granular tests run both backends.
            gpu: (false, false),
            outcome: Outcome::Runs(vec![
                // The bound: contacts stiff enough that no grain sinks into another
                // by more than 1 % of its radius.
                check(
                    "largest overlap / radius",
                    at("/largest_overlap_over_radius"),
                    Bound::AtMost(0.01),
                ),
                // Settled: over the last fifth of the run the kinetic energy stays below
                // 1 % of the potential energy the grains released (restitution 0.5 takes
                // three quarters of a bounce's energy; what is left is creep).
                check(
                    "late kinetic energy / energy released",
                    at("/late_kinetic_energy_over_released"),
                    Bound::AtMost(0.01),
                ),
            ]),
        },
        Case {
            name: "granular_column_3d",
            example: "dem_collapsing_column_3d",
            about: "the 3D column collapsing into a heap, three times its default grain count",
            full: vec!["--column-radius", "0.0865", "--column-height", "0.0865"],
            quick: Some(vec!["--column-radius", "0.02", "--column-height", "0.02", "--t-end", "0.15"]),
            gpu_full: vec![],
            gpu: (false, true),
            outcome: Outcome::Runs(vec![check(
                "largest overlap / radius",
                at("/largest_overlap_over_radius"),
                Bound::AtMost(0.01),
            )]),
        },
    ]
}

/// The Taylor-Green vortex's checks: the decay rate within 10 % of 8 pi^2 / Re, and no
/// two particles nearer than half a spacing (the clumping of the tensile instability).
fn taylor_green_checks() -> Outcome {
    Outcome::Runs(vec![
        check(
            "decay rate error",
            at("/errors/decay_rate"),
            Bound::AtMost(0.1),
        ),
        check(
            "smallest pair distance / dp",
            at("/min_pair_distance_over_spacing"),
            Bound::AtLeast(0.5),
        ),
    ])
}
