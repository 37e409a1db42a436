// update wall: adami_pressure_extrapolation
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
@group(0) @binding(0) var<storage, read_write> A_data: array<f32>;
@group(0) @binding(1) var<storage, read> A_meta: array<u32>;
fn A_x(i: u32) -> VecN { let o = A_meta[1u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_set_x(i: u32, v: VecN) { let o = A_meta[1u] + 2u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; }
fn A_m(i: u32) -> Real { let o = A_meta[2u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_m(i: u32, v: Real) { let o = A_meta[2u] + 1u * i; A_data[o + 0u] = v; }
fn A_rho(i: u32) -> Real { let o = A_meta[3u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_rho(i: u32, v: Real) { let o = A_meta[3u] + 1u * i; A_data[o + 0u] = v; }
fn A_p(i: u32) -> Real { let o = A_meta[4u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_p(i: u32, v: Real) { let o = A_meta[4u] + 1u * i; A_data[o + 0u] = v; }
fn A_sum_w(i: u32) -> Real { let o = A_meta[5u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_sum_w(i: u32, v: Real) { let o = A_meta[5u] + 1u * i; A_data[o + 0u] = v; }
fn A_sum_pw(i: u32) -> Real { let o = A_meta[6u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_sum_pw(i: u32, v: Real) { let o = A_meta[6u] + 1u * i; A_data[o + 0u] = v; }
fn A_sum_rho_r_w(i: u32) -> VecN { let o = A_meta[7u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_set_sum_rho_r_w(i: u32, v: VecN) { let o = A_meta[7u] + 2u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; }
fn A_rho0(i: u32) -> Real { let o = A_meta[8u]; return Real(A_data[o + 0u]); }
fn A_c0(i: u32) -> Real { let o = A_meta[9u]; return Real(A_data[o + 0u]); }
fn A_gamma(i: u32) -> Real { let o = A_meta[10u]; return Real(A_data[o + 0u]); }
fn A_p_bg(i: u32) -> Real { let o = A_meta[11u]; return Real(A_data[o + 0u]); }
fn A_v(i: u32) -> VecN { let o = A_meta[12u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_set_v(i: u32, v: VecN) { let o = A_meta[12u] + 2u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; }
fn A_v_wall(i: u32) -> VecN { let o = A_meta[13u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_set_v_wall(i: u32, v: VecN) { let o = A_meta[13u] + 2u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; }
fn A_sum_vw(i: u32) -> VecN { let o = A_meta[14u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_set_sum_vw(i: u32, v: VecN) { let o = A_meta[14u] + 2u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; }
fn A_g(i: u32) -> VecN { let o = A_meta[15u]; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn inverse_tait_density(l_p: Real, l_p_bg: Real, l_rho0: Real, l_c0: Real, l_gamma: Real) -> Real {
    let l_ratio = dsl_max((1.0 + ((((l_p - l_p_bg)) * l_gamma) / (((l_rho0 * l_c0) * l_c0)))), 0.001);
    return (l_rho0 * dsl_powf(l_ratio, (1.0 / l_gamma)));
}
fn update_adami_pressure_extrapolation(i: u32) {
    if ((A_sum_w(i) > 0.0)) {
        A_set_p(i, (((A_sum_pw(i) + dot(A_g(i), A_sum_rho_r_w(i)))) / A_sum_w(i)));
    } else {
        A_set_p(i, A_p_bg(i));
    }
    A_set_rho(i, inverse_tait_density(A_p(i), A_p_bg(i), A_rho0(i), A_c0(i), A_gamma(i)));
}
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = gid.x + gid.y * nwg.x * 64u;
    if (i >= A_meta[0]) { return; }
    update_adami_pressure_extrapolation(i);
}
