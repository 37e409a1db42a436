//! Small helpers over wgpu: buffers, explicit bind-group layouts, compute pipelines, and
//! the workgroup counts of a dispatch over particles.

use crate::error::{Error, Result};
use wgpu::util::DeviceExt;

#[derive(Clone, Copy)]
pub enum Binding {
    Read,
    ReadWrite,
    Uniform,
}

pub fn storage(device: &wgpu::Device, label: &str, bytes: &[u8]) -> wgpu::Buffer {
    // A binding cannot be empty: pad to one word.
    let pad = [0u8; 4];
    let contents = if bytes.is_empty() { &pad[..] } else { bytes };
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents,
        usage: wgpu::BufferUsages::STORAGE
            | wgpu::BufferUsages::COPY_DST
            | wgpu::BufferUsages::COPY_SRC,
    })
}

pub fn zeroed(device: &wgpu::Device, label: &str, words: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: 4 * words.max(1) as u64,
        usage: wgpu::BufferUsages::STORAGE
            | wgpu::BufferUsages::COPY_DST
            | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    })
}

pub fn uniform(device: &wgpu::Device, label: &str, bytes: &[u8]) -> wgpu::Buffer {
    device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents: bytes,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
    })
}

pub fn words(v: &[u32]) -> Vec<u8> {
    v.iter().flat_map(|w| w.to_le_bytes()).collect()
}

pub fn floats(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|w| w.to_le_bytes()).collect()
}

/// Compute pipelines of one module sharing one bind-group layout, and a bind group for it.
pub struct Kernels {
    pub pipelines: Vec<(String, wgpu::ComputePipeline)>,
    pub bind_group: wgpu::BindGroup,
}

impl Kernels {
    /// Compiles `source` and makes a pipeline per entry point; `bindings` are numbered 0...
    pub fn new(
        device: &wgpu::Device,
        label: &str,
        source: &str,
        entries: &[&str],
        bindings: &[(Binding, &wgpu::Buffer)],
    ) -> Result<Self> {
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let desc = wgpu::ShaderModuleDescriptor {
            label: Some(label),
            source: wgpu::ShaderSource::Wgsl(source.into()),
        };
        let module = device.create_shader_module(desc);
        let layout_entries: Vec<wgpu::BindGroupLayoutEntry> = bindings
            .iter()
            .enumerate()
            .map(|(i, (b, _))| wgpu::BindGroupLayoutEntry {
                binding: i as u32,
                visibility: wgpu::ShaderStages::COMPUTE,
                ty: match b {
                    Binding::Uniform => wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    Binding::Read | Binding::ReadWrite => wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Storage {
                            read_only: matches!(b, Binding::Read),
                        },
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                },
                count: None,
            })
            .collect();
        let bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some(label),
            entries: &layout_entries,
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(label),
            bind_group_layouts: &[Some(&bgl)],
            immediate_size: 0,
        });
        let pipelines = entries
            .iter()
            .map(|e| {
                let p = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: Some(&format!("{label}::{e}")),
                    layout: Some(&layout),
                    module: &module,
                    entry_point: Some(e),
                    compilation_options: Default::default(),
                    cache: None,
                });
                (e.to_string(), p)
            })
            .collect();
        let group_entries: Vec<wgpu::BindGroupEntry> = bindings
            .iter()
            .enumerate()
            .map(|(i, (_, buf))| wgpu::BindGroupEntry {
                binding: i as u32,
                resource: buf.as_entire_binding(),
            })
            .collect();
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some(label),
            layout: &bgl,
            entries: &group_entries,
        });
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Input(format!(
                "the GPU rejected the kernel `{label}`: {e}\n--- WGSL ---\n{source}"
            )));
        }
        Ok(Kernels {
            pipelines,
            bind_group,
        })
    }

    pub fn pipeline(&self, entry: &str) -> &wgpu::ComputePipeline {
        &self
            .pipelines
            .iter()
            .find(|(e, _)| e == entry)
            .unwrap_or_else(|| panic!("no entry point {entry}"))
            .1
    }

    /// Dispatches `entry` with `groups` workgroups (split over two dimensions past 65535).
    pub fn dispatch(&self, pass: &mut wgpu::ComputePass<'_>, entry: &str, groups: u32) {
        if groups == 0 {
            return;
        }
        pass.set_pipeline(self.pipeline(entry));
        pass.set_bind_group(0, &self.bind_group, &[]);
        let x = groups.min(65535);
        pass.dispatch_workgroups(x, groups.div_ceil(x), 1);
    }
}

/// Workgroups of 64 invocations covering `n` items.
pub fn groups64(n: usize) -> u32 {
    n.div_ceil(64) as u32
}
