//! The DSL's generated code: conservation of the WCSPH pair terms, and every generated WGSL
//! module passes naga validation.

use sph::methods::boundary::*;
use sph::methods::fluid::*;
use sph::methods::kernels::*;
use sph::methods::wcsph::*;
use sph::scenes::tank::{DensityDiffusion, DensityModel, TankSetup};
use sph::{Kernel, Scene, Vector};

use sph::setups::Random;

/// Total momentum change of a random patch under pressure gradient and viscosity,
/// relative to the sum of the magnitudes of the forces.
fn momentum_imbalance<const D: usize>() -> f64 {
    let dp = 0.1;
    let side: usize = if D == 2 { 14 } else { 6 };
    let mut rng = Random::new(12345 + D as u64);
    let mut x = Vec::new();
    let count = side.pow(D as u32);
    for idx in 0..count {
        let mut c = idx;
        x.push(Vector::<f64, D>::from_fn(|_, _| {
            let i = c % side;
            c /= side;
            (i as f64 + 0.4 * (rng.uniform() - 0.5)) * dp
        }));
    }
    let n = x.len();
    let mut f = WcsphFluid::<f64, D>::new(x);
    f.v = (0..n)
        .map(|_| Vector::from_fn(|_, _| rng.uniform() - 0.5))
        .collect();
    f.rho = (0..n).map(|_| 990.0 + 20.0 * rng.uniform()).collect();
    f.m = (0..n).map(|_| 10.0 * (0.8 + 0.4 * rng.uniform())).collect();
    f.rho0 = 1000.0;
    f.c0 = 20.0;
    f.gamma = 7.0;
    f.alpha = 0.1;
    f.beta = 0.2;
    f.delta = 0.1;
    let mut scene = Scene::<f64, D, WendlandC2>::new(1.3 * dp).unwrap();
    let h = scene.add("fluid", f);
    scene.update(h, (TaitEquationOfState,));
    scene.pairs(
        h,
        h,
        (
            Continuity,
            PressureGradient,
            MonaghanViscosity,
            DensityDiffusionMolteniColagrossi,
        ),
    );
    scene.rhs().unwrap();
    let f = scene.get(h);
    let mut total = Vector::<f64, D>::zeros();
    let mut scale = 0.0;
    for (m, a) in f.m.iter().zip(&f.d_v) {
        total += *a * *m;
        scale += (*a * *m).norm();
    }
    assert!(scale > 0.0);
    total.norm() / scale
}

#[test]
fn wcsph_pair_terms_conserve_linear_momentum_2d() {
    let r = momentum_imbalance::<2>();
    assert!(r < 1e-12, "relative momentum imbalance {r:e}");
}

#[test]
fn wcsph_pair_terms_conserve_linear_momentum_3d() {
    let r = momentum_imbalance::<3>();
    assert!(r < 1e-12, "relative momentum imbalance {r:e}");
}

fn validate(name: &str, source: &str) {
    let module = naga::front::wgsl::parse_str(source).unwrap_or_else(|e| {
        panic!(
            "{name}: WGSL does not parse:\n{}\n{source}",
            e.emit_to_string(source)
        )
    });
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    )
    .validate(&module)
    .unwrap_or_else(|e| panic!("{name}: WGSL does not validate: {e:?}\n{source}"));
}

fn validate_tank<K: Kernel>(setup: &TankSetup) -> usize {
    let tank = setup.build::<f32, K>().unwrap();
    let modules = tank.scene.wgsl_modules();
    for (name, src) in &modules {
        validate(name, src);
    }
    modules.len()
}

#[test]
fn every_generated_wgsl_module_validates() {
    let mut count = 0;
    let base = TankSetup::martin_moyce(8);
    for diffusion in [
        DensityDiffusion::None,
        DensityDiffusion::MolteniColagrossi,
        DensityDiffusion::Antuono,
    ] {
        for alpha in [0.0, 0.02] {
            let s = TankSetup {
                diffusion,
                alpha,
                ..base.clone()
            };
            count += validate_tank::<WendlandC2>(&s);
        }
    }
    let s = TankSetup {
        density: DensityModel::Summation,
        ..base.clone()
    };
    count += validate_tank::<WendlandC4>(&s);
    count += validate_tank::<CubicSpline>(&base);
    count += validate_tank::<QuinticSpline>(&base);
    assert!(count >= 40, "{count} modules validated");
}

#[test]
fn generated_wgsl_validates_in_3d_and_names_only_the_scene_terms() {
    let x = vec![Vector::<f32, 3>::zeros(); 4];
    let mut scene = Scene::<f32, 3, WendlandC2>::new(0.1).unwrap();
    let mut fluid = WcsphFluid::<f32, 3>::new(x.clone());
    fluid.rho = vec![1000.0; 4];
    fluid.m = vec![1.0; 4];
    let mut wall = WallBoundary::<f32, 3>::new(x);
    wall.m = vec![1.0; 4];
    let f = scene.add("fluid", fluid);
    let w = scene.add("wall", wall);
    scene.update(f, (TaitEquationOfState,));
    scene.pairs(w, f, (AdamiPressureSums,));
    scene.update(w, (AdamiPressureExtrapolation,));
    scene.pairs(f, f, (DensityGradientSums,));
    scene.update(f, (RenormalisedDensityGradient,));
    scene.pairs(
        f,
        f,
        (Continuity, PressureGradient, DensityDiffusionAntuono),
    );
    scene.pairs(f, w, (Continuity, PressureGradient));
    scene.update(f, (Gravity,));
    let modules = scene.wgsl_modules();
    for (name, src) in &modules {
        validate(name, src);
        assert!(
            !src.contains("pair_monaghan_viscosity"),
            "{name}: a term the scene does not name is in its WGSL"
        );
    }
    assert!(modules
        .iter()
        .any(|(_, s)| s.contains("fn pair_density_diffusion_antuono(")));
}

/// Granular scenes: every pass's WGSL validates (2D and 3D, both contact laws, with and
/// without friction, contact history and rolling), a frictionless scene names no friction
/// term in its WGSL and stores no spin, a scene with friction stores one, and only a scene
/// with contact history stores (and composes) the tangential springs, and the rolling
/// springs where it has rolling resistance.
#[test]
fn granular_wgsl_validates_and_spin_exists_only_with_friction() {
    use sph::scenes::granular::{ContactLaw, GrainMaterial};
    use sph::scenes::granular_cases::{ColumnSetup, RockTankSetup};
    let mut count = 0;
    for law in [
        ContactLaw::Linear { stiffness: 1e6 },
        ContactLaw::Hertz {
            young: 1e7,
            poisson: 0.3,
        },
    ] {
        for (friction, contact_history, rolling) in [
            (0.0, false, 0.0),
            (0.5, false, 0.0),
            (0.5, false, 0.2),
            (0.5, true, 0.0),
            (0.5, true, 0.2),
        ] {
            let material = GrainMaterial {
                density: 2500.0,
                law,
                restitution: 0.5,
                friction,
                contact_history,
                rolling,
                damping: 1.0,
            };
            // (Hertz is a law of spheres: 3D only.)
            let linear = matches!(law, ContactLaw::Linear { .. });
            let tank_material = GrainMaterial {
                law: ContactLaw::Linear { stiffness: 1e6 },
                ..material
            };
            let mut tank = RockTankSetup {
                material: tank_material,
                ..RockTankSetup::default()
            }
            .build::<f32, WendlandC2>()
            .unwrap();
            let hertz_2d = RockTankSetup {
                material,
                ..RockTankSetup::default()
            }
            .build::<f32, WendlandC2>();
            assert_eq!(hertz_2d.is_ok(), linear);
            let column = ColumnSetup {
                material,
                ..ColumnSetup::default()
            }
            .build::<f32, WendlandC2>()
            .unwrap();
            for scene_modules in [tank.scene.wgsl_modules(), column.scene.wgsl_modules()] {
                let mut all = String::new();
                for (name, src) in &scene_modules {
                    validate(name, src);
                    count += 1;
                    all.push_str(src);
                }
                assert_eq!(
                    all.contains("friction("),
                    friction > 0.0,
                    "friction in the WGSL is not what the scene names"
                );
                let (regularised, spring) = (
                    rolling > 0.0 && !contact_history,
                    rolling > 0.0 && contact_history,
                );
                assert_eq!(all.contains("rolling_resistance("), regularised);
                assert_eq!(all.contains("rolling_spring("), spring);
                assert_eq!(all.contains("contact_store_d_roll("), spring);
                assert_eq!(all.contains("spring_friction("), contact_history);
                assert_eq!(all.contains("contact_store_d_spring("), contact_history);
                assert_eq!(
                    all.contains("contact_store_d_wall_spring("),
                    contact_history
                );
                assert!(all.contains("velocity_damping("));
            }
            tank.scene.prepare().unwrap();
            let g = tank.scene.get(tank.grains);
            assert_eq!(g.spin.len(), if friction > 0.0 { g.x.len() } else { 0 });
            assert_eq!(g.d_spin.len(), g.spin.len());
            // The tangential springs (values, keys, rates, every slot) only with contact
            // history.
            let springs = if contact_history { g.x.len() } else { 0 };
            for (values, keys, rates) in [
                (&g.spring_0, &g.spring_key_0, &g.d_spring_0),
                (&g.spring_11, &g.spring_key_11, &g.d_spring_11),
                (&g.wall_spring_2, &g.wall_spring_key_2, &g.d_wall_spring_2),
            ] {
                assert_eq!(
                    (values.len(), keys.len(), rates.len()),
                    (springs, springs, springs)
                );
            }
            let rolls = if contact_history && rolling > 0.0 {
                g.x.len()
            } else {
                0
            };
            for (values, keys, rates) in [
                (&g.roll_0, &g.roll_key_0, &g.d_roll_0),
                (&g.wall_roll_2, &g.wall_roll_key_2, &g.d_wall_roll_2),
            ] {
                assert_eq!(
                    (values.len(), keys.len(), rates.len()),
                    (rolls, rolls, rolls)
                );
            }
        }
    }
    assert!(count >= 20, "{count} modules validated");
}

/// The terms a scene's WGSL modules define (`fn pair_NAME(` and `fn update_NAME(`).
fn wgsl_terms<T: sph::Real, const D: usize, K: Kernel>(
    scene: &Scene<T, D, K>,
) -> std::collections::BTreeSet<String> {
    let mut defined = std::collections::BTreeSet::new();
    for (_, src) in scene.wgsl_modules() {
        for line in src.lines() {
            for prefix in ["fn pair_", "fn update_"] {
                if let Some(rest) = line.strip_prefix(prefix) {
                    defined.insert(rest.split('(').next().unwrap().to_string());
                }
            }
        }
    }
    defined
}

/// The WGSL composed for a scene defines exactly the terms the scene names, no more and
/// no fewer, and its storage holds only the fields those terms use: without Antuono's
/// density diffusion no density gradient or correction matrix, without the transport
/// velocity no advection velocity or background acceleration, without summation density
/// no kernel sum.
#[test]
fn scene_wgsl_and_storage_hold_exactly_the_named_terms() {
    let plain = TankSetup {
        alpha: 0.0,
        diffusion: DensityDiffusion::None,
        ..TankSetup::dam_break(8)
    };
    // Surface tension's and shifting's fields too: these tanks name neither.
    let tvf_and_summation = [
        "a_tv",
        "v_adv",
        "rho_sum",
        "colour",
        "normal",
        "unit_normal",
        "curvature_sum",
        "curvature_weight",
        "shift_sum",
        "position_divergence",
        "concentration_gradient",
        "surface_neighbours",
        "shift_velocity",
    ];
    let antuono = ["grad_rho_raw", "correction", "grad_rho"];
    let cases: [(&str, TankSetup, Vec<&str>, Vec<&str>); 3] = [
        (
            "pressure only",
            plain.clone(),
            [&antuono[..], &tvf_and_summation[..]].concat(),
            vec![],
        ),
        (
            "Molteni-Colagrossi",
            TankSetup::dam_break(8),
            [&antuono[..], &tvf_and_summation[..]].concat(),
            vec![],
        ),
        (
            "Antuono",
            TankSetup::hydrostatic(8),
            tvf_and_summation.to_vec(),
            antuono.to_vec(),
        ),
    ];
    for (name, setup, absent, present) in cases {
        let mut tank = setup.build::<f32, WendlandC2>().unwrap();
        let named: std::collections::BTreeSet<String> =
            tank.scene.terms().iter().map(|t| t.to_string()).collect();
        assert_eq!(
            wgsl_terms(&tank.scene),
            named,
            "{name}: WGSL terms against the scene's"
        );
        tank.scene.prepare().unwrap();
        let n = tank.positions().len();
        for field in absent {
            let len = tank.scene.field(tank.fluid, field).unwrap().len();
            assert_eq!(len, 0, "{name}: `{field}` is stored but no term uses it");
        }
        for field in present {
            let len = tank.scene.field(tank.fluid, field).unwrap().len();
            assert_eq!(len, n, "{name}: `{field}` is used but not stored");
        }
    }
}

/// Surface tension is in a scene's WGSL and storage only where the scene names it, and
/// then only its model's: Morris's droplet stores the colour, normals and curvature sums;
/// on a free surface, the same but the colour, and the curvature's mean; Akinci's the
/// normal alone (on a floor, also its wall terms); the repulsive-wall dam break none of
/// them.
#[test]
fn surface_tension_is_stored_only_where_a_scene_names_it() {
    use sph::methods::surface_tension::SurfaceTensionModel as M;
    use sph::scenes::droplet::DropletSetup;
    let morris = [
        "colour",
        "normal",
        "unit_normal",
        "curvature_sum",
        "curvature_weight",
        "mean_curvature_sum",
        "mean_curvature_weight",
    ];
    let free_surface = &morris[1..];
    for (model, present) in [
        (M::Morris, &morris[..5]),
        (M::MorrisFreeSurface, free_surface),
        (M::Akinci, &["normal"][..]),
    ] {
        let mut d = DropletSetup::square(model, 8)
            .build::<f32, 2, QuinticSpline>()
            .unwrap();
        let named: std::collections::BTreeSet<String> =
            d.scene.terms().iter().map(|t| t.to_string()).collect();
        assert_eq!(
            wgsl_terms(&d.scene),
            named,
            "{model:?}: WGSL terms against the scene's"
        );
        d.scene.prepare().unwrap();
        let n = d.scene.positions(d.fluid).len();
        for field in morris {
            let len = d.scene.field(d.fluid, field).unwrap().len();
            let expected = if present.contains(&field) { n } else { 0 };
            assert_eq!(
                len, expected,
                "{model:?}: `{field}` stored for {len} of {n}"
            );
        }
    }
    // Akinci's drop on a floor adds the wall's part of the normals, the adhesion and the
    // floor's clipped pressure, which the free drop does not name.
    let wall_terms = [
        "akinci_wall_normal",
        "akinci_adhesion",
        "clip_negative_wall_pressure",
    ];
    for (setup, on_floor) in [
        (DropletSetup::square(M::Akinci, 8), false),
        (DropletSetup::on_floor(8, 1.0), true),
    ] {
        let d = setup.build::<f32, 2, QuinticSpline>().unwrap();
        let named: std::collections::BTreeSet<String> =
            d.scene.terms().iter().map(|t| t.to_string()).collect();
        assert_eq!(wgsl_terms(&d.scene), named, "on a floor: {on_floor}");
        for term in wall_terms {
            assert_eq!(
                named.contains(term),
                on_floor,
                "`{term}`, on a floor: {on_floor}"
            );
        }
    }
    let mut tank = TankSetup {
        walls: sph::scenes::tank::WallModel::Repulsive,
        ..TankSetup::dam_break(8)
    }
    .build::<f32, WendlandC2>()
    .unwrap();
    tank.scene.prepare().unwrap();
    for field in morris {
        let len = tank.scene.field(tank.fluid, field).unwrap().len();
        assert_eq!(len, 0, "repulsive walls: `{field}` is stored");
    }
}

/// Shifting is in a scene's WGSL and storage only where the scene names it, and then only
/// its model's: the dam break with free-surface detection stores the counts of surface and
/// wall neighbours, the periodic Taylor-Green vortex (shifting everywhere) does not;
/// neither stores surface tension's fields.
#[test]
fn shifting_is_stored_only_where_a_scene_names_it() {
    use sph::scenes::taylor_green::TaylorGreenSetup;
    let shifting = [
        "shift_sum",
        "position_divergence",
        "concentration_gradient",
        "shift_velocity",
        "v_adv",
    ];
    let mut tank = TankSetup {
        shifting: true,
        ..TankSetup::dam_break(8)
    }
    .build::<f32, WendlandC2>()
    .unwrap();
    let mut tg = TaylorGreenSetup::new(8);
    tg.model.transport_velocity = false;
    tg.model.shifting = true;
    let mut tg = tg.build::<f32, WendlandC2>().unwrap();
    for (name, scene, fluid, vicinity) in [
        ("dam break", &mut tank.scene, tank.fluid, true),
        ("Taylor-Green", &mut tg.scene, tg.fluid, false),
    ] {
        let named: std::collections::BTreeSet<String> =
            scene.terms().iter().map(|t| t.to_string()).collect();
        assert_eq!(
            wgsl_terms(scene),
            named,
            "{name}: WGSL terms against the scene's"
        );
        scene.prepare().unwrap();
        let n = scene.positions(fluid).len();
        let stored = |f: &str| scene.field(fluid, f).unwrap().len();
        for field in shifting {
            assert_eq!(stored(field), n, "{name}: `{field}` is used but not stored");
        }
        let count = if vicinity { n } else { 0 };
        for field in ["surface_neighbours", "wall_neighbours"] {
            assert_eq!(stored(field), count, "{name}: {field}");
        }
        for field in ["a_tv", "colour", "normal", "curvature_sum"] {
            assert_eq!(stored(field), 0, "{name}: `{field}` is stored");
        }
    }
}

/// A `#[param]` starts unset: a scene whose terms read one nobody set is refused at
/// prepare, naming the system and the parameter (a silent zero gave the wall's density
/// `powf(x, 1 / 0)` for a forgotten gamma). A parameter with a declared default (the
/// wall's `p_bg`, 0) or one no term reads is no error.
#[test]
fn a_parameter_nobody_set_is_refused_at_prepare() {
    let x: Vec<Vector<f64, 2>> = (0..49)
        .map(|i| Vector::<f64, 2>::new((i % 7) as f64 * 0.1, (i / 7) as f64 * 0.1))
        .collect();
    let mut scene = Scene::<f64, 2, WendlandC2>::new(0.13).unwrap();
    let mut fluid = WcsphFluid::<f64, 2>::new(x.clone());
    fluid.rho = vec![1000.0; 49];
    fluid.m = vec![10.0; 49];
    (fluid.rho0, fluid.c0, fluid.gamma) = (1000.0, 10.0, 7.0);
    let mut wall = WallBoundary::<f64, 2>::new(x.iter().map(|x| x.add_scalar(-1.0)).collect());
    wall.m = vec![10.0; 49];
    (wall.rho0, wall.c0) = (1000.0, 10.0);
    let f = scene.add("fluid", fluid);
    let w = scene.add("wall", wall);
    scene.update(f, (TaitEquationOfState,));
    scene.pairs(w, f, (AdamiPressureSums,));
    scene.update(w, (AdamiPressureExtrapolation,));
    scene.pairs(f, f, (Continuity, PressureGradient));
    scene.pairs(f, w, (Continuity, PressureGradient));
    let e = scene.prepare().unwrap_err().to_string();
    assert!(
        e.contains("parameter `gamma` of system `wall`") && e.contains("never set"),
        "{e}"
    );
    scene.get_mut(w).gamma = 7.0;
    scene.prepare().unwrap();
}

/// A pass that reads a computed field no earlier pass writes is refused at prepare,
/// naming the pass, the field and the system: here the fluid's pressure gradient reads
/// the wall's pressure and density, but the wall's extrapolation passes were left out, so it would
/// read zero. A field declared `#[aux(or_zero)]` (the wall's velocity, zero on a
/// free-slip wall) is no error.
#[test]
fn a_pass_reading_a_field_no_earlier_pass_writes_is_refused() {
    let x: Vec<Vector<f64, 2>> = (0..49)
        .map(|i| Vector::<f64, 2>::new((i % 7) as f64 * 0.1, (i / 7) as f64 * 0.1))
        .collect();
    let build = |with_wall_passes: bool| {
        let mut scene = Scene::<f64, 2, WendlandC2>::new(0.13).unwrap();
        let mut fluid = WcsphFluid::<f64, 2>::new(x.clone());
        fluid.rho = vec![1000.0; 49];
        fluid.m = vec![10.0; 49];
        (fluid.rho0, fluid.c0, fluid.gamma, fluid.nu) = (1000.0, 10.0, 7.0, 1e-3);
        let mut wall = WallBoundary::<f64, 2>::new(x.iter().map(|x| x.add_scalar(-1.0)).collect());
        wall.m = vec![10.0; 49];
        (wall.rho0, wall.c0, wall.gamma) = (1000.0, 10.0, 7.0);
        let f = scene.add("fluid", fluid);
        let w = scene.add("wall", wall);
        scene.update(f, (TaitEquationOfState,));
        if with_wall_passes {
            scene.pairs(w, f, (AdamiPressureSums,));
            scene.update(w, (AdamiPressureExtrapolation,));
        }
        scene.pairs(f, f, (Continuity, PressureGradient));
        scene.pairs(f, w, (Continuity, PressureGradient, MorrisViscosity));
        scene
    };
    let e = build(false).prepare().unwrap_err().to_string();
    assert!(
        e.contains("pair fluid <- wall")
            && (e.contains("`p` of `wall`") || e.contains("`rho` of `wall`"))
            && e.contains("no earlier pass writes"),
        "{e}"
    );
    build(true).prepare().unwrap();
}

/// A system with no velocity, whose step is bounded by a formula of its own: a cooling
/// rod, d temp / dt = -kappa temp, with the bound cfl m / kappa per particle (m differs
/// per particle, so the least is one particle's, in a later GPU workgroup than the first).
#[sph::system]
pub struct Rod {
    #[position]
    pub x: Vector,
    #[state]
    pub temp: Real,
    #[constant]
    pub m: Real,
    #[param]
    pub kappa: Real,
    #[aux]
    pub flux: Real,
}

#[sph::update]
pub fn cooling(a: &mut Rod) {
    a.d_temp -= a.kappa * a.temp;
}

#[sph::step_limit]
pub fn cooling_step(a: &Rod, k: &Step) -> Real {
    k.cfl * a.m / a.kappa
}

/// A bound from a computed field no pass computes.
#[sph::step_limit]
pub fn flux_step(a: &Rod, k: &Step) -> Real {
    k.cfl / a.flux
}

/// Two rods of 200 particles, the least bound at particle `least_at` of the second.
fn rods<T: sph::Real>(least: f64, least_at: usize) -> Scene<T, 2, WendlandC2> {
    let mut scene = Scene::<T, 2, WendlandC2>::new(0.01).unwrap();
    for (name, base) in [("first", 3e-3), ("second", 2e-3)] {
        let x = (0..200)
            .map(|i| Vector::<T, 2>::new(T::of(0.01 * i as f64), T::zero()))
            .collect();
        let mut rod = Rod::<T, 2>::new(x);
        rod.temp = vec![T::of(1.0); 200];
        rod.m = (0..200).map(|i| T::of(base * (1.0 + i as f64))).collect();
        if name == "second" {
            rod.m[least_at] = T::of(least);
        }
        rod.kappa = T::of(1.0);
        let r = scene.add(name, rod);
        scene.update(r, (Cooling,));
        scene.step_limit(r, CoolingStep);
    }
    scene
}

/// Each system's step limit bounds the step and the scene takes the least over every
/// particle of every system, on both backends; `at_most` caps it; `StepSize::fixed`
/// ignores the limits; a bound that is not a positive number stops the run.
fn step_limits_bound_the_step<T: sph::Real>(backend: sph::integrators::Backend) {
    use sph::integrators::{run_on, Integrator, StepSize};
    let run = |rule: StepSize, least: f64, t_end: f64| {
        let mut scene = rods::<T>(least, 150);
        run_on(
            backend,
            &mut scene,
            Integrator::CarpenterKennedy2N54,
            rule,
            t_end,
            &mut [],
        )
    };
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-6 * b;
    // cfl 0.5, the least m 1e-3 (the second rod's particle 150): dt = 5e-4.
    let stats = run(StepSize::cfl(0.5), 1e-3, 5e-3).unwrap();
    assert!(close(stats.max_dt, 5e-4), "{stats:?}");
    assert!(stats.time_steps >= 10, "{stats:?}");
    let capped = run(StepSize::cfl(0.5).at_most(2e-4), 1e-3, 2e-3).unwrap();
    assert!(close(capped.max_dt, 2e-4), "{capped:?}");
    let fixed = run(StepSize::fixed(1e-3), 1e-3, 5e-3).unwrap();
    assert!(close(fixed.max_dt, 1e-3), "{fixed:?}");
    // Without the small particle, the second rod's least is its first (2e-3), below the
    // first rod's (3e-3).
    let second = run(StepSize::cfl(0.5), 1.0, 1e-2).unwrap();
    assert!(close(second.max_dt, 1e-3), "{second:?}");
    let e = run(StepSize::cfl(0.5), 0.0, 5e-3).unwrap_err().to_string();
    assert!(e.contains("step size became 0"), "{e}");
    // A limit that reads a computed field no pass writes is refused at prepare.
    let mut scene = rods::<T>(1e-3, 150);
    let first = scene.handle::<Rod<T, 2>>(0).unwrap();
    scene.step_limit(first, FluxStep);
    let e = scene.prepare().unwrap_err().to_string();
    assert!(
        e.contains("step limit `flux_step` of `first` reads `flux`, which no pass writes"),
        "{e}"
    );
}

on_both_backends!(step_limits_bound_the_step);

/// A fluid of a user's own (as their crate would declare it): the fields the built-in WCSPH
/// and wall terms read, by their names and kinds, and a power-law viscosity of its own.
#[sph::system]
pub struct PowerLawFluid {
    #[position]
    pub x: Vector,
    #[velocity]
    pub v: Vector,
    #[state]
    pub rho: Real,
    #[constant]
    pub m: Real,
    #[aux]
    pub p: Real,
    #[param]
    pub rho0: Real,
    #[param]
    pub c0: Real,
    #[param]
    pub gamma: Real,
    #[param(default = 0.0)]
    pub p_bg: Real,
    #[param(default = 0.0)]
    pub g: Vector,
    /// The power law's consistency (m^2 s^(n-2)) and flow index n: nu = K |shear|^(n-1).
    #[param(default = 0.0)]
    pub consistency: Real,
    #[param(default = 1.0)]
    pub flow_index: Real,
}

/// Morris' viscosity with the power law's apparent viscosity at the pair's shear rate.
#[sph::pair]
pub fn power_law_viscosity(a: &mut PowerLawFluid, b: &PowerLawFluid, k: &Pair) {
    let shear = norm(k.v_ab) / max(k.r, 0.1 * k.h);
    let nu = a.consistency * powf(max(shear, 1e-6), a.flow_index - 1.0);
    a.d_v +=
        2.0 * b.m * nu / b.rho * dot(k.r_ab, k.grad_w) / (k.r * k.r + 0.01 * k.h * k.h) * k.v_ab;
}

/// A column of 10 x 10 particles settling on a floor of dummy particles, as a WCSPH fluid
/// or as the user's fluid, with the same built-in terms (Tait, continuity, pressure
/// gradient, gravity, Adami's walls), plus the user's viscosity where `viscous`.
fn column<T: sph::Real>(users: bool, viscous: bool) -> (Scene<T, 2, WendlandC2>, f64) {
    use sph::setups::lattice;
    let dp = 0.02;
    let tait = TaitFluid {
        rho0: 1000.0,
        c0: 20.0,
        gamma: 7.0,
    };
    let g = Vector::<T, 2>::new(T::zero(), T::of(-9.81));
    let fluid = tait.fluid::<T, 2>(
        lattice(dp, [0.5 * dp, 0.5 * dp], [10, 10]).unwrap(),
        dp * dp,
        |_| 0.0,
    );
    let walls = tait.walls(
        lattice(dp, [-2.5 * dp, -2.5 * dp], [16, 3]).unwrap(),
        dp * dp,
        g,
    );
    let mut scene = Scene::<T, 2, WendlandC2>::new(1.3 * dp).unwrap();
    let w = scene.add("walls", walls);
    // The same built-in passes for either fluid.
    macro_rules! built_in_passes {
        ($f:expr) => {
            scene.update($f, (TaitEquationOfState,));
            add_wall(&mut scene, w, $f, false, false);
            scene.pairs($f, $f, (Continuity, PressureGradient));
            scene.pairs($f, w, (Continuity, PressureGradient));
            scene.update($f, (Gravity,));
        };
    }
    if users {
        let mut own = PowerLawFluid::<T, 2>::new(fluid.x.clone());
        own.rho = fluid.rho.clone();
        own.m = fluid.m.clone();
        (own.rho0, own.c0, own.gamma, own.g) = (fluid.rho0, fluid.c0, fluid.gamma, g);
        own.consistency = T::of(if viscous { 0.2 } else { 0.0 });
        own.flow_index = T::of(0.5);
        let f = scene.add("fluid", own);
        built_in_passes!(f);
        if viscous {
            scene.pairs(f, f, (PowerLawViscosity,));
        }
    } else {
        let mut fluid = fluid;
        fluid.g = g;
        let f = scene.add("fluid", fluid);
        built_in_passes!(f);
    }
    (scene, dp)
}

/// The built-in terms serve a system they do not list: the user's fluid, run through them,
/// moves exactly as the built-in WCSPH fluid does (bit for bit on the CPU, to rounding on
/// the GPU), and the user's own viscosity term composes with them (it dissipates).
fn built_in_terms_serve_a_users_fluid<T: sph::Real>(backend: sph::integrators::Backend) {
    use sph::integrators::{run_on, Integrator, StepSize};
    let settle = |users: bool, viscous: bool| {
        let (mut scene, dp) = column::<T>(users, viscous);
        let rule = StepSize::fixed(1e-4);
        run_on(
            backend,
            &mut scene,
            Integrator::CarpenterKennedy2N54,
            rule,
            0.02,
            &mut [],
        )
        .unwrap();
        let i = scene.index_of("fluid").unwrap();
        let x = scene.positions(i).to_vec();
        let kinetic: f64 = match scene.field(i, "v") {
            Some(sph::FieldData::Vector(v)) => v.iter().map(|v| v.norm_squared().f64()).sum(),
            _ => panic!("the fluid has a velocity"),
        };
        (x, kinetic, dp)
    };
    let (builtin, k_builtin, dp) = settle(false, false);
    let (own, k_own, _) = settle(true, false);
    let largest = builtin
        .iter()
        .zip(&own)
        .map(|(a, b)| (a - b).norm().f64())
        .fold(0.0, f64::max);
    match backend {
        sph::integrators::Backend::Cpu => assert_eq!(largest, 0.0, "{largest}"),
        sph::integrators::Backend::Gpu => assert!(largest <= 1e-4 * dp, "{largest}"),
    }
    // The column has moved (the comparison is not of two runs standing still).
    let fallen = builtin[0].y.f64() - 0.5 * dp;
    assert!(
        fallen.abs() > 1e-4 * dp && k_builtin > 0.0,
        "{fallen} {k_builtin}"
    );
    let (_, k_viscous, _) = settle(true, true);
    assert!(k_viscous < 0.9 * k_own, "{k_viscous} {k_own}");
}

on_both_backends!(built_in_terms_serve_a_users_fluid);

/// The catalogue of terms (`docs/terms.md`) holds every term the methods declare and is
/// what the code generates (`SPH_UPDATE_SNAPSHOTS=1` rewrites it).
#[test]
fn the_catalogue_of_terms_is_current() {
    use sph::methods::catalogue::{catalogue, markdown};
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut declared = Vec::new();
    let mut dirs = vec![root.join("methods/src")];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            let mut lines = text.lines();
            while let Some(line) = lines.next() {
                let line = line.trim();
                // A term: its attribute, or a macro that declares one (DEM's contact
                // terms), then the line with its name.
                let term = ["#[pair]", "#[update]", "#[step_limit]"].contains(&line)
                    || line.ends_with("_contact_term! {");
                if !term {
                    continue;
                }
                let next = lines
                    .by_ref()
                    .map(str::trim)
                    .find(|l| !l.starts_with("///"));
                let name = next
                    .unwrap_or_default()
                    .trim_start_matches("pub ")
                    .trim_start_matches("fn ")
                    .split(['(', '<'])
                    .next()
                    .unwrap();
                declared.push(name.to_string());
            }
        }
    }
    let mut listed: Vec<String> = catalogue()
        .into_iter()
        .flat_map(|(_, terms)| terms.into_iter().map(|t| t.name.to_string()))
        .collect();
    declared.sort();
    listed.sort();
    assert_eq!(declared, listed, "every declared term is in the catalogue");
    let path = root.join("docs/terms.md");
    let text = markdown();
    if std::env::var_os("SPH_UPDATE_SNAPSHOTS").is_some() {
        std::fs::write(&path, &text).unwrap();
    }
    let on_disk = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        on_disk == text,
        "docs/terms.md is stale: SPH_UPDATE_SNAPSHOTS=1 cargo test --test suite catalogue_of_terms"
    );
}
