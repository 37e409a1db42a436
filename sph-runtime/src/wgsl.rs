//! Composition of WGSL modules from the generated term functions. The macros emit one WGSL
//! function per term; here they are joined with the data layout of the systems they touch,
//! the maths prelude and a gather loop into one compute module per pass. Only the terms a
//! scene names are in its modules. (Executing them is the GPU executor's job.)

use crate::periodic::Periodic;
use crate::system::{FieldInfo, FieldKind, Role};
use crate::Kernel;
use std::fmt::Write as _;

/// Types and the maths library of the DSL in WGSL, for dimension `dim`: the prelude
/// functions of `maths::LIBRARY` (the rest are WGSL built-ins).
pub fn prelude(dim: usize) -> String {
    let (v, m) = if dim == 2 {
        ("vec2<f32>", "mat2x2<f32>")
    } else {
        ("vec3<f32>", "mat3x3<f32>")
    };
    let mut s = format!("alias Real = f32;\nalias VecN = {v};\nalias MatN = {m};\n");
    // NaN told by its bits: a comparison with NaN is not to be trusted on every driver.
    s.push_str(
        "fn dsl_is_nan(x: Real) -> bool { return (bitcast<u32>(x) & 0x7fffffffu) > 0x7f800000u; }\n",
    );
    for f in crate::maths::LIBRARY {
        s.push_str(if dim == 2 { f.wgsl_2d } else { f.wgsl_3d });
    }
    s.push_str("struct Pair { r_ab: VecN, r: Real, w: Real, dw: Real, grad_w: VecN, h: Real }\n");
    s
}

fn wgsl_type(kind: FieldKind) -> &'static str {
    match kind {
        FieldKind::Scalar => "Real",
        FieldKind::Vector => "VecN",
        FieldKind::Matrix => "MatN",
    }
}

#[allow(clippy::too_many_arguments)]
/// One accessor `X_name(i)` (and a setter `X_set_name(i, v)` where `writable`) of a field
/// stored in one `array<f32>` buffer at the offset `meta[slot]`: per-particle values lie
/// `components` apart, a parameter is stored once. Matrices are column-major, as WGSL's.
fn accessor(
    side: &str,
    buffer: &str,
    name: &str,
    slot: usize,
    kind: FieldKind,
    param: bool,
    dim: usize,
    writable: bool,
) -> String {
    let c = kind.components(dim);
    let ty = wgsl_type(kind);
    let base = if param {
        format!("{buffer}_meta[{slot}u]")
    } else {
        format!("{buffer}_meta[{slot}u] + {c}u * i")
    };
    let parts: Vec<String> = (0..c).map(|k| format!("{buffer}_data[o + {k}u]")).collect();
    let mut s = format!(
        "fn {side}_{name}(i: u32) -> {ty} {{ let o = {base}; return {ty}({}); }}\n",
        parts.join(", ")
    );
    if writable && !param {
        let body = component_stores(buffer, kind, dim);
        let _ = writeln!(
            s,
            "fn {side}_set_{name}(i: u32, v: {ty}) {{ let o = {base};{body} }}"
        );
    }
    s
}

/// A setter's body: the value `v`'s components into `buffer`'s data from `o`.
fn component_stores(buffer: &str, kind: FieldKind, dim: usize) -> String {
    let mut body = String::new();
    for k in 0..kind.components(dim) {
        let comp = match kind {
            FieldKind::Scalar => "v".to_string(),
            FieldKind::Vector => format!("v[{k}]"),
            FieldKind::Matrix => format!("v[{}][{}]", k / dim, k % dim),
        };
        let _ = write!(body, " {buffer}_data[o + {k}u] = {comp};");
    }
    body
}

/// Accessors for every field of a system; `meta[0]` is the particle count and
/// `meta[1 + field]` the field's offset.
fn accessors(side: &str, buffer: &str, fields: &[FieldInfo], dim: usize, writable: bool) -> String {
    fields
        .iter()
        .enumerate()
        .map(|(f, info)| {
            accessor(
                side,
                buffer,
                info.name,
                f + 1,
                info.kind,
                info.role == Role::Param,
                dim,
                writable,
            )
        })
        .collect()
}

/// The accumulator of a pair module, with the entries of the per-contact fields its
/// terms name (`used`).
fn acc_struct(fields: &[FieldInfo], used: &[&str]) -> String {
    let mut members: Vec<String> = fields
        .iter()
        .filter(|f| matches!(f.role, Role::Aux | Role::Advection | Role::Derivative))
        .filter(|f| f.group.is_empty())
        .map(|f| format!("{}: {}", f.name, wgsl_type(f.kind)))
        .collect();
    // A per-contact rate: a key and a sum per contact the particle meets.
    for g in contact_groups(fields)
        .iter()
        .filter(|g| used.contains(&g.name))
    {
        let (ty, n) = (wgsl_type(g.kind), g.slots);
        members.push(format!(
            "d_{0}: array<{ty}, {n}>, d_{0}_key: array<Real, {n}>",
            g.name
        ));
    }
    if members.is_empty() {
        "struct AccA { unused: Real }\n".into()
    } else {
        format!("struct AccA {{ {} }}\n", members.join(", "))
    }
}

/// A per-contact field of a system (`#[contact(slots = S)]`): its slots' values, keys and
/// rates are fields `first..first + slots` of the system (the macro declares them so).
struct ContactGroup {
    name: &'static str,
    kind: FieldKind,
    slots: usize,
    values: usize,
    keys: usize,
    rates: usize,
}

fn contact_groups(fields: &[FieldInfo]) -> Vec<ContactGroup> {
    let mut out: Vec<ContactGroup> = Vec::new();
    for (i, f) in fields.iter().enumerate() {
        if f.group.is_empty() || f.role != Role::State || out.iter().any(|g| g.name == f.group) {
            continue;
        }
        let first = |group: &str, role: Role| {
            fields
                .iter()
                .position(|x| x.group == group && x.role == role)
                .expect("the system macro declares a per-contact field's keys and rates")
        };
        let rates = format!("d_{}", f.group);
        out.push(ContactGroup {
            name: f.group,
            kind: f.kind,
            slots: fields
                .iter()
                .filter(|x| x.group == f.group && x.role == Role::State)
                .count(),
            values: i,
            keys: first(f.group, Role::Aux),
            rates: first(&rates, Role::Derivative),
        });
    }
    out
}

/// A slot's accessors `A_<name>_at(i, s)` and `A_set_<name>_at(i, s, v)`, slot `s` being
/// field `first + s`.
fn slot_accessor(name: &str, first: usize, kind: FieldKind, dim: usize) -> String {
    let c = kind.components(dim);
    let ty = wgsl_type(kind);
    let base = format!("A_meta[{}u + s] + {c}u * i", first + 1);
    let parts: Vec<String> = (0..c).map(|k| format!("A_data[o + {k}u]")).collect();
    let body = component_stores("A", kind, dim);
    format!(
        "fn A_{name}_at(i: u32, s: u32) -> {ty} {{ let o = {base}; return {ty}({}); }}\n\
         fn A_set_{name}_at(i: u32, s: u32, v: {ty}) {{ let o = {base};{body} }}\n",
        parts.join(", ")
    )
}

/// The WGSL of a system's per-contact fields in a pair module: the read `A_contact_xi(i,
/// key)`, the accumulation `contact_add_d_xi(acc, key, v)` (into the contact's entry or
/// the first free one) and the store `contact_store_d_xi(i, acc)`, which keeps each
/// contact in its slot, releases the slots no pair named and gives each new contact the
/// first free slot, from zero: the CPU's rules (`#[sph::system]`).
fn contact_functions(fields: &[FieldInfo], dim: usize, used: &[&str]) -> String {
    let mut s = String::new();
    for g in contact_groups(fields)
        .iter()
        .filter(|g| used.contains(&g.name))
    {
        let (x, n, ty) = (g.name, g.slots, wgsl_type(g.kind));
        s.push_str(&slot_accessor(x, g.values, g.kind, dim));
        s.push_str(&slot_accessor(
            &format!("{x}_key"),
            g.keys,
            FieldKind::Scalar,
            dim,
        ));
        s.push_str(&slot_accessor(&format!("d_{x}"), g.rates, g.kind, dim));
        let _ = write!(
            s,
            "fn A_contact_{x}(i: u32, key: Real) -> {ty} {{\n\
             \x20   for (var s = 0u; s < {n}u; s++) {{ if (A_{x}_key_at(i, s) == key) {{ return A_{x}_at(i, s); }} }}\n\
             \x20   return {ty}();\n}}\n\
             fn contact_add_d_{x}(acc: ptr<function, AccA>, key: Real, v: {ty}) {{\n\
             \x20   for (var e = 0u; e < {n}u; e++) {{\n\
             \x20       if ((*acc).d_{x}_key[e] == key) {{ (*acc).d_{x}[e] += v; return; }}\n\
             \x20       if ((*acc).d_{x}_key[e] == 0.0) {{ (*acc).d_{x}_key[e] = key; (*acc).d_{x}[e] = v; return; }}\n\
             \x20   }}\n}}\n\
             fn contact_store_d_{x}(i: u32, acc: AccA) {{\n\
             \x20   var seen: array<bool, {n}>;\n    var fresh: array<u32, {n}>;\n    var nf = 0u;\n\
             \x20   for (var e = 0u; e < {n}u; e++) {{\n\
             \x20       let key = acc.d_{x}_key[e];\n        if (key == 0.0) {{ break; }}\n\
             \x20       var found = false;\n\
             \x20       for (var s = 0u; s < {n}u; s++) {{\n\
             \x20           if (A_{x}_key_at(i, s) == key) {{ seen[s] = true; A_set_d_{x}_at(i, s, A_d_{x}_at(i, s) + acc.d_{x}[e]); found = true; break; }}\n\
             \x20       }}\n\
             \x20       if (!found) {{ fresh[nf] = e; nf++; }}\n\
             \x20   }}\n\
             \x20   for (var s = 0u; s < {n}u; s++) {{ if (!seen[s]) {{ A_set_{x}_key_at(i, s, 0.0); }} }}\n\
             \x20   var t = 0u;\n\
             \x20   for (var f = 0u; f < nf; f++) {{\n\
             \x20       while (seen[t]) {{ t++; }}\n\
             \x20       let e = fresh[f];\n        seen[t] = true;\n\
             \x20       A_set_{x}_key_at(i, t, acc.d_{x}_key[e]);\n        A_set_{x}_at(i, t, {ty}());\n\
             \x20       A_set_d_{x}_at(i, t, A_d_{x}_at(i, t) + acc.d_{x}[e]);\n\
             \x20   }}\n}}\n"
        );
    }
    s
}

fn reference_name(fields: &[FieldInfo]) -> &'static str {
    fields
        .iter()
        .find(|f| f.role == Role::Reference)
        .map(|f| f.name)
        .expect("an initial-configuration pass has reference positions")
}

fn position_name(fields: &[FieldInfo]) -> &'static str {
    fields
        .iter()
        .find(|f| f.role == Role::Position)
        .map(|f| f.name)
        .unwrap_or("x")
}

/// The cell of a position and the bucket of a cell in the hashed uniform grid the GPU
/// neighbour search sorts particles into (cells of the kernel's support radius; a hash
/// keeps the table a fixed size wherever particles go). Along periodic axes the box holds
/// a whole number of cells and cell indices wrap (see `Periodic::wgsl`).
pub fn grid_functions(dim: usize, periodic: Option<&Periodic>) -> String {
    // The bucket of a cell is its Morton code modulo the table: neighbouring cells get
    // nearby buckets, so a system sorted by bucket (`gpu::cell_order`) has its neighbour
    // cells close in memory too. Cells a table's period apart share a bucket, which only
    // adds candidates (a pair loop takes each from its own cell).
    let mut s: String = if dim == 2 {
        "fn morton_spread(v: u32) -> u32 {\n    var x = v & 0x0000ffffu;\n    x = (x | (x << 8u)) & 0x00ff00ffu;\n    x = (x | (x << 4u)) & 0x0f0f0f0fu;\n    x = (x | (x << 2u)) & 0x33333333u;\n    return (x | (x << 1u)) & 0x55555555u;\n}\n\
         fn grid_hash(c: vec2<i32>, mask: u32) -> u32 {\n    return (morton_spread(bitcast<u32>(c.x)) | (morton_spread(bitcast<u32>(c.y)) << 1u)) & mask;\n}\n\
         fn grid_offset(c: u32) -> vec2<i32> { return vec2<i32>(i32(c % 3u) - 1, i32(c / 3u) - 1); }\n\
         const GRID_NEIGHBOR_CELLS: u32 = 9u;\n"
            .into()
    } else {
        "fn morton_spread(v: u32) -> u32 {\n    var x = v & 0x000003ffu;\n    x = (x | (x << 16u)) & 0x030000ffu;\n    x = (x | (x << 8u)) & 0x0300f00fu;\n    x = (x | (x << 4u)) & 0x030c30c3u;\n    return (x | (x << 2u)) & 0x09249249u;\n}\n\
         fn grid_hash(c: vec3<i32>, mask: u32) -> u32 {\n    return (morton_spread(bitcast<u32>(c.x)) | (morton_spread(bitcast<u32>(c.y)) << 1u) | (morton_spread(bitcast<u32>(c.z)) << 2u)) & mask;\n}\n\
         fn grid_offset(c: u32) -> vec3<i32> { return vec3<i32>(i32(c % 3u) - 1, i32((c / 3u) % 3u) - 1, i32(c / 9u) - 1); }\n\
         const GRID_NEIGHBOR_CELLS: u32 = 27u;\n"
            .into()
    };
    match periodic.filter(|p| !p.is_empty()) {
        Some(p) => s.insert_str(0, &p.wgsl(dim)),
        None => {
            let ivec = if dim == 2 { "vec2<i32>" } else { "vec3<i32>" };
            s.insert_str(
                0,
                &format!("fn grid_cell(x: VecN, inv_cell: f32) -> {ivec} {{ return {ivec}(floor(x * inv_cell)); }}\n"),
            );
        }
    }
    s
}

/// The particle index of an invocation: dispatches are two-dimensional when a system has
/// more than 65535 workgroups of particles.
pub const PARTICLE_INDEX: &str = "gid.x + gid.y * nwg.x * 64u";
const ENTRY_ARGS: &str =
    "@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>";

/// The compute module of one fused pair pass: each particle of `a` gathers `terms` over
/// the particles of `b` in the 3^D cells around its own, read from `b`'s sorted grid.
#[allow(clippy::too_many_arguments)]
pub fn pair_module<K: Kernel>(
    dim: usize,
    a: &[FieldInfo],
    b: &[FieldInfo],
    same_system: bool,
    initial: bool,
    at: Option<&str>,
    names: &[&str],
    terms: &[&str],
    functions: &[&str],
    writes: &[&str],
    periodic: Option<&Periodic>,
) -> String {
    let periodic = periodic.filter(|p| !p.is_empty());
    let mut s = prelude(dim);
    s.push_str(
        "struct Kernel { h: Real, radius: Real, norm_w: Real, norm_dw: Real, inv_cell: Real, table_mask: u32, pad0: u32, pad1: u32 }\n\
         @group(0) @binding(0) var<storage, read_write> A_data: array<f32>;\n\
         @group(0) @binding(1) var<storage, read> A_meta: array<u32>;\n\
         @group(0) @binding(4) var<uniform> kernel: Kernel;\n\
         @group(0) @binding(5) var<storage, read> B_cell_start: array<u32>;\n\
         @group(0) @binding(6) var<storage, read> B_sorted: array<u32>;\n",
    );
    if !initial {
        s.push_str(&grid_functions(dim, periodic));
    }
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
    // Only the per-contact fields the terms read or accumulate: a pass without them pays
    // for none.
    let groups = contact_groups(a);
    let used: Vec<&str> = groups
        .iter()
        .map(|g| g.name)
        .filter(|g| {
            terms.iter().any(|t| {
                t.contains(&format!("A_contact_{g}(")) || t.contains(&format!("contact_add_d_{g}("))
            })
        })
        .collect();
    s.push_str(&acc_struct(a, &used));
    s.push_str(&contact_functions(a, dim, &used));
    let mut kf = Vec::new();
    K::wgsl(&mut kf);
    push_once(&mut s, kf.iter().chain(functions));
    for t in terms {
        s.push_str(t);
    }
    let calls = |pad: &str| -> String {
        names
            .iter()
            .map(|n| format!("{pad}pair_{n}(i, j, k, &acc);\n"))
            .collect()
    };
    let mut written: Vec<&str> = writes.to_vec();
    written.sort();
    written.dedup();
    // A per-contact rate is written by its own store; any other sum is added.
    let stores: String = written
        .iter()
        .map(|w| match a.iter().any(|f| f.group == *w) {
            true => format!("    contact_store_{w}(i, acc);\n"),
            false => format!("    A_set_{w}(i, A_{w}(i) + acc.{w});\n"),
        })
        .collect();
    if initial {
        // The initial configuration: reference positions, neighbours from a fixed list
        // (bindings 5 and 6 hold its offsets and indices instead of the grid).
        let (xa, xb) = (reference_name(a), reference_name(b));
        let _ = write!(
            s,
            "@compute @workgroup_size(64)\nfn main({ENTRY_ARGS}) {{\n\
             \x20   let i = {PARTICLE_INDEX};\n    if (i >= A_meta[0]) {{ return; }}\n    var acc = AccA();\n    let xi = A_{xa}(i);\n\
             \x20   let end = B_cell_start[i + 1u];\n\
             \x20   for (var q = B_cell_start[i]; q < end; q++) {{\n\
             \x20       let j = B_sorted[q];\n        let r_ab = xi - B_{xb}(j);\n        let r2 = dot(r_ab, r_ab);\n{}\
             {}    }}\n{stores}}}\n",
            pair_geometry::<K>("        "),
            calls("        "),
        );
        return s;
    }
    // The particle's point: its position, or the field `k: &PairAt<field>` names.
    let (xa, xb) = (at.unwrap_or(position_name(a)), position_name(b));
    // Across periodic faces: neighbour cells wrap, distances take the nearest image.
    let (cell, r_ab) = if periodic.is_some() {
        ("grid_wrap(ci + grid_offset(c))", "nearest_image(xi - xj)")
    } else {
        ("ci + grid_offset(c)", "xi - xj")
    };
    let _ = write!(
        s,
        "@compute @workgroup_size(64)\nfn main({ENTRY_ARGS}) {{\n\
         \x20   let i = {PARTICLE_INDEX};\n    if (i >= A_meta[0]) {{ return; }}\n    var acc = AccA();\n    let xi = A_{xa}(i);\n\
         \x20   let ci = grid_cell(xi, kernel.inv_cell);\n\
         \x20   for (var c = 0u; c < GRID_NEIGHBOR_CELLS; c++) {{\n\
         \x20       let cell = {cell};\n\
         \x20       let bucket = grid_hash(cell, kernel.table_mask);\n\
         \x20       let end = B_cell_start[bucket + 1u];\n\
         \x20       for (var q = B_cell_start[bucket]; q < end; q++) {{\n\
         \x20           let j = B_sorted[q];\n            let xj = B_{xb}(j);\n\
         \x20           // A bucket may hold other cells too (hash collisions): take each\n\
         \x20           // particle from its own cell only, so none is visited twice.\n\
         \x20           if (any(grid_cell(xj, kernel.inv_cell) != cell)) {{ continue; }}\n\
         \x20           let r_ab = {r_ab};\n            let r2 = dot(r_ab, r_ab);\n\
         \x20           if (r2 >= kernel.radius * kernel.radius) {{ continue; }}\n{}\
         {}        }}\n    }}\n{stores}}}\n",
        pair_geometry::<K>("            "),
        calls("            "),
    );
    s
}

/// The WGSL that fills `k` from `r_ab` and `r2`, at indentation `pad`.
fn pair_geometry<K: Kernel>(pad: &str) -> String {
    format!(
        "{pad}var k: Pair;\n{pad}k.r_ab = r_ab;\n{pad}k.r = sqrt(r2);\n{pad}k.h = kernel.h;\n\
         {pad}k.w = kernel.norm_w * {}(k.r / kernel.h);\n{pad}k.dw = kernel.norm_dw * {}(k.r / kernel.h);\n\
         {pad}k.grad_w = select(VecN(), r_ab * (k.dw / k.r), k.r > 1e-9 * kernel.h);\n",
        K::SHAPE_FN,
        K::DERIVATIVE_FN
    )
}

/// Appends each WGSL function not in `s` yet (a function two terms call, once).
fn push_once<'a>(s: &mut String, sources: impl Iterator<Item = &'a &'a str>) {
    for f in sources {
        if !s.contains(*f) {
            s.push_str(f);
        }
    }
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
    push_once(&mut s, functions.iter().chain(terms));
    let calls: String = names
        .iter()
        .map(|n| format!("    update_{n}(i);\n"))
        .collect();
    let _ = write!(
        s,
        "@compute @workgroup_size(64)\nfn main({ENTRY_ARGS}) {{\n\
         \x20   let i = {PARTICLE_INDEX};\n    if (i >= A_meta[0]) {{ return; }}\n{calls}}}\n"
    );
    s
}

/// The bits of the largest finite f32: the least bound of no particle (a bound that
/// overflows to infinity reads as none).
pub const NO_BOUND_BITS: u32 = 0x7f7f_ffff;

/// The compute module of one step limit: each workgroup reduces its particles' bounds to
/// the least, and the least of those goes into `least` (non-negative floats order as
/// their bits; a bound that is not a positive number counts as 0, a failed step). NaN is
/// told by its bits (`dsl_is_nan`: Mesa's lavapipe let a NaN through `b > 0`).
pub fn step_limit_module(
    dim: usize,
    a: &[FieldInfo],
    name: &str,
    term: &str,
    functions: &[&str],
) -> String {
    let mut s = prelude(dim);
    s.push_str(STEP_CONTROL);
    s.push_str(
        "struct Step { h: Real, cfl: Real }\n\
         struct Smoothing { h: Real, pad0: Real, pad1: Real, pad2: Real }\n\
         @group(0) @binding(0) var<storage, read> A_data: array<f32>;\n\
         @group(0) @binding(1) var<storage, read> A_meta: array<u32>;\n\
         @group(0) @binding(2) var<storage, read> control: StepControl;\n\
         @group(0) @binding(3) var<storage, read_write> least: array<atomic<u32>>;\n\
         @group(0) @binding(4) var<uniform> smoothing: Smoothing;\n\
         var<workgroup> red: array<f32, 64>;\n",
    );
    s.push_str(&accessors("A", "A", a, dim, false));
    push_once(&mut s, functions.iter().chain([&term]));
    let _ = write!(
        s,
        "@compute @workgroup_size(64)\n\
         fn main({ENTRY_ARGS}, @builtin(local_invocation_index) l: u32) {{\n\
         \x20   let i = {PARTICLE_INDEX};\n\
         \x20   var s = bitcast<f32>({NO_BOUND_BITS}u);\n\
         \x20   if (i < A_meta[0]) {{\n\
         \x20       let b = step_limit_{name}(i, Step(smoothing.h, control.cfl));\n\
         \x20       s = select(b, 0.0, dsl_is_nan(b) || b <= 0.0);\n\
         \x20   }}\n\
         \x20   red[l] = s;\n\
         \x20   workgroupBarrier();\n\
         \x20   for (var off = 32u; off > 0u; off = off >> 1u) {{\n\
         \x20       if (l < off) {{ red[l] = min(red[l], red[l + off]); }}\n\
         \x20       workgroupBarrier();\n\
         \x20   }}\n\
         \x20   if (l == 0u) {{ atomicMin(&least[0], bitcast<u32>(red[0])); }}\n\
         }}\n"
    );
    s
}

/// The fields a time integrator advances, each with the field its rate is read from and
/// its low-storage register: the position (rate: the velocity) first, then the velocity
/// and state fields whose derivative some term writes.
pub fn integrated_fields(fields: &[FieldInfo], allocated: &[bool]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let vel = fields.iter().position(|f| f.role == Role::Velocity);
    let pos = fields.iter().position(|f| f.role == Role::Position);
    // The advection velocity moves the particles where a term computes it.
    let adv = fields
        .iter()
        .position(|f| f.role == Role::Advection)
        .filter(|&a| allocated[a]);
    if let (Some(p), Some(v)) = (pos, adv.or(vel)) {
        out.push((p, v));
    }
    for (i, f) in fields.iter().enumerate() {
        if matches!(f.role, Role::Velocity | Role::State) {
            if let Some(j) = crate::system::derivative_index(fields, i) {
                if allocated[j] {
                    out.push((i, j));
                }
            }
        }
    }
    out
}

/// The time integrator's stages for one system, as the CPU runs them
/// (`ParticleSystem::kick`, `drift`, `lsrk_stage`): entry points `kick_full`, `kick_half`,
/// `drift` and `lsrk_0` ... with the low-storage coefficients `lsrk` baked in. The step
/// size is read from the device's step control, so a batch of steps needs no upload.
pub fn integrate_module(
    dim: usize,
    fields: &[FieldInfo],
    allocated: &[bool],
    lsrk: &[(f64, f64)],
    periodic: Option<&Periodic>,
) -> String {
    let periodic = periodic.filter(|p| !p.is_empty());
    let mut s = prelude(dim);
    if let Some(p) = periodic {
        s.push_str(&p.wgsl(dim));
    }
    s.push_str(STEP_CONTROL);
    s.push_str(
        "@group(0) @binding(0) var<storage, read_write> A_data: array<f32>;\n\
         @group(0) @binding(1) var<storage, read> A_meta: array<u32>;\n\
         @group(0) @binding(2) var<storage, read> control: StepControl;\n",
    );
    let integrated = integrated_fields(fields, allocated);
    // The rates the right-hand side computes: every one but the velocity (which is
    // integrated itself).
    let computed: Vec<(usize, usize)> = integrated
        .iter()
        .copied()
        .filter(|&(_, rate)| !integrated.iter().any(|&(g, _)| g == rate))
        .collect();
    for &(f, _) in &integrated {
        s.push_str(&accessor(
            "A",
            "A",
            fields[f].name,
            f + 1,
            fields[f].kind,
            false,
            dim,
            true,
        ));
    }
    for (r, &(f, rate)) in integrated.iter().enumerate() {
        if computed.contains(&(f, rate)) {
            let info = &fields[rate];
            s.push_str(&accessor(
                "A",
                "A",
                info.name,
                rate + 1,
                info.kind,
                false,
                dim,
                true,
            ));
        }
        let reg = format!("k_{}", fields[f].name);
        s.push_str(&accessor(
            "A",
            "A",
            &reg,
            fields.len() + 1 + r,
            fields[f].kind,
            false,
            dim,
            true,
        ));
    }
    let entry = |name: &str| {
        format!(
            "@compute @workgroup_size(64)\nfn {name}({ENTRY_ARGS}) {{\n    let i = {PARTICLE_INDEX};\n    if (i >= A_meta[0]) {{ return; }}\n    let dt = control.dt;\n"
        )
    };
    // A step not taken (dt = 0: after the landing, or a step size that failed) moves
    // nothing: x + 0 * rate is x, but not where a rate is NaN.
    let head = |name: &str| format!("{}    if (dt == 0.0) {{ return; }}\n", entry(name));
    // Kick: every integrated field but the position; drift: the position.
    let pos = fields.iter().position(|f| f.role == Role::Position);
    for (name, factor) in [("kick_full", "1.0"), ("kick_half", "0.5")] {
        s.push_str(&head(name));
        for &(f, rate) in &integrated {
            if Some(f) != pos {
                let (n, d) = (fields[f].name, fields[rate].name);
                let _ = writeln!(
                    s,
                    "    A_set_{n}(i, A_{n}(i) + A_{d}(i) * ({factor} * dt));"
                );
            }
        }
        s.push_str("}\n");
    }
    // A position that moved is wrapped back into a periodic box.
    let moved = |f: usize, value: String| {
        if Some(f) == pos && periodic.is_some() {
            format!("wrap_position({value})")
        } else {
            value
        }
    };
    s.push_str(&head("drift"));
    for &(f, rate) in &integrated {
        if Some(f) == pos {
            let (n, v) = (fields[f].name, fields[rate].name);
            let value = moved(f, format!("A_{n}(i) + A_{v}(i) * dt"));
            let _ = writeln!(s, "    A_set_{n}(i, {value});");
        }
    }
    s.push_str("}\n");
    // Verlet reuses the rates of a step's end in the next step. A batch's idle steps
    // (dt = 0, after the landing) evaluate once more; the rates the evaluation writes
    // are kept in the registers around it, so the next step sees the rates it would
    // have seen without the idle steps.
    for (name, keep) in [("keep_rates", true), ("restore_rates", false)] {
        s.push_str(&entry(name));
        s.push_str("    if (dt != 0.0) { return; }\n");
        for &(f, rate) in &computed {
            let (register, rate) = (format!("k_{}", fields[f].name), fields[rate].name);
            let (to, from) = if keep {
                (register.as_str(), rate)
            } else {
                (rate, register.as_str())
            };
            let _ = writeln!(s, "    A_set_{to}(i, A_{from}(i));");
        }
        s.push_str("}\n");
    }
    for (stage, (a, b)) in lsrk.iter().enumerate() {
        s.push_str(&head(&format!("lsrk_{stage}")));
        // All rates are read before any field moves: the position's rate is the velocity.
        for &(f, rate) in &integrated {
            let (n, d) = (fields[f].name, fields[rate].name);
            let _ = writeln!(s, "    let k_{n} = A_k_{n}(i) * {a:e} + A_{d}(i) * dt;");
            let _ = writeln!(s, "    A_set_k_{n}(i, k_{n});");
        }
        for &(f, _) in &integrated {
            let n = fields[f].name;
            let value = moved(f, format!("A_{n}(i) + k_{n} * {b:e}"));
            let _ = writeln!(s, "    A_set_{n}(i, {value});");
        }
        s.push_str("}\n");
    }
    s
}

/// The step control the device keeps between steps (its step-size kernel is in `gpu::machinery`).
pub const STEP_CONTROL: &str = "struct StepControl {\n    dt: f32, remaining: f32, step: u32, landed: u32,\n    cfl: f32, pad2: f32, dt_limit: f32, systems: u32,\n    steps_taken: u32, failed: u32, pad0: u32, pad1: u32,\n}\n";

/// The watchdog for one system: after every step, the first non-finite value of each
/// allocated per-particle field, as `field * n + particle`, so the smallest key is the
/// first field in declaration order and its first particle, as on the CPU.
pub fn check_module(
    dim: usize,
    fields: &[FieldInfo],
    allocated: &[bool],
    system: usize,
    sorted: bool,
) -> String {
    let mut s = String::from(STEP_CONTROL);
    s.push_str(
        "@group(0) @binding(0) var<storage, read> A_data: array<f32>;\n\
         @group(0) @binding(1) var<storage, read> A_meta: array<u32>;\n\
         @group(0) @binding(2) var<storage, read> control: StepControl;\n\
         @group(0) @binding(3) var<storage, read_write> status: array<atomic<u32>>;\n\
         fn finite(x: f32) -> bool { return (bitcast<u32>(x) & 0x7f800000u) != 0x7f800000u; }\n",
    );
    // A system the device keeps in cell order reports the particle by its slot at upload.
    let particle = if sorted {
        s.push_str("@group(0) @binding(4) var<storage, read> upload: array<u32>;\n");
        "upload[i]"
    } else {
        "i"
    };
    let _ = write!(
        s,
        "@compute @workgroup_size(64)\nfn main({ENTRY_ARGS}) {{\n    let i = {PARTICLE_INDEX};\n    let n = A_meta[0];\n    if (i >= n) {{ return; }}\n    var key = 0xffffffffu;\n"
    );
    for (f, info) in fields.iter().enumerate().rev() {
        if !info.per_particle() || !allocated[f] {
            continue;
        }
        let c = info.kind.components(dim);
        let _ = writeln!(
            s,
            "    for (var k = 0u; k < {c}u; k++) {{ if (!finite(A_data[A_meta[{}u] + {c}u * i + k])) {{ key = {f}u * n + {particle}; }} }}",
            f + 1
        );
    }
    let _ = write!(
        s,
        "    if (key != 0xffffffffu) {{\n        let step = control.step - 1u;\n\
         \x20       // Only the first step that went wrong is reported.\n\
         \x20       if (atomicLoad(&status[{0}u]) >= step) {{\n            atomicMin(&status[{0}u], step);\n            atomicMin(&status[{1}u], key);\n        }}\n    }}\n}}\n",
        2 * system,
        2 * system + 1
    );
    s
}
