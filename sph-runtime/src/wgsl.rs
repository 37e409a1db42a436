//! Composition of WGSL modules from the generated term functions. The macros emit one WGSL
//! function per term; here they are joined with the data layout of the systems they touch,
//! the maths prelude and a gather loop into one compute module per pass. Only the terms a
//! scene names are in its modules. (Executing them is the GPU executor's job.)

use crate::system::{FieldInfo, FieldKind, Role};
use crate::Kernel;
use std::fmt::Write as _;

/// Types and the maths library of the DSL in WGSL, for dimension `dim`.
pub fn prelude(dim: usize) -> String {
    let (v, m) = if dim == 2 {
        ("vec2<f32>", "mat2x2<f32>")
    } else {
        ("vec3<f32>", "mat3x3<f32>")
    };
    let mut s = format!(
        "alias Real = f32;\nalias VecN = {v};\nalias MatN = {m};\n\
         fn norm2(v: VecN) -> Real {{ return dot(v, v); }}\n\
         fn powi(x: Real, n: i32) -> Real {{\n    var r = 1.0;\n    for (var e = 0; e < abs(n); e++) {{ r = r * x; }}\n    if (n < 0) {{ return 1.0 / r; }}\n    return r;\n}}\n\
         fn zero_vector() -> VecN {{ return VecN(); }}\n\
         fn zero_matrix() -> MatN {{ return MatN(); }}\n"
    );
    if dim == 2 {
        s.push_str(
            "fn identity() -> MatN { return MatN(1.0, 0.0, 0.0, 1.0); }\n\
             fn outer(a: VecN, b: VecN) -> MatN { return MatN(a * b.x, a * b.y); }\n\
             fn trace(m: MatN) -> Real { return m[0][0] + m[1][1]; }\n\
             fn inverse_or_identity(m: MatN) -> MatN {\n    let d = determinant(m);\n    if (abs(d) < 1e-12) { return identity(); }\n    return MatN(m[1][1], -m[0][1], -m[1][0], m[0][0]) * (1.0 / d);\n}\n",
        );
    } else {
        s.push_str(
            "fn identity() -> MatN { return MatN(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0); }\n\
             fn outer(a: VecN, b: VecN) -> MatN { return MatN(a * b.x, a * b.y, a * b.z); }\n\
             fn trace(m: MatN) -> Real { return m[0][0] + m[1][1] + m[2][2]; }\n\
             fn inverse_or_identity(m: MatN) -> MatN {\n    let d = determinant(m);\n    if (abs(d) < 1e-12) { return identity(); }\n    let adj = transpose(MatN(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1])));\n    return adj * (1.0 / d);\n}\n",
        );
    }
    s.push_str("struct Pair { r_ab: VecN, r: Real, w: Real, dw: Real, grad_w: VecN, h: Real }\n");
    s
}

fn comps(kind: FieldKind, dim: usize) -> usize {
    match kind {
        FieldKind::Scalar => 1,
        FieldKind::Vector => dim,
        FieldKind::Matrix => dim * dim,
    }
}

fn wgsl_type(kind: FieldKind) -> &'static str {
    match kind {
        FieldKind::Scalar => "Real",
        FieldKind::Vector => "VecN",
        FieldKind::Matrix => "MatN",
    }
}

/// Accessors `X_name(i)` (and setters `X_set_name(i, v)` where `writable`) for every field
/// of a system stored in one `array<f32>` buffer; `meta[0]` is the particle count and
/// `meta[1 + field]` the field's offset. Parameters are stored once.
fn accessors(side: &str, buffer: &str, fields: &[FieldInfo], dim: usize, writable: bool) -> String {
    let mut s = String::new();
    for (f, info) in fields.iter().enumerate() {
        let c = comps(info.kind, dim);
        let ty = wgsl_type(info.kind);
        let base = if info.role == Role::Param {
            format!("{buffer}_meta[{}u]", f + 1)
        } else {
            format!("{buffer}_meta[{}u] + {c}u * i", f + 1)
        };
        let parts: Vec<String> = (0..c).map(|k| format!("{buffer}_data[o + {k}u]")).collect();
        let _ = writeln!(
            s,
            "fn {side}_{}(i: u32) -> {ty} {{ let o = {base}; return {ty}({}); }}",
            info.name,
            parts.join(", ")
        );
        if writable && info.role != Role::Param {
            let mut body = String::new();
            for k in 0..c {
                let comp = match info.kind {
                    FieldKind::Scalar => "v".to_string(),
                    FieldKind::Vector => format!("v[{k}]"),
                    FieldKind::Matrix => format!("v[{}][{}]", k / dim, k % dim),
                };
                let _ = write!(body, " {buffer}_data[o + {k}u] = {comp};");
            }
            let _ = writeln!(
                s,
                "fn {side}_set_{}(i: u32, v: {ty}) {{ let o = {base};{body} }}",
                info.name
            );
        }
    }
    s
}

fn acc_struct(fields: &[FieldInfo]) -> String {
    let members: Vec<String> = fields
        .iter()
        .filter(|f| matches!(f.role, Role::Aux | Role::Derivative))
        .map(|f| format!("{}: {}", f.name, wgsl_type(f.kind)))
        .collect();
    if members.is_empty() {
        "struct AccA { unused: Real }\n".into()
    } else {
        format!("struct AccA {{ {} }}\n", members.join(", "))
    }
}

fn position_name(fields: &[FieldInfo]) -> &'static str {
    fields
        .iter()
        .find(|f| f.role == Role::Position)
        .map(|f| f.name)
        .unwrap_or("x")
}

/// The compute module of one fused pair pass: `a` gathers `terms` over the particles of
/// `b` within the kernel support (all pairs here; the GPU executor swaps in its grid).
#[allow(clippy::too_many_arguments)]
pub fn pair_module<K: Kernel>(
    dim: usize,
    a: &[FieldInfo],
    b: &[FieldInfo],
    same_system: bool,
    names: &[&str],
    terms: &[&str],
    functions: &[&str],
    writes: &[&str],
) -> String {
    let mut s = prelude(dim);
    s.push_str(
        "struct Kernel { h: Real, radius: Real, norm_w: Real, norm_dw: Real }\n\
         @group(0) @binding(0) var<storage, read_write> A_data: array<f32>;\n\
         @group(0) @binding(1) var<storage, read> A_meta: array<u32>;\n\
         @group(0) @binding(4) var<uniform> kernel: Kernel;\n",
    );
    s.push_str(&accessors("A", "A", a, dim, true));
    if same_system {
        s.push_str(&accessors("B", "A", b, dim, false));
    } else {
        s.push_str(
            "@group(0) @binding(2) var<storage, read> B_data: array<f32>;\n\
             @group(0) @binding(3) var<storage, read> B_meta: array<u32>;\n",
        );
        s.push_str(&accessors("B", "B", b, dim, false));
    }
    s.push_str(&acc_struct(a));
    let mut kf = Vec::new();
    K::wgsl(&mut kf);
    for f in kf.iter().chain(functions.iter()) {
        if !s.contains(f) {
            s.push_str(f);
        }
    }
    for t in terms {
        s.push_str(t);
    }
    let calls: String = names
        .iter()
        .map(|n| format!("        pair_{n}(i, j, k, &acc);\n"))
        .collect();
    let mut written: Vec<&str> = writes.to_vec();
    written.sort();
    written.dedup();
    let stores: String = written
        .iter()
        .map(|w| format!("    A_set_{w}(i, A_{w}(i) + acc.{w});\n"))
        .collect();
    let (xa, xb) = (position_name(a), position_name(b));
    let nb = if same_system {
        "A_meta[0]"
    } else {
        "B_meta[0]"
    };
    let _ = write!(
        s,
        "@compute @workgroup_size(64)\nfn main(@builtin(global_invocation_id) gid: vec3<u32>) {{\n\
         \x20   let i = gid.x;\n    if (i >= A_meta[0]) {{ return; }}\n    var acc = AccA();\n    let xi = A_{xa}(i);\n\
         \x20   for (var j = 0u; j < {nb}; j++) {{\n        let r_ab = xi - B_{xb}(j);\n        let r2 = dot(r_ab, r_ab);\n\
         \x20       if (r2 >= kernel.radius * kernel.radius) {{ continue; }}\n        var k: Pair;\n        k.r_ab = r_ab;\n        k.r = sqrt(r2);\n        k.h = kernel.h;\n\
         \x20       k.w = kernel.norm_w * {}(k.r / kernel.h);\n        k.dw = kernel.norm_dw * {}(k.r / kernel.h);\n\
         \x20       k.grad_w = select(VecN(), r_ab * (k.dw / k.r), k.r > 1e-9 * kernel.h);\n{calls}    }}\n{stores}}}\n",
        K::SHAPE_FN,
        K::DERIVATIVE_FN
    );
    s
}

/// The compute module of an update pass.
pub fn update_module(
    dim: usize,
    a: &[FieldInfo],
    names: &[&str],
    terms: &[&str],
    functions: &[&str],
) -> String {
    let mut s = prelude(dim);
    s.push_str(
        "@group(0) @binding(0) var<storage, read_write> A_data: array<f32>;\n\
         @group(0) @binding(1) var<storage, read> A_meta: array<u32>;\n",
    );
    s.push_str(&accessors("A", "A", a, dim, true));
    for f in functions.iter().chain(terms.iter()) {
        s.push_str(f);
    }
    let calls: String = names
        .iter()
        .map(|n| format!("    update_{n}(i);\n"))
        .collect();
    let _ = write!(
        s,
        "@compute @workgroup_size(64)\nfn main(@builtin(global_invocation_id) gid: vec3<u32>) {{\n\
         \x20   let i = gid.x;\n    if (i >= A_meta[0]) {{ return; }}\n{calls}}}\n"
    );
    s
}
