//! Open boundaries: particles that cross the zones' faces move between the zones and
//! the fluid without duplicates, the same for any thread count; the channel's mass
//! balances; the Poiseuille profile holds at coarse resolution; a system that outgrows its
//! capacity stops with an error that says what to give it; the GPU exchanges the same
//! particles as the CPU.

use crate::common;

use sph::integrators::{Backend, Integrator};
use sph::methods::kernels::QuinticSpline;
use sph::open_boundary::ZoneKind;
use sph::scenes::cases::RunOptions;
use sph::scenes::open_channel::{run_open_channel, Inflow, OpenChannelSetup, WIDTH};

fn options(t_end: f64, vtk: Option<std::path::PathBuf>) -> RunOptions {
    RunOptions {
        cfl: Integrator::CarpenterKennedy2N54.default_cfl(),
        vtk: vtk.map(|d| (d, t_end / 4.0)),
        ..RunOptions::quiet(t_end, Backend::Cpu)
    }
}

/// A Poiseuille run's errors against its bounds: the profile across the middle half
/// (L2), the flow rate there, and the mass in against out over the last third.
fn assert_poiseuille<T: sph::Real>(
    what: &str,
    r: &sph::scenes::open_channel::OpenChannelResult<T, QuinticSpline>,
    (l2_max, rate_max, balance_max): (f64, f64, f64),
) {
    let e = r.errors();
    let l2 = e.velocity_l2;
    assert!(l2 < l2_max, "{what}: velocity L2 error {:.2} %", l2 * 100.0);
    assert!(
        e.flow_rate.abs() < rate_max,
        "{what}: flow rate off by {:.2} %",
        e.flow_rate * 100.0
    );
    assert!(
        e.mass_balance.abs() < balance_max,
        "{what}: over the last third {} came in, {} went out",
        e.mass_in,
        e.mass_out
    );
}

fn pool(threads: usize) -> sph::rayon_pool::ThreadPool {
    sph::rayon_pool::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

/// A pipe at 8 particles across run for 1.5 flow-through times: every particle that came in
/// or went out is accounted for, no two fluid particles coincide, ids are unique, every
/// zone particle is inside its zone, and the VTK output carries the ids.
#[test]
fn particles_cross_the_faces_once_and_are_counted() {
    let dir = std::env::temp_dir().join(format!("sph-open-{}", std::process::id()));
    let setup = OpenChannelSetup::new(Inflow::Uniform, 8);
    let t_end = 1.5 * setup.flow_through_time();
    let r = run_open_channel::<f64, QuinticSpline>(&setup, &options(t_end, Some(dir.clone())), 100)
        .unwrap();
    let c = &r.channel;
    let scene = &c.scene;
    let initial = r.history[0].fluid_particles as i64;
    let (inflow, outflow) = (scene.flux(0), scene.flux(1));
    assert!(
        inflow.particles_in > 100 && outflow.particles_out > 100,
        "too few crossings to test: {inflow:?}, {outflow:?}"
    );
    let expected = initial + (inflow.particles_in + outflow.particles_in) as i64
        - (inflow.particles_out + outflow.particles_out) as i64;
    let fluid = scene.positions(c.fluid);
    assert_eq!(
        fluid.len() as i64,
        expected,
        "fluid count against the fluxes"
    );
    // The inflow zone refills: it keeps its count; the outflow zone's own changes only by
    // what it took in and removed.
    let zone_count = |name: &str| scene.positions(scene.index_of(name).unwrap()).len();
    assert_eq!(
        zone_count("inflow"),
        8 * 4,
        "the inflow zone keeps its layers"
    );
    // No duplicates: the closest two fluid particles stay apart.
    let dp = setup.spacing();
    let mut closest = f64::INFINITY;
    for i in 0..fluid.len() {
        for j in 0..i {
            closest = closest.min((fluid[i] - fluid[j]).norm());
        }
    }
    assert!(
        closest > 0.3 * dp,
        "two fluid particles {closest:.3e} apart (dp {dp})"
    );
    for name in ["fluid", "inflow", "outflow"] {
        let ids = scene.ids(scene.index_of(name).unwrap());
        let mut sorted = ids.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), ids.len(), "ids of `{name}` repeat");
        assert!(
            ids.windows(2).all(|w| w[0] < w[1]),
            "`{name}` ends in id order"
        );
    }
    let fluid_file = sph::geometry::ParticleSet::<2>::read_vtk(dir.join("fluid_0004.vtu")).unwrap();
    assert_eq!(
        fluid_file.scalar::<f64>("id").unwrap().len(),
        fluid_file.len(),
        "the VTK output has the ids"
    );
    let _ = std::fs::remove_dir_all(&dir);
    // The particles in the channel are in it: the fluid between the faces (up to a step's
    // travel), within the walls' layers.
    for p in fluid {
        assert!(
            p[0] > -0.5 * dp && p[0] < c.length + 0.5 * dp,
            "a fluid particle outside the channel at {p:?}"
        );
        assert!(
            p[1] > -dp && p[1] < WIDTH + dp,
            "a fluid particle in a wall at {p:?}"
        );
    }
}

/// The exchange runs in storage order: one thread and two give the same particles, bit for bit.
#[test]
fn open_boundaries_give_the_same_bits_for_any_thread_count() {
    let setup = OpenChannelSetup::new(Inflow::Uniform, 8);
    let t_end = 0.5 * setup.flow_through_time();
    let run = |threads: usize| {
        pool(threads).install(|| {
            let r =
                run_open_channel::<f64, QuinticSpline>(&setup, &options(t_end, None), 100).unwrap();
            let s = &r.channel.scene;
            (
                s.ids(r.channel.fluid),
                s.positions(r.channel.fluid).to_vec(),
            )
        })
    };
    let (one, two) = (run(1), run(2));
    assert!(one.1.len() > 8 * 8, "the fluid kept most of its particles");
    assert_eq!(one.0, two.0, "the same particles");
    assert_eq!(one.1, two.1, "the same positions");
}

/// Poiseuille flow at 16 particles across (WCSPH with summation density, f64, the quintic
/// spline at h = dp): the steady parabola in against the pressure drop, the outflow's
/// pressure prescribed and its velocity taken from the fluid; over the last third of the
/// run to nu t / W^2 = 0.9 (the means of its samples) the profile across the middle half
/// is within 6 % (L2; measured 2.6 %, and 8.2 / 2.8 % at 10 / 20 across), the flow rate
/// there within 5.5 % (measured -1.1 %), and the mass in and out equal within 2 %
/// (measured 0.8 %).
#[test]
fn the_poiseuille_profile_and_the_mass_balance_hold() {
    let setup = OpenChannelSetup::new(Inflow::Parabolic, 16);
    let r = run_open_channel::<f64, QuinticSpline>(
        &setup,
        &options(setup.default_end_time(), None),
        100,
    )
    .unwrap();
    assert_poiseuille("CPU", &r, (0.06, 0.055, 0.02));
}

/// The pipe (uniform inflow) at 10 across, three flow-through times: the mass in the
/// channel settles (in and out over the last third within 3 %; measured 0.0 %), the inflow
/// brings the flow rate it names within 8 % (measured 5 % low: the characteristic inflow
/// lets pressure waves out, so its velocity is not imposed exactly), and the profile in
/// the last quarter is the developed parabola within 12 % (L2, the mean over the last
/// third; measured 10.8 %: its samples swing from 5 to 13 %, and the one at the end, 5.9 %,
/// is what this bound of 8 % held before).
#[test]
fn the_pipe_flow_develops_and_its_mass_settles() {
    let setup = OpenChannelSetup::new(Inflow::Uniform, 10);
    let t_end = 3.0 * setup.flow_through_time();
    let r = run_open_channel::<f64, QuinticSpline>(&setup, &options(t_end, None), 100).unwrap();
    let e = r.errors();
    let (came, went) = (e.mass_in, e.mass_out);
    assert!(
        (came - went).abs() < 0.03 * came,
        "over the last third {came} came in, {went} went out"
    );
    let (third, end) = (
        r.history[r.history.len() * 2 / 3],
        r.history.last().unwrap(),
    );
    let rate = came / (end.t - third.t) / (sph::scenes::open_channel::RHO0 * setup.flow_rate());
    assert!(
        (rate - 1.0).abs() < 0.08,
        "the inflow brought {rate:.3} of its flow rate"
    );
    let l2 = e.velocity_l2;
    assert!(
        l2 < 0.12,
        "the developed profile's L2 error {:.2} %",
        l2 * 100.0
    );
}

/// A fluid that may hold no more particles than it starts with stops at the first that
/// comes in, naming the system and a capacity to give it.
#[test]
fn a_system_past_its_capacity_stops_with_its_error() {
    let mut setup = OpenChannelSetup::new(Inflow::Uniform, 8);
    let count = 8 * 16; // the fluid's particles at the start (L = 2 W)
    setup.capacity = count;
    let e = run_open_channel::<f64, QuinticSpline>(&setup, &options(0.5, None), 100)
        .err()
        .expect("the fluid outgrows its capacity");
    let m = e.to_string();
    assert!(
        m.contains("`fluid`")
            && m.contains(&format!("capacity is {count}"))
            && m.contains("set_capacity"),
        "{m}"
    );
}

/// The GPU runs open boundaries with the host's exchange between its steps: the same
/// particles cross (the same counts, the same ids) as on the CPU, in f32 both, and every
/// particle ends where the CPU's does within rounding (1e-3 dp, the bound of the
/// CPU-vs-GPU comparisons; measured 2.4e-5 dp).
#[test]
fn the_gpu_exchanges_the_same_particles_as_the_cpu() {
    if !common::gpu_available() {
        return;
    }
    let setup = OpenChannelSetup::new(Inflow::Uniform, 8);
    let t_end = 0.5 * setup.flow_through_time();
    let run = |backend: Backend| {
        let mut opts = options(t_end, None);
        opts.backend = backend;
        let r = run_open_channel::<f32, QuinticSpline>(&setup, &opts, 100).unwrap();
        let s = &r.channel.scene;
        let fluxes: Vec<_> = (0..2)
            .map(|b| {
                let f = s.flux(b);
                (f.particles_in, f.particles_out, f.removed)
            })
            .collect();
        let systems: Vec<(Vec<u32>, Vec<[f64; 2]>)> = ["fluid", "inflow", "outflow"]
            .iter()
            .map(|name| {
                let k = s.index_of(name).unwrap();
                let x = s.positions(k).iter().map(|p| [p[0] as f64, p[1] as f64]);
                (s.ids(k), x.collect())
            })
            .collect();
        (fluxes, systems)
    };
    let (cpu, gpu) = (run(Backend::Cpu), run(Backend::Gpu));
    assert!(cpu.0[0].0 > 8, "too few crossings to test: {:?}", cpu.0);
    assert_eq!(
        cpu.0, gpu.0,
        "the same crossings (in, out, removed) at both zones"
    );
    let dp = setup.spacing();
    let mut worst = 0f64;
    for ((ids_c, x_c), (ids_g, x_g)) in cpu.1.iter().zip(&gpu.1) {
        assert_eq!(ids_c, ids_g, "the same particles, in id order");
        for (a, b) in x_c.iter().zip(x_g) {
            worst = worst.max((a[0] - b[0]).hypot(a[1] - b[1]));
        }
    }
    println!("worst CPU-GPU distance {:.2e} dp", worst / dp);
    assert!(
        worst < 1e-3 * dp,
        "a particle {:.2e} dp from the CPU's",
        worst / dp
    );
}

/// Poiseuille flow on the GPU at 10 particles across (f32, lavapipe about 35 s): the
/// profile across the middle half within 12 % (L2 over the last third; the CPU's f64 mean
/// is 8.2 %), the flow rate within 8 %, the mass in and out over the last third within
/// 2 % (the CPU: 1.0 %).
#[test]
fn the_poiseuille_profile_holds_on_the_gpu() {
    if !common::gpu_available() {
        return;
    }
    let setup = OpenChannelSetup::new(Inflow::Parabolic, 10);
    let mut opts = options(setup.default_end_time(), None);
    opts.backend = Backend::Gpu;
    let r = run_open_channel::<f32, QuinticSpline>(&setup, &opts, 100).unwrap();
    assert_poiseuille("GPU", &r, (0.12, 0.08, 0.02));
}

/// On the GPU, a system past its capacity stops with the CPU's error.
#[test]
fn a_system_past_its_capacity_stops_on_the_gpu_too() {
    if !common::gpu_available() {
        return;
    }
    let mut setup = OpenChannelSetup::new(Inflow::Uniform, 8);
    setup.capacity = 8 * 16;
    let mut opts = options(0.5, None);
    opts.backend = Backend::Gpu;
    let e = run_open_channel::<f32, QuinticSpline>(&setup, &opts, 100)
        .err()
        .expect("the fluid outgrows its capacity");
    assert!(e.to_string().contains("set_capacity"), "{e}");
}

/// A bidirectional zone, on particles that only drift (no forces): while they drift in,
/// every zone particle that crosses the face joins the fluid and the zone refills (its
/// count holds); when they drift back out, the fluid that crosses becomes zone particles
/// and the zone's particles leave through its outer face. Every particle is accounted for
/// by the fluxes, and the GPU moves the same ones.
#[test]
fn a_bidirectional_zone_lets_particles_through_both_ways() {
    use sph::integrators::StepSize;
    use sph::methods::wcsph::WcsphFluid;
    use sph::open_boundary::BoundaryZone;
    use sph::Vector;
    let dp = 0.1;
    let lattice = |i0: i32, i1: i32| -> Vec<Vector<f32, 2>> {
        (i0..i1)
            .flat_map(|i| {
                (0..4).map(move |j| {
                    Vector::<f32, 2>::new((i as f32 + 0.5) * dp, (j as f32 + 0.5) * dp)
                })
            })
            .collect()
    };
    let u = 1.0;
    let run = |backend: Backend| {
        let mut scene = sph::Scene::<f32, 2, QuinticSpline>::new(dp as f64).unwrap();
        let system = |x: Vec<Vector<f32, 2>>| {
            let mut f = WcsphFluid::<f32, 2>::new(x);
            f.v = vec![Vector::<f32, 2>::new(u, 0.0); f.x.len()];
            f.m = vec![dp * dp; f.x.len()];
            f
        };
        let fluid = scene.add("fluid", system(lattice(0, 8)));
        let zone = scene.add("zone", system(lattice(-4, 0)));
        let face = BoundaryZone::new(
            ZoneKind::Bidirectional,
            [[0.0, 0.0], [0.0, 0.4]],
            [1.0, 0.0],
            4.0 * dp as f64,
        )
        .unwrap();
        scene
            .add_open_boundary(face, zone.index, fluid.index, vec![], "m")
            .unwrap();
        let drift = |scene: &mut sph::Scene<f32, 2, QuinticSpline>, t: f64| {
            sph::integrators::run_on(
                backend,
                scene,
                Integrator::SymplecticEuler,
                StepSize::fixed(0.01),
                t,
                &mut [],
            )
            .unwrap();
        };
        // In for 2.25 dp / u: two columns and a bit cross.
        drift(&mut scene, 2.25 * dp as f64 / u as f64);
        let inward = (
            scene.flux(0),
            scene.positions(0).len(),
            scene.positions(1).len(),
        );
        // Then out for 4.5 dp / u.
        for s in [fluid, zone] {
            for v in scene.get_mut(s).v.iter_mut() {
                v[0] = -u;
            }
        }
        drift(&mut scene, 4.5 * dp as f64 / u as f64);
        (
            inward,
            (
                scene.flux(0),
                scene.positions(0).len(),
                scene.positions(1).len(),
            ),
        )
    };
    let ((f1, fluid1, zone1), (f2, fluid2, zone2)) = run(Backend::Cpu);
    assert_eq!(f1.particles_in, 8, "two columns of four came in: {f1:?}");
    assert_eq!((f1.particles_out, f1.removed), (0, 0), "{f1:?}");
    assert_eq!(
        (fluid1, zone1),
        (32 + 8, 16),
        "the fluid gained them, the zone refilled"
    );
    assert!(
        f2.particles_out >= 8 && f2.removed >= 8,
        "fluid went into the zone, zone particles out its back: {f2:?}"
    );
    assert_eq!(
        fluid2 as u64,
        32 + f2.particles_in - f2.particles_out,
        "the fluid against the fluxes"
    );
    assert_eq!(
        zone2 as u64,
        16 + f2.particles_out - f2.removed,
        "the zone against the fluxes"
    );
    if common::gpu_available() {
        let ((g1, gf1, gz1), (g2, gf2, gz2)) = run(Backend::Gpu);
        let counts = |f: sph::open_boundary::Flux| (f.particles_in, f.particles_out, f.removed);
        assert_eq!(
            (counts(g1), gf1, gz1),
            (counts(f1), fluid1, zone1),
            "the GPU, drifting in"
        );
        assert_eq!(
            (counts(g2), gf2, gz2),
            (counts(f2), fluid2, zone2),
            "the GPU, drifting out"
        );
    }
}

/// Where the fluid only flows out, a bidirectional zone is the outflow: its J3 along the
/// inward normal is the outflow's J2 along the flow, J1 comes from the fluid in both, and
/// no particle comes back in. The pipe gives the same bits with either.
#[test]
fn a_bidirectional_outlet_where_the_flow_leaves_is_an_outflow() {
    let run = |kind: ZoneKind| {
        let mut setup = OpenChannelSetup::new(Inflow::Uniform, 8);
        setup.outflow_kind = kind;
        let t_end = 0.5 * setup.flow_through_time();
        let r = run_open_channel::<f64, QuinticSpline>(&setup, &options(t_end, None), 100).unwrap();
        let s = &r.channel.scene;
        (
            s.ids(r.channel.fluid),
            s.positions(r.channel.fluid).to_vec(),
        )
    };
    let (outflow, bidirectional) = (run(ZoneKind::Outflow), run(ZoneKind::Bidirectional));
    assert_eq!(outflow.0, bidirectional.0, "the same particles");
    assert_eq!(outflow.1, bidirectional.1, "the same positions");
}

/// Mirroring's first-order extrapolation is exact for linear fields, though the mirror
/// points' neighbourhoods are cut by the face (the zone's particles are no neighbours of
/// theirs): density, pressure and velocity linear in x and y come out at every zone
/// particle as the fields there (f64 within 1e-9 of the density's range of 44 over the
/// zone, measured 8e-13; f32 on the GPU within 1e-4 of it, 4.4e-3, measured 7.3e-4: the
/// rounding of densities near 1000 summed over some 40 neighbours). The zeroth order is
/// not (the Shepard average at the mirror point misses the gradient times 2 d: 10 here).
/// The fluid's pressure, linear in x: 5 + g . x (the pressure is a field a pass writes).
#[sph::update]
fn linear_pressure(a: &mut sph::methods::wcsph::WcsphFluid) {
    a.p = 5.0 + dot(a.g, a.x);
}

fn mirroring_extrapolates_linear_fields_exactly<T: sph::Real>(backend: Backend) {
    use sph::methods::open_boundary::{MirrorPoint, MirrorState, MirrorSums};
    use sph::methods::wcsph::WcsphFluid;
    use sph::Vector;
    let dp = 0.1;
    let lattice = |i: std::ops::Range<i32>, j: std::ops::Range<i32>| -> Vec<Vector<T, 2>> {
        i.flat_map(|i| {
            j.clone().map(move |j| {
                Vector::<T, 2>::new(T::of((i as f64 + 0.5) * dp), T::of((j as f64 + 0.5) * dp))
            })
        })
        .collect()
    };
    let rho = |x: &Vector<T, 2>| 1000.0 + 20.0 * x[0].f64() + 30.0 * x[1].f64();
    let p = |x: &Vector<T, 2>| 5.0 + x[0].f64() - 2.0 * x[1].f64();
    let v = |x: &Vector<T, 2>| {
        let (a, b) = (x[0].f64(), x[1].f64());
        [1.0 + 0.5 * a - b, 2.0 + a + 0.25 * b]
    };
    let system = |x: Vec<Vector<T, 2>>| {
        let mut f = WcsphFluid::<T, 2>::new(x);
        f.rho = f.x.iter().map(|x| T::of(rho(x))).collect();
        f.p = f.x.iter().map(|x| T::of(p(x))).collect();
        f.v = f.x.iter().map(|x| v(x).map(T::of).into()).collect();
        f.m = f.rho.iter().map(|r| *r * T::of(dp * dp)).collect();
        f
    };
    let run = |order: f64| {
        let mut scene = sph::Scene::<T, 2, QuinticSpline>::new(dp).unwrap();
        let mut f = system(lattice(0..10, -4..12));
        f.g = Vector::<T, 2>::new(T::one(), T::of(-2.0));
        let fluid = scene.add("fluid", f);
        scene.update(fluid, (LinearPressure,));
        let mut z = system(lattice(-3..0, 0..8));
        z.face_normal = Vector::<T, 2>::new(T::one(), T::zero());
        z.mirror_order = T::of(order);
        z.free_rho = T::one();
        z.free_p = T::one();
        z.free_v = T::one();
        // Start the zone away from the answer.
        z.rho = vec![T::zero(); z.x.len()];
        z.p = vec![T::zero(); z.x.len()];
        z.v = vec![Vector::zeros(); z.x.len()];
        let zone = scene.add("zone", z);
        scene.update(zone, (MirrorPoint,));
        scene.pairs(zone, fluid, (MirrorSums,));
        scene.update(zone, (MirrorState,));
        common::evaluate(&mut scene, backend);
        let z = scene.get(zone);
        let mut worst = 0f64;
        for i in 0..z.x.len() {
            let x = &z.x[i];
            let (u, u_exact) = (z.v[i], v(x));
            worst = worst
                .max((z.rho[i].f64() - rho(x)).abs())
                .max((z.p[i].f64() - p(x)).abs())
                .max((u[0].f64() - u_exact[0]).abs())
                .max((u[1].f64() - u_exact[1]).abs());
        }
        worst
    };
    // The density varies by 20 * 1 + 30 * 0.8 = 44 over the zone's particles.
    let (first, zeroth) = (run(1.0), run(0.0));
    println!("{}: first order {first:.2e}, zeroth {zeroth:.2e}", T::NAME);
    let bound = if T::NAME == "f64" { 1e-9 } else { 1e-4 } * 44.0;
    assert!(first < bound, "first order off by {first:.3e}");
    assert!(
        zeroth > 0.1,
        "the zeroth order is off by {zeroth:.3e}, not the gradient's 2 d"
    );
}

on_both_backends!(mirroring_extrapolates_linear_fields_exactly);

/// Poiseuille flow at 10 particles across with mirroring (first order), WCSPH and EDAC
/// (f64): the inflow prescribes the parabola and takes its pressure and density from the
/// fluid, the outflow prescribes the pressure and takes its velocity. Over the last third,
/// the profile across the middle half within 5 % (L2; measured 3.7 % WCSPH, 1.25 % EDAC,
/// against 8.2 % with the characteristics), the flow rate within 3.5 % (measured -0.3 %,
/// +1.7 %), the mass in and out within 2 % (measured 1.0 % both). The same for EDAC with
/// zeroth-order mirroring and the transport velocity, whose background pressure reaches
/// over the zone particles (the vortex street's set-up; measured 1.4 %, +0.4 %, 1.0 %).
#[test]
fn mirroring_holds_the_poiseuille_profile_for_wcsph_and_edac() {
    use sph::methods::fluid::Scheme;
    use sph::methods::open_boundary::BoundaryModel as M;
    for (scheme, model, transport_velocity) in [
        (Scheme::Wcsph, M::Mirroring, false),
        (Scheme::Edac, M::Mirroring, false),
        (Scheme::Edac, M::MirroringZerothOrder, true),
    ] {
        let mut setup = OpenChannelSetup::new(Inflow::Parabolic, 10);
        setup.model = model;
        setup.scheme = scheme;
        setup.transport_velocity = transport_velocity;
        let r = run_open_channel::<f64, QuinticSpline>(
            &setup,
            &options(setup.default_end_time(), None),
            100,
        )
        .unwrap();
        let what = format!("{scheme:?}, {model:?}, transport velocity {transport_velocity}");
        assert_poiseuille(&what, &r, (0.05, 0.035, 0.02));
    }
}
