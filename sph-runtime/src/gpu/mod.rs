//! The GPU backend: a whole time step on the device through wgpu. The neighbour search
//! (a hashed uniform grid, counting sort by cell with u32 atomics and a prefix sum), the
//! passes the DSL generated, the integrator stages, the step-size reduction and the
//! watchdog all run as compute dispatches; particle data stays on the device and comes
//! back only when a callback asks for it (output times) and at the end.
//!
//! The method kernels are the WGSL the macros emitted for the terms a scene names
//! (`Scene::wgsl_modules`); what is written here by hand is machinery only: sort, scan,
//! reductions, the step control.

mod cell_order;
mod executor;
mod layout;
mod machinery;
#[cfg(test)]
mod maths_check;
mod pipelines;

pub use executor::{DeviceScene, GpuExecutor, PhaseTimes};

use crate::error::{Error, Result};
use std::sync::OnceLock;

/// The device every GPU run of this process shares.
pub struct Gpu {
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
    pub info: wgpu::AdapterInfo,
    pub limits: wgpu::Limits,
}

impl Gpu {
    /// The adapter's name and kind, e.g. `llvmpipe (LLVM 15.0.6, 256 bits) (Cpu, Vulkan)`.
    pub fn describe(&self) -> String {
        format!(
            "{} ({:?}, {:?})",
            self.info.name, self.info.device_type, self.info.backend
        )
    }

    /// A software rasteriser (lavapipe, SwiftShader): its times say nothing of a GPU's.
    pub fn is_software(&self) -> bool {
        self.info.device_type == wgpu::DeviceType::Cpu
    }
}

static GPU: OnceLock<std::result::Result<Gpu, String>> = OnceLock::new();

/// Opens the GPU (once per process). `WGPU_BACKEND` and `WGPU_ADAPTER_NAME` choose among
/// several adapters.
pub fn gpu() -> Result<&'static Gpu> {
    GPU.get_or_init(open)
        .as_ref()
        .map_err(|e| Error::Input(e.clone()))
}

fn open() -> std::result::Result<Gpu, String> {
    // Mesa warns on every start without it; a private folder quiets it.
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        let dir = std::env::temp_dir().join("sph-xdg-runtime");
        let _ = std::fs::create_dir_all(&dir);
        std::env::set_var("XDG_RUNTIME_DIR", dir);
    }
    let instance =
        wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
    let adapter = pollster::block_on(wgpu::util::initialize_adapter_from_env_or_default(
        &instance, None,
    ))
    .map_err(|e| {
        format!(
            "no GPU adapter found ({e}). The GPU backend needs a Vulkan driver on Linux (a \
             GPU's own, or Mesa's software one, lavapipe: `apt-get install mesa-vulkan-drivers \
             libvulkan1`), Metal on macOS, DX12 or Vulkan on Windows. Or run on the CPU with \
             `--backend cpu`."
        )
    })?;
    let info = adapter.get_info();
    let limits = adapter.limits();
    if limits.max_storage_buffers_per_shader_stage < 7 {
        return Err(format!(
            "the GPU adapter {} allows {} storage buffers per shader stage; the GPU backend needs 7",
            info.name, limits.max_storage_buffers_per_shader_stage
        ));
    }
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some("sph"),
        required_features: wgpu::Features::empty(),
        required_limits: limits.clone(),
        experimental_features: wgpu::ExperimentalFeatures::disabled(),
        memory_hints: wgpu::MemoryHints::Performance,
        trace: wgpu::Trace::Off,
    }))
    .map_err(|e| format!("the GPU adapter {} refused a device: {e}", info.name))?;
    Ok(Gpu {
        device,
        queue,
        info,
        limits,
    })
}
