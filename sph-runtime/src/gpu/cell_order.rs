//! The device's storage in cell order, as the CPU's (`scene::cell_order`): every few
//! steps, right after a system's grid is built, its particles are gathered into the
//! grid's order, every per-particle field and register, so that the particles of a cell
//! sit side by side and the invocations of a workgroup load the same neighbours. The
//! grid's list then reads the identity (its cell starts stay right), and `upload` keeps,
//! for each slot, the slot its particle had at upload, by which downloads and the
//! watchdog put particles back in the scene's order.

use super::executor::read;
use super::machinery::DeviceGrid;
use super::pipelines::{groups64, storage, words, zeroed, Binding, Kernels};
use super::Gpu;
use crate::error::Result;
use std::fmt::Write;

/// The gather of one system into its grid's order.
pub struct DeviceOrder {
    /// The slot at upload of the particle in each slot (read by the watchdog's kernel).
    pub upload: wgpu::Buffer,
    /// `upload` at the last snapshot.
    snapshot: wgpu::Buffer,
    next_upload: wgpu::Buffer,
    scratch: wgpu::Buffer,
    staging: wgpu::Buffer,
    /// (offset, components) in f32 of what moves with a particle (`SystemLayout`).
    pub ranges: Vec<(u32, u32)>,
    kernels: Kernels,
    n: usize,
    /// Whether the system moves: one that does not is sorted once.
    moves: bool,
    sorted_once: bool,
}

/// The gather kernel: slot s takes the particle the grid lists at s.
fn gather_module(n: usize, ranges: &[(u32, u32)]) -> String {
    let mut s = String::from(
        "@group(0) @binding(0) var<storage, read> data: array<f32>;\n\
         @group(0) @binding(1) var<storage, read_write> scratch: array<f32>;\n\
         @group(0) @binding(2) var<storage, read_write> sorted: array<u32>;\n\
         @group(0) @binding(3) var<storage, read> upload: array<u32>;\n\
         @group(0) @binding(4) var<storage, read_write> next_upload: array<u32>;\n\
         @compute @workgroup_size(64)\n\
         fn gather(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {\n",
    );
    let _ = writeln!(
        s,
        "    let s = {};\n    if (s >= {n}u) {{ return; }}\n    let j = sorted[s];",
        crate::wgsl::PARTICLE_INDEX
    );
    for &(o, c) in ranges {
        let _ = writeln!(
            s,
            "    for (var k = 0u; k < {c}u; k++) {{ scratch[{o}u + {c}u * s + k] = data[{o}u + {c}u * j + k]; }}"
        );
    }
    // Each invocation reads and writes only its own entry of the list.
    s.push_str("    next_upload[s] = upload[j];\n    sorted[s] = s;\n}\n");
    s
}

impl DeviceOrder {
    pub fn new(
        gpu: &Gpu,
        name: &str,
        data: &wgpu::Buffer,
        grid: &DeviceGrid,
        ranges: Vec<(u32, u32)>,
        n: usize,
        moves: bool,
    ) -> Result<Self> {
        let dev = &gpu.device;
        let identity: Vec<u32> = (0..n as u32).collect();
        let upload = storage(dev, "slot at upload", &words(&identity));
        let snapshot = storage(dev, "slot at upload, snapshot", &words(&identity));
        let next_upload = zeroed(dev, "slot at upload, next", n);
        let scratch = zeroed(dev, "cell sort scratch", (data.size() / 4) as usize);
        let staging = dev.create_buffer(&wgpu::BufferDescriptor {
            label: Some("slot at upload, download"),
            size: 4 * n.max(1) as u64,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let kernels = Kernels::new(
            dev,
            &format!("cell sort of {name}"),
            &gather_module(n, &ranges),
            &["gather"],
            &[
                (Binding::Read, data),
                (Binding::ReadWrite, &scratch),
                (Binding::ReadWrite, &grid.sorted),
                (Binding::Read, &upload),
                (Binding::ReadWrite, &next_upload),
            ],
        )?;
        Ok(DeviceOrder {
            upload,
            snapshot,
            next_upload,
            scratch,
            staging,
            ranges,
            kernels,
            n,
            moves,
            sorted_once: false,
        })
    }

    /// Gathers `data` into the order of the grid just built (a system that does not move
    /// only the first time).
    pub fn encode(&mut self, encoder: &mut wgpu::CommandEncoder, data: &wgpu::Buffer) {
        if self.sorted_once && !self.moves {
            return;
        }
        self.sorted_once = true;
        {
            let mut pass = encoder.begin_compute_pass(&Default::default());
            self.kernels.dispatch(&mut pass, "gather", groups64(self.n));
        }
        for &(o, c) in &self.ranges {
            let (at, len) = (4 * o as u64, 4 * (c as usize * self.n) as u64);
            if len > 0 {
                encoder.copy_buffer_to_buffer(&self.scratch, at, data, at, len);
            }
        }
        encoder.copy_buffer_to_buffer(&self.next_upload, 0, &self.upload, 0, self.upload.size());
    }

    /// Keeps the order with the data's snapshot.
    pub fn snapshot(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.copy_buffer_to_buffer(&self.upload, 0, &self.snapshot, 0, self.upload.size());
    }

    /// Copies the slot at upload of each slot, now or at the last snapshot, for
    /// `upload_slots` (in the encoder that copies the data down).
    pub fn encode_download(&self, encoder: &mut wgpu::CommandEncoder, snapshot: bool) {
        let from = if snapshot {
            &self.snapshot
        } else {
            &self.upload
        };
        encoder.copy_buffer_to_buffer(from, 0, &self.staging, 0, self.staging.size());
    }

    /// The slots `encode_download` copied, once its encoder is submitted.
    pub fn upload_slots(&self, gpu: &Gpu) -> Result<Vec<u32>> {
        let bytes = read(gpu, &self.staging)?;
        Ok(bytes
            .chunks_exact(4)
            .take(self.n)
            .map(|c| u32::from_le_bytes(c.try_into().unwrap()))
            .collect())
    }
}
