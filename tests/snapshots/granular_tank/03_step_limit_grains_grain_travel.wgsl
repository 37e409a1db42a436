// step limit grains: grain_travel
alias Real = f32;
alias VecN = vec2<f32>;
alias MatN = mat2x2<f32>;
fn dsl_is_nan(x: Real) -> bool { return (bitcast<u32>(x) & 0x7fffffffu) > 0x7f800000u; }
fn norm2(v: VecN) -> Real { return dot(v, v); }
fn dsl_min(a: Real, b: Real) -> Real { return select(a, b, b < a); }
fn dsl_max(a: Real, b: Real) -> Real { return select(a, b, b > a); }
fn dsl_clamp(x: Real, lo: Real, hi: Real) -> Real { return dsl_min(dsl_max(x, lo), hi); }
fn dsl_powf(x: Real, y: Real) -> Real {
    if (y == 0.0 || x == 1.0) { return 1.0; }
    if (dsl_is_nan(x) || dsl_is_nan(y)) { return x + y; }
    let zero = x - x;
    let odd = abs(y) < 16777216.0 && y == floor(y) && fract(0.5 * y) != 0.0;
    if (x == 0.0) {
        var r = 0.0;
        if (y < 0.0) { r = 1.0 / abs(zero); }
        if (odd && (bitcast<u32>(x) & 0x80000000u) != 0u) { r = -r; }
        return r;
    }
    let r = pow(abs(x), y);
    if (x < 0.0) {
        if (y != floor(y)) { return zero / zero; }
        if (odd) { return -r; }
    }
    return r;
}
fn powi(x: Real, n: i32) -> Real {
    var r = 1.0;
    for (var e = 0; e < abs(n); e++) { r = r * x; }
    if (n < 0) { return 1.0 / r; }
    return r;
}
fn outer(a: VecN, b: VecN) -> MatN { return MatN(a * b.x, a * b.y); }
fn inverse_or_identity(m: MatN) -> MatN {
    let d = dsl_det(m);
    if (!(abs(d) > 1e-12)) { return identity(); }
    return MatN(m[1][1], -m[0][1], -m[1][0], m[0][0]) * (1.0 / d);
}
fn trace(m: MatN) -> Real { return m[0][0] + m[1][1]; }
fn dsl_det(m: MatN) -> Real { return m[0][0] * m[1][1] - m[1][0] * m[0][1]; }
fn identity() -> MatN { return MatN(1.0, 0.0, 0.0, 1.0); }
fn zero_vector() -> VecN { return VecN(); }
fn zero_matrix() -> MatN { return MatN(); }
struct Pair { r_ab: VecN, r: Real, w: Real, dw: Real, grad_w: VecN, h: Real }
struct StepControl {
    dt: f32, remaining: f32, step: u32, landed: u32,
    cfl: f32, pad2: f32, dt_limit: f32, systems: u32,
    steps_taken: u32, failed: u32, pad0: u32, pad1: u32,
}
struct Step { h: Real, cfl: Real }
struct Smoothing { h: Real, pad0: Real, pad1: Real, pad2: Real }
@group(0) @binding(0) var<storage, read> A_data: array<f32>;
@group(0) @binding(1) var<storage, read> A_meta: array<u32>;
@group(0) @binding(2) var<storage, read> control: StepControl;
@group(0) @binding(3) var<storage, read_write> least: array<atomic<u32>>;
@group(0) @binding(4) var<uniform> smoothing: Smoothing;
var<workgroup> red: array<f32, 64>;
fn A_x(i: u32) -> VecN { let o = A_meta[1u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_v(i: u32) -> VecN { let o = A_meta[2u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spin(i: u32) -> MatN { let o = A_meta[3u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_radius(i: u32) -> Real { let o = A_meta[4u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_id(i: u32) -> Real { let o = A_meta[5u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_0(i: u32) -> VecN { let o = A_meta[6u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_1(i: u32) -> VecN { let o = A_meta[7u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_2(i: u32) -> VecN { let o = A_meta[8u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_3(i: u32) -> VecN { let o = A_meta[9u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_4(i: u32) -> VecN { let o = A_meta[10u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_5(i: u32) -> VecN { let o = A_meta[11u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_6(i: u32) -> VecN { let o = A_meta[12u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_7(i: u32) -> VecN { let o = A_meta[13u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_8(i: u32) -> VecN { let o = A_meta[14u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_9(i: u32) -> VecN { let o = A_meta[15u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_10(i: u32) -> VecN { let o = A_meta[16u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_11(i: u32) -> VecN { let o = A_meta[17u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_spring_key_0(i: u32) -> Real { let o = A_meta[18u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_key_1(i: u32) -> Real { let o = A_meta[19u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_key_2(i: u32) -> Real { let o = A_meta[20u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_key_3(i: u32) -> Real { let o = A_meta[21u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_key_4(i: u32) -> Real { let o = A_meta[22u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_key_5(i: u32) -> Real { let o = A_meta[23u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_key_6(i: u32) -> Real { let o = A_meta[24u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_key_7(i: u32) -> Real { let o = A_meta[25u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_key_8(i: u32) -> Real { let o = A_meta[26u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_key_9(i: u32) -> Real { let o = A_meta[27u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_key_10(i: u32) -> Real { let o = A_meta[28u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_spring_key_11(i: u32) -> Real { let o = A_meta[29u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_wall_spring_0(i: u32) -> VecN { let o = A_meta[30u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_wall_spring_1(i: u32) -> VecN { let o = A_meta[31u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_wall_spring_2(i: u32) -> VecN { let o = A_meta[32u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_wall_spring_key_0(i: u32) -> Real { let o = A_meta[33u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_wall_spring_key_1(i: u32) -> Real { let o = A_meta[34u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_wall_spring_key_2(i: u32) -> Real { let o = A_meta[35u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_0(i: u32) -> MatN { let o = A_meta[36u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_1(i: u32) -> MatN { let o = A_meta[37u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_2(i: u32) -> MatN { let o = A_meta[38u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_3(i: u32) -> MatN { let o = A_meta[39u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_4(i: u32) -> MatN { let o = A_meta[40u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_5(i: u32) -> MatN { let o = A_meta[41u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_6(i: u32) -> MatN { let o = A_meta[42u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_7(i: u32) -> MatN { let o = A_meta[43u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_8(i: u32) -> MatN { let o = A_meta[44u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_9(i: u32) -> MatN { let o = A_meta[45u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_10(i: u32) -> MatN { let o = A_meta[46u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_11(i: u32) -> MatN { let o = A_meta[47u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_roll_key_0(i: u32) -> Real { let o = A_meta[48u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_key_1(i: u32) -> Real { let o = A_meta[49u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_key_2(i: u32) -> Real { let o = A_meta[50u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_key_3(i: u32) -> Real { let o = A_meta[51u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_key_4(i: u32) -> Real { let o = A_meta[52u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_key_5(i: u32) -> Real { let o = A_meta[53u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_key_6(i: u32) -> Real { let o = A_meta[54u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_key_7(i: u32) -> Real { let o = A_meta[55u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_key_8(i: u32) -> Real { let o = A_meta[56u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_key_9(i: u32) -> Real { let o = A_meta[57u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_key_10(i: u32) -> Real { let o = A_meta[58u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_roll_key_11(i: u32) -> Real { let o = A_meta[59u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_wall_roll_0(i: u32) -> MatN { let o = A_meta[60u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_wall_roll_1(i: u32) -> MatN { let o = A_meta[61u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_wall_roll_2(i: u32) -> MatN { let o = A_meta[62u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_wall_roll_key_0(i: u32) -> Real { let o = A_meta[63u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_wall_roll_key_1(i: u32) -> Real { let o = A_meta[64u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_wall_roll_key_2(i: u32) -> Real { let o = A_meta[65u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_m(i: u32) -> Real { let o = A_meta[66u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_inertia(i: u32) -> Real { let o = A_meta[67u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_stiffness(i: u32) -> Real { let o = A_meta[68u]; return Real(A_data[o + 0u]); }
fn A_e_star(i: u32) -> Real { let o = A_meta[69u]; return Real(A_data[o + 0u]); }
fn A_zeta(i: u32) -> Real { let o = A_meta[70u]; return Real(A_data[o + 0u]); }
fn A_mu(i: u32) -> Real { let o = A_meta[71u]; return Real(A_data[o + 0u]); }
fn A_mu_r(i: u32) -> Real { let o = A_meta[72u]; return Real(A_data[o + 0u]); }
fn A_eta_t(i: u32) -> Real { let o = A_meta[73u]; return Real(A_data[o + 0u]); }
fn A_stiffness_ratio(i: u32) -> Real { let o = A_meta[74u]; return Real(A_data[o + 0u]); }
fn A_g(i: u32) -> VecN { let o = A_meta[75u]; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_damping(i: u32) -> Real { let o = A_meta[76u]; return Real(A_data[o + 0u]); }
fn A_d_v(i: u32) -> VecN { let o = A_meta[77u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spin(i: u32) -> MatN { let o = A_meta[78u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_spring_0(i: u32) -> VecN { let o = A_meta[79u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spring_1(i: u32) -> VecN { let o = A_meta[80u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spring_2(i: u32) -> VecN { let o = A_meta[81u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spring_3(i: u32) -> VecN { let o = A_meta[82u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spring_4(i: u32) -> VecN { let o = A_meta[83u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spring_5(i: u32) -> VecN { let o = A_meta[84u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spring_6(i: u32) -> VecN { let o = A_meta[85u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spring_7(i: u32) -> VecN { let o = A_meta[86u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spring_8(i: u32) -> VecN { let o = A_meta[87u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spring_9(i: u32) -> VecN { let o = A_meta[88u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spring_10(i: u32) -> VecN { let o = A_meta[89u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_spring_11(i: u32) -> VecN { let o = A_meta[90u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_wall_spring_0(i: u32) -> VecN { let o = A_meta[91u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_wall_spring_1(i: u32) -> VecN { let o = A_meta[92u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_wall_spring_2(i: u32) -> VecN { let o = A_meta[93u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_roll_0(i: u32) -> MatN { let o = A_meta[94u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_roll_1(i: u32) -> MatN { let o = A_meta[95u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_roll_2(i: u32) -> MatN { let o = A_meta[96u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_roll_3(i: u32) -> MatN { let o = A_meta[97u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_roll_4(i: u32) -> MatN { let o = A_meta[98u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_roll_5(i: u32) -> MatN { let o = A_meta[99u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_roll_6(i: u32) -> MatN { let o = A_meta[100u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_roll_7(i: u32) -> MatN { let o = A_meta[101u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_roll_8(i: u32) -> MatN { let o = A_meta[102u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_roll_9(i: u32) -> MatN { let o = A_meta[103u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_roll_10(i: u32) -> MatN { let o = A_meta[104u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_roll_11(i: u32) -> MatN { let o = A_meta[105u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_wall_roll_0(i: u32) -> MatN { let o = A_meta[106u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_wall_roll_1(i: u32) -> MatN { let o = A_meta[107u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_d_wall_roll_2(i: u32) -> MatN { let o = A_meta[108u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn step_limit_grain_travel(i: u32, k: Step) -> Real {
    return ((k.cfl * k.h) / length(A_v(i)));
}
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>, @builtin(local_invocation_index) l: u32) {
    let i = gid.x + gid.y * nwg.x * 64u;
    var s = bitcast<f32>(2139095039u);
    if (i < A_meta[0]) {
        let b = step_limit_grain_travel(i, Step(smoothing.h, control.cfl));
        s = select(b, 0.0, dsl_is_nan(b) || b <= 0.0);
    }
    red[l] = s;
    workgroupBarrier();
    for (var off = 32u; off > 0u; off = off >> 1u) {
        if (l < off) { red[l] = min(red[l], red[l + off]); }
        workgroupBarrier();
    }
    if (l == 0u) { atomicMin(&least[0], bitcast<u32>(red[0])); }
}
