//! Every function of the maths library (`maths::LIBRARY`) evaluated on both backends on
//! the same inputs, singular matrices, zero, negative arguments and NaN included: the Rust
//! function of `dsl` on the CPU, the WGSL prelude or built-in on the device, both in f32.

use super::executor::read;
use super::pipelines::{storage, zeroed, Binding, Kernels};
use crate::maths::{MathsFunction, MathsKind, LIBRARY};
use crate::{dsl, Matrix, Vector};
use std::fmt::Write as _;

/// The arguments of one case: the i-th real, vector or matrix argument of a function takes
/// the i-th of each here, the integer is `powi`'s exponent.
struct Case<const D: usize> {
    reals: [f32; 3],
    vectors: [Vector<f32, D>; 2],
    matrix: Matrix<f32, D>,
    integer: i32,
}

const NAN: f32 = f32::NAN;

fn cases<const D: usize>() -> Vec<Case<D>> {
    let v = |a: [f32; 3]| Vector::<f32, D>::from_fn(|i, _| a[i]);
    // Rows as written; `from_fn` takes (row, column).
    let m = |rows: [[f32; 3]; 3]| Matrix::<f32, D>::from_fn(|r, c| rows[r][c]);
    let regular = m([[2.0, 1.0, 0.5], [0.5, 3.0, -1.0], [0.25, -0.5, 4.0]]);
    // Rank one in 2D and in 3D: the determinant is exactly zero in any order.
    let singular = m([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [3.0, 6.0, 9.0]]);
    let with_nan = m([[1.0, NAN, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    let tiny = m([[1e-7, 0.0, 0.0], [0.0, 1e-7, 0.0], [0.0, 0.0, 1e-7]]);
    let case = |reals, a, b, matrix, integer| Case {
        reals,
        vectors: [v(a), v(b)],
        matrix,
        integer,
    };
    vec![
        case(
            [0.7, 2.5, -1.25],
            [1.0, -2.0, 0.5],
            [0.3, 0.4, -1.0],
            regular,
            3,
        ),
        case([0.0, 0.0, 0.0], [0.0; 3], [0.0; 3], Matrix::zeros(), 0),
        case(
            [NAN, 1.0, 2.0],
            [NAN, 1.0, 0.0],
            [1.0, 1.0, 1.0],
            with_nan,
            -2,
        ),
        case([1.0, NAN, -3.0], [3.0, 4.0, 0.0], [NAN; 3], singular, 1),
        case(
            [-2.0, 2.0, 3.0],
            [-1.0, 0.0, 2.0],
            [2.0, -1.0, 0.0],
            tiny,
            2,
        ),
        case(
            [-8.0, 0.5, -1.0],
            [1e-3, 2e-3, 0.0],
            [5.0, 5.0, 5.0],
            singular,
            -1,
        ),
        case([1.0, f32::INFINITY, 0.5], [1.0; 3], [1.0; 3], regular, 5),
        case(
            [0.0, -1.0, 4.0],
            [2.0, 0.0, 1.0],
            [0.0, 3.0, 0.0],
            regular,
            -3,
        ),
        case(
            [3.0, 0.0, -0.5],
            [1.0, 2.0, 3.0],
            [4.0, 5.0, 6.0],
            regular,
            0,
        ),
        case(
            [-2.0, 3.0, 0.0],
            [0.0, 0.0, 1.0],
            [1.0, 0.0, 0.0],
            singular,
            4,
        ),
        case(
            [0.5, -f32::INFINITY, 1e30],
            [1e20, 1e20, 0.0],
            [1.0, 0.0, 0.0],
            with_nan,
            -4,
        ),
        case([-1.5, -3.0, -0.0], [-1.0; 3], [2.0; 3], tiny, 7),
    ]
}

fn width(kind: MathsKind, dim: usize) -> usize {
    match kind {
        MathsKind::Real | MathsKind::Integer => 1,
        MathsKind::Vector => dim,
        MathsKind::Matrix => dim * dim,
    }
}

/// A case's inputs as the kernel reads them: 3 reals, 2 vectors, a matrix (by column), the
/// integer.
fn pack<const D: usize>(c: &Case<D>) -> Vec<f32> {
    let mut out = c.reals.to_vec();
    for v in &c.vectors {
        out.extend(v.iter());
    }
    out.extend(c.matrix.iter()); // nalgebra iterates by column, as WGSL stores matrices
    out.push(c.integer as f32);
    out
}

/// What the CPU's `dsl` function gives on a case, flattened (matrices by column).
fn on_cpu<const D: usize>(f: &MathsFunction, c: &Case<D>) -> Vec<f32> {
    let [a, b, x] = c.reals;
    let [u, w] = c.vectors;
    let m = c.matrix;
    let r = |x: f32| vec![x];
    let v = |x: Vector<f32, D>| x.iter().copied().collect::<Vec<_>>();
    let mm = |x: Matrix<f32, D>| x.iter().copied().collect::<Vec<_>>();
    match f.name {
        "dot" => r(dsl::dot(u, w)),
        "norm" => r(dsl::norm(u)),
        "norm2" => r(dsl::norm2(u)),
        "sqrt" => r(dsl::sqrt(a)),
        "abs" => r(dsl::abs(a)),
        "exp" => r(dsl::exp(a)),
        "ln" => r(dsl::ln(a)),
        "sin" => r(dsl::sin(a)),
        "cos" => r(dsl::cos(a)),
        "tanh" => r(dsl::tanh(a)),
        "min" => r(dsl::min(a, b)),
        "max" => r(dsl::max(a, b)),
        "clamp" => r(dsl::clamp(a, b, x)),
        "powf" => r(dsl::powf(a, b)),
        "powi" => r(dsl::powi(a, c.integer)),
        "outer" => mm(dsl::outer(u, w)),
        "inverse" => mm(dsl::inverse(m)),
        "transpose" => mm(dsl::transpose(m)),
        "trace" => r(dsl::trace(m)),
        "det" => r(dsl::det(m)),
        "identity" => mm(dsl::identity::<f32, D>()),
        "zero_vector" => v(dsl::zero_vector::<f32, D>()),
        "zero_matrix" => mm(dsl::zero_matrix::<f32, D>()),
        other => panic!("the maths table names `{other}`, which this check does not call: add it"),
    }
}

/// The kernel: one invocation per case, every function of the library on it.
fn module(dim: usize, stride: usize, outputs: usize) -> String {
    let mut s = crate::wgsl::prelude(dim);
    let _ = write!(
        s,
        "@group(0) @binding(0) var<storage, read> ins: array<f32>;\n\
         @group(0) @binding(1) var<storage, read_write> outs: array<f32>;\n\
         fn rd_v(o: u32) -> VecN {{ var v = VecN(); for (var k = 0u; k < {dim}u; k++) {{ v[k] = ins[o + k]; }} return v; }}\n\
         fn rd_m(o: u32) -> MatN {{ var m = MatN(); for (var c = 0u; c < {dim}u; c++) {{ m[c] = rd_v(o + {dim}u * c); }} return m; }}\n\
         fn wr_v(o: u32, v: VecN) {{ for (var k = 0u; k < {dim}u; k++) {{ outs[o + k] = v[k]; }} }}\n\
         fn wr_m(o: u32, m: MatN) {{ for (var c = 0u; c < {dim}u; c++) {{ wr_v(o + {dim}u * c, m[c]); }} }}\n\
         @compute @workgroup_size(1)\nfn main(@builtin(global_invocation_id) g: vec3<u32>) {{\n\
         \x20   let i = g.x * {stride}u;\n    let o = g.x * {outputs}u;\n"
    );
    let (vectors_at, matrix_at, integer_at) = (3, 3 + 2 * dim, 3 + 2 * dim + dim * dim);
    let mut at = 0;
    for f in LIBRARY {
        let (mut nr, mut nv) = (0, 0);
        let args: Vec<String> = f
            .args
            .iter()
            .map(|k| match k {
                MathsKind::Real => {
                    nr += 1;
                    format!("ins[i + {}u]", nr - 1)
                }
                MathsKind::Vector => {
                    nv += 1;
                    format!("rd_v(i + {}u)", vectors_at + dim * (nv - 1))
                }
                MathsKind::Matrix => format!("rd_m(i + {matrix_at}u)"),
                MathsKind::Integer => format!("i32(ins[i + {integer_at}u])"),
            })
            .collect();
        let call = format!("{}({})", f.wgsl, args.join(", "));
        let _ = match f.result {
            MathsKind::Real => writeln!(s, "    outs[o + {at}u] = {call};"),
            MathsKind::Vector => writeln!(s, "    wr_v(o + {at}u, {call});"),
            MathsKind::Matrix => writeln!(s, "    wr_m(o + {at}u, {call});"),
            MathsKind::Integer => unreachable!("no function returns an integer"),
        };
        at += width(f.result, dim);
    }
    s.push_str("}\n");
    s
}

/// Both backends agree: the same NaN, the same infinity, and finite values within 2e-5 of
/// each other relative to the larger (at least 1): f32 rounding, and WGSL's accuracy for
/// exp, log, sin, cos, tanh and pow, a few ulps on lavapipe.
fn agree(cpu: f32, gpu: f32) -> bool {
    if cpu.is_nan() || gpu.is_nan() {
        return cpu.is_nan() && gpu.is_nan();
    }
    if cpu.is_infinite() || gpu.is_infinite() {
        return cpu == gpu;
    }
    (cpu - gpu).abs() <= 2e-5 * cpu.abs().max(gpu.abs()).max(1.0)
}

fn check<const D: usize>(gpu: &super::Gpu) -> Vec<String> {
    let cases = cases::<D>();
    let stride = pack(&cases[0]).len();
    let outputs: usize = LIBRARY.iter().map(|f| width(f.result, D)).sum();
    let input: Vec<f32> = cases.iter().flat_map(pack).collect();
    let bytes: Vec<u8> = input.iter().flat_map(|x| x.to_le_bytes()).collect();
    let dev = &gpu.device;
    let inp = storage(dev, "maths inputs", &bytes);
    let out = zeroed(dev, "maths outputs", outputs * cases.len());
    let kernels = Kernels::new(
        dev,
        "maths check",
        &module(D, stride, outputs),
        &["main"],
        &[(Binding::Read, &inp), (Binding::ReadWrite, &out)],
    )
    .expect("the maths check's module compiles");
    let staging = dev.create_buffer(&wgpu::BufferDescriptor {
        label: Some("maths download"),
        size: out.size(),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = dev.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_compute_pass(&Default::default());
        kernels.dispatch(&mut pass, "main", cases.len() as u32);
    }
    encoder.copy_buffer_to_buffer(&out, 0, &staging, 0, out.size());
    gpu.queue.submit([encoder.finish()]);
    let bytes = read(gpu, &staging).expect("the maths check's results come back");
    let device: Vec<f32> = bytes
        .chunks_exact(4)
        .map(|b| f32::from_le_bytes(b.try_into().unwrap()))
        .collect();
    let mut wrong = Vec::new();
    for (k, c) in cases.iter().enumerate() {
        let mut at = k * outputs;
        for f in LIBRARY {
            let cpu = on_cpu(f, c);
            let n = width(f.result, D);
            let gpu = &device[at..at + n];
            if !cpu.iter().zip(gpu).all(|(&a, &b)| agree(a, b)) {
                wrong.push(format!(
                    "{D}D case {k}: {} gives {cpu:?} on the CPU, {gpu:?} on the GPU",
                    f.name
                ));
            }
            at += n;
        }
    }
    wrong
}

#[test]
fn every_maths_function_agrees_on_both_backends() {
    let gpu = match super::gpu() {
        Ok(g) => g,
        Err(e) if std::env::var_os("CI").is_some() => panic!("CI is set, but {e}"),
        Err(e) => {
            eprintln!("SKIPPED (no GPU adapter; set CI=1 to make this a failure): {e}");
            return;
        }
    };
    let mut wrong = check::<2>(gpu);
    wrong.extend(check::<3>(gpu));
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
