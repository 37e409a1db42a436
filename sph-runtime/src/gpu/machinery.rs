//! Hand-written runtime machinery on the device (no method code): the neighbour grid's
//! counting sort and prefix sum, and the step size (the least of the step limits the
//! methods declare, whose kernels `wgsl::step_limit_module` generates).

use super::pipelines::{floats, groups64, storage, uniform, words, zeroed, Binding, Kernels};
use super::Gpu;
use crate::error::Result;
use crate::periodic::Periodic;
use crate::wgsl::{grid_functions, prelude, NO_BOUND_BITS, STEP_CONTROL};

/// Counts per workgroup of the scan: 256 invocations of 4 cells each.
const SCAN_BLOCK: u32 = 1024;

const SORT: &str = r#"
struct SortParams { n: u32, pos_offset: u32, table: u32, inv_cell: f32 }
@group(0) @binding(0) var<storage, read> data: array<f32>;
@group(0) @binding(1) var<uniform> params: SortParams;
@group(0) @binding(2) var<storage, read_write> counts: array<atomic<u32>>;
@group(0) @binding(3) var<storage, read_write> buckets: array<u32>;
@group(0) @binding(4) var<storage, read_write> ranks: array<u32>;
@group(0) @binding(5) var<storage, read_write> cell_start: array<u32>;
@group(0) @binding(6) var<storage, read_write> sorted: array<u32>;
@group(0) @binding(7) var<storage, read_write> block_sums: array<u32>;

var<workgroup> tmp: array<u32, 256>;

fn position(i: u32) -> VecN {
    var x = VecN();
    for (var k = 0u; k < DIM; k++) { x[k] = data[params.pos_offset + DIM * i + k]; }
    return x;
}

// Each particle's bucket, and its rank among the particles of that bucket.
@compute @workgroup_size(64)
fn count(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = gid.x + gid.y * nwg.x * 64u;
    if (i >= params.n) { return; }
    let b = grid_hash(grid_cell(position(i), params.inv_cell), params.table - 1u);
    buckets[i] = b;
    ranks[i] = atomicAdd(&counts[b], 1u);
}

fn exclusive_scan(l: u32, v: u32) -> u32 {
    tmp[l] = v;
    workgroupBarrier();
    for (var off = 1u; off < 256u; off = off << 1u) {
        var t = 0u;
        if (l >= off) { t = tmp[l - off]; }
        workgroupBarrier();
        tmp[l] = tmp[l] + t;
        workgroupBarrier();
    }
    return tmp[l] - v;
}

// The prefix sum of the counts in three passes: block totals, their scan, the scan within
// each block offset by its block's start.
@compute @workgroup_size(256)
fn scan_reduce(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let base = wid.x * 1024u + lid.x * 4u;
    var s = 0u;
    for (var k = 0u; k < 4u; k++) { s += atomicLoad(&counts[base + k]); }
    let before = exclusive_scan(lid.x, s);
    if (lid.x == 255u) { block_sums[wid.x] = before + s; }
}

@compute @workgroup_size(256)
fn scan_blocks(@builtin(local_invocation_id) lid: vec3<u32>) {
    let blocks = params.table / 1024u;
    let per = (blocks + 255u) / 256u;
    let first = lid.x * per;
    var s = 0u;
    for (var k = 0u; k < per; k++) { if (first + k < blocks) { s += block_sums[first + k]; } }
    var run = exclusive_scan(lid.x, s);
    for (var k = 0u; k < per; k++) {
        if (first + k < blocks) {
            let v = block_sums[first + k];
            block_sums[first + k] = run;
            run += v;
        }
    }
}

@compute @workgroup_size(256)
fn scan_apply(@builtin(local_invocation_id) lid: vec3<u32>, @builtin(workgroup_id) wid: vec3<u32>) {
    let base = wid.x * 1024u + lid.x * 4u;
    var c: array<u32, 4>;
    var s = 0u;
    for (var k = 0u; k < 4u; k++) { c[k] = atomicLoad(&counts[base + k]); s += c[k]; }
    var run = block_sums[wid.x] + exclusive_scan(lid.x, s);
    for (var k = 0u; k < 4u; k++) { cell_start[base + k] = run; run += c[k]; }
    if (wid.x == 0u && lid.x == 0u) { cell_start[params.table] = params.n; }
}

@compute @workgroup_size(64)
fn scatter(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = gid.x + gid.y * nwg.x * 64u;
    if (i >= params.n) { return; }
    sorted[cell_start[buckets[i]] + ranks[i]] = i;
}

// Atomics hand out ranks in any order; sorting each bucket by particle index makes the
// order of neighbours, hence of the sums, the same in every run.
@compute @workgroup_size(64)
fn order_buckets(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let b = gid.x + gid.y * nwg.x * 64u;
    if (b >= params.table) { return; }
    let first = cell_start[b];
    let end = cell_start[b + 1u];
    for (var q = first + 1u; q < end; q++) {
        let v = sorted[q];
        var p = q;
        while (p > first && sorted[p - 1u] > v) {
            sorted[p] = sorted[p - 1u];
            p--;
        }
        sorted[p] = v;
    }
}
"#;

/// The neighbour grid of one system on the device, rebuilt from its positions.
pub struct DeviceGrid {
    pub table: u32,
    pub cell_start: wgpu::Buffer,
    pub sorted: wgpu::Buffer,
    counts: wgpu::Buffer,
    params: wgpu::Buffer,
    kernels: Kernels,
    /// Room for this many particles: what the kernels are dispatched over (they stop at
    /// the live count, `params.n`).
    capacity: usize,
}

impl DeviceGrid {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        gpu: &Gpu,
        name: &str,
        dim: usize,
        data: &wgpu::Buffer,
        (n, capacity): (usize, usize),
        pos_offset: u32,
        cell: f32,
        periodic: Option<&Periodic>,
    ) -> Result<Self> {
        let dev = &gpu.device;
        // Twice as many buckets as particles keeps collisions rare; a power of two (at
        // least one scan block) makes the hash a mask and the scan blocks whole.
        let table = (2 * capacity).next_power_of_two().max(SCAN_BLOCK as usize) as u32;
        let mut p = words(&[n as u32, pos_offset, table]);
        p.extend((1.0 / cell).to_le_bytes());
        let params = uniform(dev, "sort params", &p);
        let counts = zeroed(dev, "grid counts", table as usize);
        let buckets = zeroed(dev, "grid buckets", capacity);
        let ranks = zeroed(dev, "grid ranks", capacity);
        let cell_start = zeroed(dev, "grid cell start", table as usize + 1);
        let sorted = zeroed(dev, "grid sorted", capacity);
        let block_sums = zeroed(dev, "grid block sums", (table / SCAN_BLOCK) as usize);
        let source = format!(
            "{}{}const DIM: u32 = {dim}u;\n{SORT}",
            prelude(dim),
            grid_functions(dim, periodic)
        );
        let kernels = Kernels::new(
            dev,
            &format!("grid of {name}"),
            &source,
            &[
                "count",
                "scan_reduce",
                "scan_blocks",
                "scan_apply",
                "scatter",
                "order_buckets",
            ],
            &[
                (Binding::Read, data),
                (Binding::Uniform, &params),
                (Binding::ReadWrite, &counts),
                (Binding::ReadWrite, &buckets),
                (Binding::ReadWrite, &ranks),
                (Binding::ReadWrite, &cell_start),
                (Binding::ReadWrite, &sorted),
                (Binding::ReadWrite, &block_sums),
            ],
        )?;
        Ok(DeviceGrid {
            table,
            cell_start,
            sorted,
            counts,
            params,
            kernels,
            capacity,
        })
    }

    /// Takes `n` live particles (at most the capacity) from the next build on.
    pub fn set_count(&self, gpu: &Gpu, n: usize) {
        gpu.queue.write_buffer(&self.params, 0, &words(&[n as u32]));
    }

    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.clear_buffer(&self.counts, 0, None);
        let mut pass = encoder.begin_compute_pass(&Default::default());
        let k = &self.kernels;
        k.dispatch(&mut pass, "count", groups64(self.capacity));
        k.dispatch(&mut pass, "scan_reduce", self.table / SCAN_BLOCK);
        k.dispatch(&mut pass, "scan_blocks", 1);
        k.dispatch(&mut pass, "scan_apply", self.table / SCAN_BLOCK);
        k.dispatch(&mut pass, "scatter", groups64(self.capacity));
        k.dispatch(&mut pass, "order_buckets", groups64(self.table as usize));
    }
}

const STEP: &str = r#"
@group(0) @binding(0) var<storage, read_write> control: StepControl;
@group(0) @binding(1) var<storage, read_write> least: array<atomic<u32>>;
@group(0) @binding(2) var<storage, read_write> status: array<atomic<u32>>;
@group(0) @binding(3) var<storage, read_write> dts: array<f32>;

// dt = min(the least of the step limits, the run's bound), landing on the next stop: the
// remaining time is taken whole when it is within one step, halved within 1.5 steps.
@compute @workgroup_size(1)
fn step_size() {
    let s = control.step;
    var dt = min(bitcast<f32>(atomicLoad(&least[0])), control.dt_limit);
    atomicStore(&least[0], NO_BOUND_BITS);
    var bad = false;
    for (var k = 0u; k < control.systems; k++) {
        bad = bad || atomicLoad(&status[2u * k]) != 0xffffffffu;
    }
    if (bad || control.landed != 0u || control.failed != 0u) {
        dt = 0.0;
    } else if (!(dt > 0.0) || dt > 3.0e38) {
        control.failed = 1u;
        dts[s] = dt;
        dt = 0.0;
    } else {
        let rem = control.remaining;
        if (dt >= rem) {
            dt = rem;
            control.landed = 1u;
        } else if (1.5 * dt > rem) {
            dt = 0.5 * rem;
        }
        control.remaining = rem - dt;
        control.steps_taken += 1u;
    }
    control.dt = dt;
    if (control.failed == 0u) { dts[s] = dt; }
    control.step = s + 1u;
}
"#;

/// The step control on the device: the least of the step limits, the step size of every
/// step of a batch, and the watchdog's report.
pub struct StepMachinery {
    pub control: wgpu::Buffer,
    pub status: wgpu::Buffer,
    pub dts: wgpu::Buffer,
    least: wgpu::Buffer,
    step: Kernels,
    /// One kernel per step limit, with its system's particle count.
    limits: Vec<(Kernels, usize)>,
}

/// What the host sets before a batch.
pub struct ControlInit {
    pub remaining: f32,
    pub cfl: f32,
    pub dt_limit: f32,
    pub systems: u32,
}

/// The system a step limit reduces over: its data and layout, its particle count and its
/// smoothing length.
pub struct LimitedSystem<'a> {
    pub data: &'a wgpu::Buffer,
    pub meta: &'a wgpu::Buffer,
    pub n: usize,
    pub h: f64,
}

pub const MAX_BATCH: usize = 256;

impl StepMachinery {
    pub fn new(gpu: &Gpu, systems: usize) -> Result<Self> {
        let dev = &gpu.device;
        let control = zeroed(dev, "step control", 12);
        let status = zeroed(dev, "watchdog", 2 * systems);
        let dts = zeroed(dev, "step sizes", MAX_BATCH);
        let least = storage(dev, "least step limit", &words(&[NO_BOUND_BITS]));
        let step = Kernels::new(
            dev,
            "step size",
            &format!("{STEP_CONTROL}const NO_BOUND_BITS: u32 = {NO_BOUND_BITS}u;\n{STEP}"),
            &["step_size"],
            &[
                (Binding::ReadWrite, &control),
                (Binding::ReadWrite, &least),
                (Binding::ReadWrite, &status),
                (Binding::ReadWrite, &dts),
            ],
        )?;
        Ok(StepMachinery {
            control,
            status,
            dts,
            least,
            step,
            limits: Vec::new(),
        })
    }

    /// A step limit's kernel (`wgsl::step_limit_module`) over the particles of `system`.
    pub fn add_limit(
        &mut self,
        gpu: &Gpu,
        label: &str,
        source: &str,
        system: LimitedSystem<'_>,
    ) -> Result<()> {
        let LimitedSystem { data, meta, n, h } = system;
        // The system's smoothing length (`k.h` of the limit), padded to a uniform's 16 bytes.
        let smoothing = uniform(
            &gpu.device,
            "smoothing length",
            &floats(&[h as f32, 0.0, 0.0, 0.0]),
        );
        let k = Kernels::new(
            &gpu.device,
            label,
            source,
            &["main"],
            &[
                (Binding::Read, data),
                (Binding::Read, meta),
                (Binding::Read, &self.control),
                (Binding::ReadWrite, &self.least),
                (Binding::Uniform, &smoothing),
            ],
        )?;
        self.limits.push((k, n));
        Ok(())
    }

    /// Resets the control for a batch (the watchdog keeps its report).
    pub fn start_batch(&self, gpu: &Gpu, c: &ControlInit) {
        let mut b = Vec::new();
        b.extend(0f32.to_le_bytes()); // dt
        b.extend(c.remaining.to_le_bytes());
        b.extend(words(&[0, 0])); // step, landed
        b.extend(c.cfl.to_le_bytes());
        b.extend(0f32.to_le_bytes()); // pad (each step limit binds its h)
        b.extend(c.dt_limit.to_le_bytes());
        b.extend(words(&[c.systems, 0, 0, 0, 0])); // systems, steps_taken, failed, pad
        gpu.queue.write_buffer(&self.control, 0, &b);
    }

    pub fn reset_watchdog(&self, gpu: &Gpu, systems: usize) {
        gpu.queue
            .write_buffer(&self.status, 0, &words(&vec![u32::MAX; 2 * systems]));
    }

    /// The size of the next step, from the current state (`limits`: whether the scene's
    /// step limits apply; without them the step is the run's bound).
    pub fn encode_step_size(&self, pass: &mut wgpu::ComputePass<'_>, limits: bool) {
        if limits {
            for (k, n) in &self.limits {
                k.dispatch(pass, "main", groups64(*n));
            }
        }
        self.step.dispatch(pass, "step_size", 1);
    }
}
