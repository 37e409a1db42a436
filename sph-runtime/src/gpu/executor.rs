//! The GPU executor: a scene's systems, passes and integrator as device buffers and
//! pipelines, and the run loop that advances it in batches of steps between the times
//! the callbacks need to see the particles.

use super::cell_order::DeviceOrder;
use super::layout::SystemLayout;
use super::machinery::{ControlInit, DeviceGrid, LimitedSystem, StepMachinery, MAX_BATCH};
use super::pipelines::{floats, groups64, storage, uniform, words, zeroed, Binding, Kernels};
use super::Gpu;
use crate::checkpoint::Registers;
use crate::driver::{Advance, Executor, Leg};
use crate::error::{input, Error, Result};
use crate::integrators::{Integrator, StepSize, CK_A, CK_B};
pub use crate::scene::PhaseTimes;
use crate::scene::Scene;
use crate::system::{FieldInfo, Role};
use crate::wgsl::{check_module, integrate_module};
use crate::{Kernel, Real};
use std::time::Instant;

struct DeviceSystem {
    name: String,
    fields: &'static [FieldInfo],
    layout: SystemLayout,
    data: wgpu::Buffer,
    staging: wgpu::Buffer,
    /// The particle data at the start of the current batch, for the watchdog's replay.
    snapshot: wgpu::Buffer,
    grid: Option<DeviceGrid>,
    /// The gather into the grid's order, for a system the device keeps in cell order.
    order: Option<DeviceOrder>,
    moves: bool,
    /// Its count changes (open boundaries): the host exchanges its particles at every step
    /// boundary and uploads it again (`DeviceScene::upload_dynamic`).
    dynamic: bool,
    /// Uploaded since its grid was last built.
    stale_grid: bool,
    integrate: Option<Kernels>,
    check: Kernels,
    /// Byte ranges cleared before every right-hand side.
    cleared: Vec<(u64, u64)>,
}

struct DevicePass {
    kernels: Kernels,
    /// The system it runs over (dispatched at its capacity).
    system: usize,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Phase {
    Search,
    Sorting,
    Interactions,
    Integration,
}

/// Records commands into one encoder; when profiling, submits and waits at every change
/// of phase and charges the wall time to the phase that ran.
struct Recorder<'g> {
    gpu: &'g Gpu,
    encoder: wgpu::CommandEncoder,
    profile: Option<(PhaseTimes, Phase, Instant)>,
}

impl<'g> Recorder<'g> {
    fn new(gpu: &'g Gpu, profile: bool) -> Self {
        Recorder {
            gpu,
            encoder: gpu.device.create_command_encoder(&Default::default()),
            profile: profile.then(|| (PhaseTimes::default(), Phase::Integration, Instant::now())),
        }
    }
    fn phase(&mut self, next: Phase) {
        let Some((_, current, _)) = self.profile else {
            return;
        };
        if current == next {
            return;
        }
        self.flush();
        if let Some(p) = &mut self.profile {
            p.1 = next;
        }
    }
    fn flush(&mut self) {
        let enc = std::mem::replace(
            &mut self.encoder,
            self.gpu.device.create_command_encoder(&Default::default()),
        );
        self.gpu.queue.submit([enc.finish()]);
        if let Some((times, phase, since)) = &mut self.profile {
            let _ = self.gpu.device.poll(wgpu::PollType::wait_indefinitely());
            let dt = since.elapsed().as_secs_f64();
            match phase {
                Phase::Search => times.neighbor_search += dt,
                Phase::Sorting => times.sorting += dt,
                Phase::Interactions => times.interactions += dt,
                Phase::Integration => times.integration += dt,
            }
            *since = Instant::now();
        }
    }
}

/// A scene on the device.
pub struct DeviceScene {
    gpu: &'static Gpu,
    systems: Vec<DeviceSystem>,
    /// Each system's `meta` (its live count in the first word).
    metas: Vec<wgpu::Buffer>,
    passes: Vec<DevicePass>,
    step: StepMachinery,
    readback: wgpu::Buffer,
    integrator: Integrator,
    fresh: bool,
    grids_built: bool,
    /// The cell sort's interval in steps (`Scene::set_cell_sort`), the steps since the
    /// last, and whether the step being encoded sorts (after its first grid build).
    sort_every: usize,
    steps_unsorted: usize,
    sort_now: bool,
}

/// What the device reports after a batch.
struct BatchReport {
    dts: Vec<f64>,
    landed: bool,
    /// (system, field, particle, step in the batch) of the first non-finite value.
    bad: Option<(usize, usize, usize, usize)>,
    failed_dt: Option<f64>,
}

const CONTROL_BYTES: u64 = 48;

impl DeviceScene {
    /// Uploads a prepared scene and builds its pipelines.
    pub fn new<T: Real, const D: usize, K: Kernel>(
        gpu: &'static Gpu,
        scene: &mut Scene<T, D, K>,
        integrator: Integrator,
    ) -> Result<Self> {
        if let Integrator::DormandPrince54(_) = integrator {
            return input(
                "the adaptive integrator (dp54) runs on the CPU only: use --integrator ck2n54 on the GPU, or --backend cpu",
            );
        }
        scene.prepare()?;
        let dev = &gpu.device;
        let max_binding = gpu.limits.max_storage_buffer_binding_size as usize;
        let usages: Vec<_> = scene.passes.iter().map(|p| p.usage()).collect();
        let needs_grid: Vec<bool> = (0..scene.slots.len())
            .map(|s| scene.slots[s].searched())
            .collect();
        // A system whose count changes is exchanged on the host at every step boundary
        // and stays in the host's order.
        let sortable: Vec<bool> = (scene.sortable().into_iter())
            .zip(&scene.slots)
            .map(|(sortable, slot)| sortable && !slot.dynamic())
            .collect();
        let lsrk: Vec<(f64, f64)> = CK_A.iter().copied().zip(CK_B.iter().copied()).collect();
        let step_dummy = zeroed(dev, "unbound", 1);
        let mut systems = Vec::new();
        let mut layouts = Vec::new();
        let mut datas = Vec::new();
        for (s, slot) in scene.slots.iter().enumerate() {
            let capacity = if slot.dynamic() { scene.capacity(s) } else { 0 };
            let layout = SystemLayout::new(slot.system.as_ref(), capacity);
            if 4 * layout.words > max_binding {
                return input(format!(
                    "system `{}` needs {} MB on the GPU, more than the adapter binds at once ({} MB)",
                    slot.name,
                    4 * layout.words / (1 << 20),
                    max_binding / (1 << 20)
                ));
            }
            let data = storage(dev, &slot.name, &floats(&layout.pack(slot.system.as_ref())));
            layouts.push(layout);
            datas.push(data);
        }
        // The step control comes before the systems' kernels, which bind its buffers.
        let mut step = StepMachinery::new(gpu, scene.slots.len())?;
        step.reset_watchdog(gpu, scene.slots.len());
        let mut metas = Vec::new();
        for (s, (slot, (layout, data))) in scene
            .slots
            .iter()
            .zip(layouts.into_iter().zip(datas))
            .enumerate()
        {
            let fields = slot.system.fields();
            let meta = storage(dev, &format!("{} meta", slot.name), &words(&layout.meta));
            let grid = if needs_grid[s] {
                let x = fields
                    .iter()
                    .position(|f| f.role == Role::Position)
                    .unwrap();
                Some(DeviceGrid::new(
                    gpu,
                    &slot.name,
                    D,
                    &data,
                    (layout.n, layout.capacity),
                    layout.offsets[x].unwrap_or(0),
                    slot.grid.radius().f64() as f32,
                    scene.periodic.as_ref(),
                )?)
            } else {
                None
            };
            let order = match &grid {
                Some(g) if sortable[s] => Some(DeviceOrder::new(
                    gpu,
                    &slot.name,
                    &data,
                    g,
                    layout.particle_ranges(fields, D),
                    layout.n,
                    slot.moves(),
                )?),
                _ => None,
            };
            let integrate = if layout.integrated.is_empty() {
                None
            } else {
                let mut entries = vec![
                    "kick_full",
                    "kick_half",
                    "drift",
                    "keep_rates",
                    "restore_rates",
                ];
                let names: Vec<String> = (0..lsrk.len()).map(|i| format!("lsrk_{i}")).collect();
                entries.extend(names.iter().map(|s| s.as_str()));
                Some(Kernels::new(
                    dev,
                    &format!("integrate {}", slot.name),
                    &integrate_module(D, fields, &layout.allocated, &lsrk, scene.periodic.as_ref()),
                    &entries,
                    &[
                        (Binding::ReadWrite, &data),
                        (Binding::Read, &meta),
                        (Binding::Read, &step.control),
                    ],
                )?)
            };
            let mut bindings = vec![
                (Binding::Read, &data),
                (Binding::Read, &meta),
                (Binding::Read, &step.control),
                (Binding::ReadWrite, &step.status),
            ];
            if let Some(o) = &order {
                bindings.push((Binding::Read, &o.upload));
            }
            let check = Kernels::new(
                dev,
                &format!("watchdog {}", slot.name),
                &check_module(D, fields, &layout.allocated, s, order.is_some()),
                &["main"],
                &bindings,
            )?;
            let cleared = (0..fields.len())
                .filter(|&f| slot.cleared() & (1 << f) != 0)
                .filter_map(|f| layout.range(f, fields[f].kind, D))
                .map(|(o, n)| (4 * o, 4 * n))
                .filter(|r| r.1 > 0)
                .collect();
            let staging = dev.create_buffer(&wgpu::BufferDescriptor {
                label: Some("download"),
                size: data.size(),
                usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let snapshot = dev.create_buffer(&wgpu::BufferDescriptor {
                label: Some("snapshot"),
                size: data.size(),
                usage: wgpu::BufferUsages::COPY_SRC | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            metas.push(meta);
            systems.push(DeviceSystem {
                name: slot.name.clone(),
                fields,
                moves: slot.moves(),
                dynamic: slot.dynamic(),
                stale_grid: false,
                layout,
                data,
                staging,
                snapshot,
                grid,
                order,
                integrate,
                check,
                cleared,
            });
        }
        for l in &scene.step_limits {
            let a = &systems[l.system()];
            let label = format!("step limit {}: {}", a.name, l.name());
            step.add_limit(
                gpu,
                &label,
                &l.wgsl_module(),
                LimitedSystem {
                    data: &a.data,
                    meta: &metas[l.system()],
                    n: a.layout.capacity,
                    h: scene.smoothing_length(l.system()),
                },
            )?;
        }
        let mut passes = Vec::new();
        // The fixed neighbours of initial-configuration passes, uploaded once per (a, b).
        let mut lists: Vec<((usize, usize), wgpu::Buffer, wgpu::Buffer)> = Vec::new();
        for (p, u) in scene.passes.iter().zip(&usages) {
            let label = p.describe(&scene.slots);
            let source = p.wgsl_module(&scene.slots, scene.periodic.as_ref());
            let a = &systems[u.a];
            let kernels = if u.is_pair {
                let b = u.b.unwrap();
                // The cell grid of `b`, or the fixed neighbour list of an initial-configuration
                // pass (offsets and indices, in the grid's two bindings).
                if u.initial && !lists.iter().any(|l| l.0 == (u.a, b)) {
                    let l = scene.slots[u.a]
                        .initial_neighbors(b)
                        .expect("Scene::prepare builds the neighbours of every initial pass");
                    lists.push((
                        (u.a, b),
                        storage(dev, "neighbour list start", &words(&l.start)),
                        storage(dev, "neighbour list", &words(&nonempty(&l.list))),
                    ));
                }
                let list = lists.iter().find(|l| u.initial && l.0 == (u.a, b));
                let (table, start, indices) = match (list, systems[b].grid.as_ref()) {
                    (Some((_, start, list)), _) => (1, start, list),
                    (None, Some(g)) => (g.table, &g.cell_start, &g.sorted),
                    (None, None) => unreachable!("a searched system has a grid"),
                };
                // The pass's kernel, at the larger of the two smoothing lengths
                // (`scene::smoothing`), and the cells of b's grid.
                let kernel = scene.pair_kernel(u.a, b);
                let mut k = floats(&[
                    kernel.h as f32,
                    kernel.radius as f32,
                    kernel.norm_w as f32,
                    kernel.norm_dw as f32,
                    1.0 / scene.slots[b].grid.radius().f64() as f32,
                ]);
                k.extend(words(&[table - 1, 0, 0]));
                let kernel = uniform(dev, "kernel", &k);
                let same = b == u.a;
                Kernels::new(
                    dev,
                    &label,
                    &source,
                    &["main"],
                    &[
                        (Binding::ReadWrite, &a.data),
                        (Binding::Read, &metas[u.a]),
                        (
                            Binding::Read,
                            if same { &step_dummy } else { &systems[b].data },
                        ),
                        (Binding::Read, if same { &step_dummy } else { &metas[b] }),
                        (Binding::Uniform, &kernel),
                        (Binding::Read, start),
                        (Binding::Read, indices),
                    ],
                )?
            } else {
                Kernels::new(
                    dev,
                    &label,
                    &source,
                    &["main"],
                    &[(Binding::ReadWrite, &a.data), (Binding::Read, &metas[u.a])],
                )?
            };
            passes.push(DevicePass {
                kernels,
                system: u.a,
            });
        }
        let readback = dev.create_buffer(&wgpu::BufferDescriptor {
            label: Some("step report"),
            size: CONTROL_BYTES + 8 * systems.len() as u64 + 4 * MAX_BATCH as u64,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Ok(DeviceScene {
            gpu,
            systems,
            metas,
            passes,
            step,
            readback,
            integrator,
            fresh: false,
            grids_built: false,
            sort_every: scene.cell_sort_every,
            steps_unsorted: 0,
            sort_now: false,
        })
    }

    fn encode_rhs(&mut self, rec: &mut Recorder<'_>) {
        rec.phase(Phase::Search);
        for s in &mut self.systems {
            if let Some(g) = &s.grid {
                if s.moves || !self.grids_built || s.stale_grid {
                    g.encode(&mut rec.encoder);
                }
            }
            s.stale_grid = false;
        }
        self.grids_built = true;
        if std::mem::take(&mut self.sort_now) {
            rec.phase(Phase::Sorting);
            for s in &mut self.systems {
                if let Some(o) = &mut s.order {
                    o.encode(&mut rec.encoder, &s.data);
                }
            }
        }
        rec.phase(Phase::Interactions);
        for s in &self.systems {
            for &(o, n) in &s.cleared {
                rec.encoder.clear_buffer(&s.data, o, Some(n));
            }
        }
        let mut pass = rec.encoder.begin_compute_pass(&Default::default());
        for p in &self.passes {
            let n = self.systems[p.system].layout.capacity;
            p.kernels.dispatch(&mut pass, "main", groups64(n));
        }
    }

    /// The integrator kernels `entries`, in order, on every system that integrates.
    fn encode_integrate(&self, rec: &mut Recorder<'_>, entries: &[&str]) {
        rec.phase(Phase::Integration);
        let mut pass = rec.encoder.begin_compute_pass(&Default::default());
        for s in &self.systems {
            if let Some(k) = &s.integrate {
                for entry in entries {
                    k.dispatch(&mut pass, entry, groups64(s.layout.capacity));
                }
            }
        }
    }

    /// One step: its size from the current state (`limits`: whether the rule applies the
    /// step limits), the integrator's stages, the watchdog.
    fn encode_step(&mut self, rec: &mut Recorder<'_>, limits: bool) {
        self.sort_now = crate::scene::sort_due(&mut self.steps_unsorted, self.sort_every);
        rec.phase(Phase::Integration);
        {
            let mut pass = rec.encoder.begin_compute_pass(&Default::default());
            self.step.encode_step_size(&mut pass, limits);
        }
        match self.integrator {
            Integrator::SymplecticEuler => {
                self.encode_rhs(rec);
                self.encode_integrate(rec, &["kick_full", "drift"]);
            }
            Integrator::VerletKdk => {
                if !self.fresh {
                    self.encode_rhs(rec);
                }
                // An idle step (dt = 0, after the landing) keeps the rates around its
                // evaluation: the next step needs this step's (`integrate_module`).
                self.encode_integrate(rec, &["kick_half", "drift", "keep_rates"]);
                self.encode_rhs(rec);
                self.encode_integrate(rec, &["restore_rates", "kick_half"]);
                self.fresh = true;
            }
            Integrator::CarpenterKennedy2N54 => {
                for stage in 0..CK_A.len() {
                    self.encode_rhs(rec);
                    self.encode_integrate(rec, &[&format!("lsrk_{stage}")]);
                }
            }
            Integrator::DormandPrince54(_) => unreachable!("refused by DeviceScene::new"),
        }
        rec.phase(Phase::Integration);
        let mut pass = rec.encoder.begin_compute_pass(&Default::default());
        for s in &self.systems {
            s.check
                .dispatch(&mut pass, "main", groups64(s.layout.capacity));
        }
    }

    /// Sets the control for a batch of steps of the rule `step`.
    fn start_batch(&self, step: &StepSize, remaining: f64) {
        let control = ControlInit {
            remaining: remaining as f32,
            cfl: step.cfl.min(f32::MAX as f64) as f32,
            dt_limit: step.max.min(f32::MAX as f64) as f32,
            systems: self.systems.len() as u32,
        };
        self.step.start_batch(self.gpu, &control);
    }

    /// Up to `steps` steps towards a stop `remaining` seconds away.
    fn run_batch(&mut self, step: &StepSize, remaining: f64, steps: usize) -> Result<BatchReport> {
        let gpu = self.gpu;
        self.start_batch(step, remaining);
        let mut rec = Recorder::new(gpu, false);
        for _ in 0..steps.clamp(1, MAX_BATCH) {
            self.encode_step(&mut rec, step.limits);
        }
        let n = self.systems.len() as u64;
        rec.encoder
            .copy_buffer_to_buffer(&self.step.control, 0, &self.readback, 0, CONTROL_BYTES);
        rec.encoder.copy_buffer_to_buffer(
            &self.step.status,
            0,
            &self.readback,
            CONTROL_BYTES,
            8 * n,
        );
        rec.encoder.copy_buffer_to_buffer(
            &self.step.dts,
            0,
            &self.readback,
            CONTROL_BYTES + 8 * n,
            4 * MAX_BATCH as u64,
        );
        rec.flush();
        let bytes = read(gpu, &self.readback)?;
        let word = |i: usize| u32::from_le_bytes(bytes[4 * i..4 * i + 4].try_into().unwrap());
        let float = |i: usize| f32::from_bits(word(i)) as f64;
        let (landed, taken, failed) = (word(3) != 0, word(8) as usize, word(9) != 0);
        let dts_at = 12 + 2 * n as usize;
        let dts: Vec<f64> = (0..taken).map(|s| float(dts_at + s)).collect();
        let mut bad = None;
        for s in 0..n as usize {
            let (st, key) = (word(12 + 2 * s), word(13 + 2 * s));
            if st != u32::MAX
                && bad.is_none_or(|b: (usize, usize, usize, usize)| (st as usize) < b.3)
            {
                let count = self.systems[s].layout.n.max(1);
                bad = Some((s, key as usize / count, key as usize % count, st as usize));
            }
        }
        Ok(BatchReport {
            dts,
            landed,
            bad,
            failed_dt: failed.then(|| float(dts_at + taken)),
        })
    }

    /// Brings every system's particle data back into the scene.
    pub fn download<T: Real, const D: usize, K: Kernel>(
        &self,
        scene: &mut Scene<T, D, K>,
    ) -> Result<()> {
        self.download_systems(scene, false, |_| true)
    }

    /// Keeps the particle data as it is now, on the device, for `download_snapshot`.
    pub fn snapshot(&self) {
        let mut enc = self.gpu.device.create_command_encoder(&Default::default());
        for s in &self.systems {
            enc.copy_buffer_to_buffer(&s.data, 0, &s.snapshot, 0, s.data.size());
            if let Some(o) = &s.order {
                o.snapshot(&mut enc);
            }
        }
        self.gpu.queue.submit([enc.finish()]);
    }

    /// Brings the particle data of the last `snapshot` back into the scene.
    pub fn download_snapshot<T: Real, const D: usize, K: Kernel>(
        &self,
        scene: &mut Scene<T, D, K>,
    ) -> Result<()> {
        self.download_systems(scene, true, |_| true)
    }

    /// Brings the particle data of the systems whose count changes back into the scene,
    /// for the host's exchange at a step boundary.
    fn download_dynamic<T: Real, const D: usize, K: Kernel>(
        &self,
        scene: &mut Scene<T, D, K>,
    ) -> Result<()> {
        self.download_systems(scene, false, |s| s.dynamic)
    }

    /// Uploads the systems whose count changes, as the host's exchange left them: their
    /// live counts, their data, their grids to be built again.
    fn upload_dynamic<T: Real, const D: usize, K: Kernel>(&mut self, scene: &Scene<T, D, K>) {
        let gpu = self.gpu;
        for ((s, slot), meta) in self.systems.iter_mut().zip(&scene.slots).zip(&self.metas) {
            if !s.dynamic {
                continue;
            }
            // The host's exchange stops at the capacity the layout has room for.
            s.layout.set_count(slot.system.len());
            gpu.queue
                .write_buffer(&s.data, 0, &floats(&s.layout.pack(slot.system.as_ref())));
            gpu.queue.write_buffer(meta, 0, &words(&s.layout.meta[..1]));
            if let Some(g) = &s.grid {
                g.set_count(gpu, s.layout.n);
            }
            s.stale_grid = true;
        }
    }

    /// Brings the data of the systems `which` picks back into the scene: as it is now, or
    /// (`snapshot`) as the last `snapshot` kept it.
    fn download_systems<T: Real, const D: usize, K: Kernel>(
        &self,
        scene: &mut Scene<T, D, K>,
        snapshot: bool,
        which: impl Fn(&DeviceSystem) -> bool,
    ) -> Result<()> {
        let mut enc = self.gpu.device.create_command_encoder(&Default::default());
        for s in self.systems.iter().filter(|s| which(s)) {
            let from = if snapshot { &s.snapshot } else { &s.data };
            enc.copy_buffer_to_buffer(from, 0, &s.staging, 0, s.data.size());
            if let Some(o) = &s.order {
                o.encode_download(&mut enc, snapshot);
            }
        }
        self.gpu.queue.submit([enc.finish()]);
        for (s, slot) in self.systems.iter().zip(&mut scene.slots) {
            if !which(s) {
                continue;
            }
            let bytes = read(self.gpu, &s.staging)?;
            let mut data: Vec<f32> = bytes
                .chunks_exact(4)
                .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
                .collect();
            if let Some(o) = &s.order {
                let upload = o.upload_slots(self.gpu)?;
                data = s.layout.to_upload_order(&data, &upload, &o.ranges);
            }
            s.layout.unpack(slot.system.as_mut(), &data);
        }
        Ok(())
    }

    /// Runs `steps` steps of size set by `step`, waiting at each change of phase, and
    /// returns where the time went. Slower than a batch: for the benchmark's breakdown.
    pub fn profile(&mut self, step: &StepSize, steps: usize) -> PhaseTimes {
        let gpu = self.gpu;
        self.start_batch(step, f64::MAX / 4.0);
        let mut rec = Recorder::new(gpu, true);
        rec.flush();
        if let Some(p) = &mut rec.profile {
            p.0 = PhaseTimes::default();
        }
        for _ in 0..steps {
            self.encode_step(&mut rec, step.limits);
        }
        rec.flush();
        rec.profile.map(|p| p.0).unwrap_or_default()
    }

    /// One right-hand-side evaluation on the device (neighbour search and every pass),
    /// without stepping; `download` then shows what the terms computed.
    pub fn evaluate(&mut self) {
        let mut rec = Recorder::new(self.gpu, false);
        self.encode_rhs(&mut rec);
        rec.flush();
    }

    /// Runs `steps` steps with no stop in sight (for benchmarks), in batches, and returns
    /// the simulated time they covered.
    pub fn run_steps(&mut self, step: &StepSize, steps: usize) -> Result<f64> {
        let mut left = steps;
        let mut t = 0.0;
        while left > 0 {
            let n = left.min(MAX_BATCH);
            let report = self.run_batch(step, f64::MAX / 4.0, n)?;
            if let Some((s, field, particle, _)) = report.bad {
                let s = &self.systems[s];
                return input(format!(
                    "field `{}` of system `{}` turned non-finite at particle {particle}",
                    s.fields[field].name, s.name
                ));
            }
            t += report.dts.iter().sum::<f64>();
            left -= n;
        }
        Ok(t)
    }
}

/// Where the device found a non-finite value: the batch's steps again on the CPU, in the
/// same precision from the state at the batch's start, whose watchdog checks every pass as
/// it writes and so names the field where the value was born and the pass that wrote it.
/// `None` when the replay stays finite (rounding differs between the two); the scene then
/// holds the replay's state, which the caller replaces by the device's.
fn replay_on_cpu<T: Real, const D: usize, K: Kernel>(
    dev: &DeviceScene,
    scene: &mut Scene<T, D, K>,
    integrator: Integrator,
    dts: &[f64],
    t0: f64,
    step0: u64,
) -> Result<Option<Error>> {
    dev.download_snapshot(scene)?;
    let (mut t, mut n, mut fresh) = (t0, step0, false);
    for &dt in dts {
        let stepped = integrator.step(scene, dt, &mut fresh);
        t += dt;
        n += 1;
        match stepped.and_then(|()| scene.check_finite(t, n)) {
            Ok(()) => {}
            Err(mut e @ Error::NonFinite { .. }) => {
                if let Error::NonFinite {
                    origin: Some(o), ..
                } = &mut e
                {
                    o.push_str(" (found by replaying the GPU's batch on the CPU)");
                }
                return Ok(Some(e));
            }
            Err(other) => return Err(other),
        }
    }
    Ok(None)
}

/// As the CPU counts them: Verlet evaluates once more before its first step.
fn rhs_evaluations(integrator: Integrator, steps: u64) -> u64 {
    steps * integrator.stages() + u64::from(integrator == Integrator::VerletKdk && steps > 0)
}

pub(super) fn read(gpu: &Gpu, buffer: &wgpu::Buffer) -> Result<Vec<u8>> {
    let (tx, rx) = std::sync::mpsc::channel();
    buffer.map_async(wgpu::MapMode::Read, .., move |r| {
        let _ = tx.send(r);
    });
    gpu.device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| Error::Input(format!("the GPU stopped responding: {e}")))?;
    rx.recv()
        .map_err(|_| Error::Input("the GPU dropped a download".into()))?
        .map_err(|e| Error::Input(format!("the GPU failed a download: {e}")))?;
    let bytes = buffer
        .get_mapped_range(..)
        .map_err(|e| Error::Input(format!("the GPU failed a download: {e}")))?
        .to_vec();
    buffer.unmap();
    Ok(bytes)
}

/// Advances a scene on the device, in f32, a batch of steps per `advance`: as many as
/// reach the stop if the step size holds (the device lands on the stop and then steps by
/// zero), so the particles come back only when a callback needs them.
pub struct GpuExecutor {
    dev: DeviceScene,
    /// The last step's size, to size the next batch.
    dt_estimate: f64,
    /// The watchdog's find in the last batch: (system, field, particle, step).
    bad: Option<(usize, usize, usize, usize)>,
    /// Steps taken so far, for the count of evaluations.
    steps: u64,
    /// The scene has open boundaries: one step per advance, the particles exchanged on
    /// the host between steps (the same code as the CPU's, so the same particles).
    exchanges: bool,
    /// The scene's storage holds the device's state (after `sync`).
    synced: bool,
}

impl GpuExecutor {
    /// Uploads a prepared scene (its state after the initial evaluation).
    pub fn new<T: Real, const D: usize, K: Kernel>(
        scene: &mut Scene<T, D, K>,
        integrator: Integrator,
    ) -> Result<Self> {
        let gpu = super::gpu()?;
        let dev = DeviceScene::new(gpu, scene, integrator)?;
        Ok(GpuExecutor {
            dev,
            dt_estimate: f64::NAN,
            bad: None,
            steps: 0,
            exchanges: scene.open_boundary_count() > 0,
            synced: true,
        })
    }
}

impl<T: Real, const D: usize, K: Kernel> Executor<T, D, K> for GpuExecutor {
    fn advance(
        &mut self,
        scene: &mut Scene<T, D, K>,
        rule: &StepSize,
        leg: Leg,
        t: f64,
    ) -> Result<Advance> {
        if !self.dt_estimate.is_finite() {
            self.dt_estimate = rule.dt(scene);
        }
        // Enough steps to reach the stop if dt stays as it was, and one for the landing.
        let mut steps = (leg.remaining / self.dt_estimate)
            .ceil()
            .min(MAX_BATCH as f64) as usize
            + 1;
        if self.exchanges {
            // Particles cross at every step boundary: the host moves them, as on the CPU.
            if !self.synced {
                self.dev.download_dynamic(scene)?;
            }
            if scene.exchange_particles(t)? {
                // The new particles have no derivatives yet (Verlet reuses the last ones).
                self.dev.fresh = false;
            }
            self.dev.upload_dynamic(scene);
            steps = 1;
        }
        self.synced = false;
        self.dev.snapshot();
        let report = self.dev.run_batch(rule, leg.remaining, steps)?;
        self.bad = report.bad;
        // The crawl guard, on the steps the rule chose (a landing step may be short).
        let ruled = report.dts.len().saturating_sub(usize::from(report.landed));
        let crawl = report.dts[..ruled]
            .iter()
            .position(|&dt| dt < leg.floor)
            .map(|k| (k, report.dts[k]));
        if let Some(&dt) = report.dts.last() {
            self.dt_estimate = dt.max(1e-300);
        }
        // The device's evaluations, counted where the CPU's are.
        let counted = rhs_evaluations(self.dev.integrator, self.steps);
        self.steps += report.dts.len() as u64;
        scene.rhs_evaluations += rhs_evaluations(self.dev.integrator, self.steps) - counted;
        Ok(Advance {
            dts: report.dts,
            landed: report.landed,
            failed_dt: report.failed_dt,
            crawl,
        })
    }

    fn watchdog(
        &mut self,
        scene: &mut Scene<T, D, K>,
        advance: &Advance,
        before: (f64, u64),
        after: (f64, u64),
    ) -> Result<()> {
        let Some((s, field, particle, _)) = self.bad.take() else {
            return Ok(());
        };
        let integrator = self.dev.integrator;
        if let Some(e) = replay_on_cpu(
            &self.dev,
            scene,
            integrator,
            &advance.dts,
            before.0,
            before.1,
        )? {
            return Err(e);
        }
        self.dev.download(scene)?;
        let fields = scene.slots[s].system.fields();
        let value = scene.slots[s]
            .system
            .field_data(field)
            .first_non_finite()
            .map(|v| v.1.f64())
            .unwrap_or(f64::NAN);
        Err(Error::NonFinite {
            system: scene.slots[s].name.clone(),
            field: fields[field].name.to_string(),
            particle,
            value,
            time: after.0,
            step: after.1,
            // The device checks once per step, after the integrator, and the CPU's
            // replay of the batch stayed finite.
            origin: None,
        })
    }

    fn sync(&mut self, scene: &mut Scene<T, D, K>) -> Result<()> {
        self.dev.download(scene)?;
        self.synced = true;
        Ok(())
    }

    fn on_host(&self) -> bool {
        false
    }

    fn registers(&self) -> Result<Registers> {
        // The device evaluates the derivatives again after a restart (to rounding the
        // same): what it reuses stays on the device.
        Ok(Registers {
            integrator: self.dev.integrator.name(),
            fresh: false,
        })
    }

    fn restore_registers(&mut self, _registers: Registers) {}
}

/// A list with at least one element (a storage binding cannot be empty).
fn nonempty(v: &[u32]) -> Vec<u32> {
    if v.is_empty() {
        vec![0]
    } else {
        v.to_vec()
    }
}
