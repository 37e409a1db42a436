// step limit fluid: fluid_step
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
fn A_v_adv(i: u32) -> VecN { let o = A_meta[3u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_rho(i: u32) -> Real { let o = A_meta[4u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_m(i: u32) -> Real { let o = A_meta[5u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_p(i: u32) -> Real { let o = A_meta[6u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_rho_sum(i: u32) -> Real { let o = A_meta[7u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_grad_rho_raw(i: u32) -> VecN { let o = A_meta[8u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_correction(i: u32) -> MatN { let o = A_meta[9u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_grad_rho(i: u32) -> VecN { let o = A_meta[10u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_a_tv(i: u32) -> VecN { let o = A_meta[11u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_rho0(i: u32) -> Real { let o = A_meta[12u]; return Real(A_data[o + 0u]); }
fn A_c0(i: u32) -> Real { let o = A_meta[13u]; return Real(A_data[o + 0u]); }
fn A_gamma(i: u32) -> Real { let o = A_meta[14u]; return Real(A_data[o + 0u]); }
fn A_p_bg(i: u32) -> Real { let o = A_meta[15u]; return Real(A_data[o + 0u]); }
fn A_alpha(i: u32) -> Real { let o = A_meta[16u]; return Real(A_data[o + 0u]); }
fn A_beta(i: u32) -> Real { let o = A_meta[17u]; return Real(A_data[o + 0u]); }
fn A_delta(i: u32) -> Real { let o = A_meta[18u]; return Real(A_data[o + 0u]); }
fn A_nu(i: u32) -> Real { let o = A_meta[19u]; return Real(A_data[o + 0u]); }
fn A_p_tv(i: u32) -> Real { let o = A_meta[20u]; return Real(A_data[o + 0u]); }
fn A_tv_time(i: u32) -> Real { let o = A_meta[21u]; return Real(A_data[o + 0u]); }
fn A_g(i: u32) -> VecN { let o = A_meta[22u]; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_rho_ref(i: u32) -> Real { let o = A_meta[23u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_p_ref(i: u32) -> Real { let o = A_meta[24u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_v_ref(i: u32) -> VecN { let o = A_meta[25u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_j1(i: u32) -> Real { let o = A_meta[26u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_j2(i: u32) -> Real { let o = A_meta[27u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_j3(i: u32) -> Real { let o = A_meta[28u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_j_w(i: u32) -> Real { let o = A_meta[29u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_rho_w(i: u32) -> Real { let o = A_meta[30u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_p_w(i: u32) -> Real { let o = A_meta[31u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_v_w(i: u32) -> VecN { let o = A_meta[32u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_flow_direction(i: u32) -> VecN { let o = A_meta[33u]; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_inflow(i: u32) -> Real { let o = A_meta[34u]; return Real(A_data[o + 0u]); }
fn A_bidirectional(i: u32) -> Real { let o = A_meta[35u]; return Real(A_data[o + 0u]); }
fn A_free_rho(i: u32) -> Real { let o = A_meta[36u]; return Real(A_data[o + 0u]); }
fn A_free_p(i: u32) -> Real { let o = A_meta[37u]; return Real(A_data[o + 0u]); }
fn A_free_v(i: u32) -> Real { let o = A_meta[38u]; return Real(A_data[o + 0u]); }
fn A_face_point(i: u32) -> VecN { let o = A_meta[39u]; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_face_normal(i: u32) -> VecN { let o = A_meta[40u]; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_mirror_order(i: u32) -> Real { let o = A_meta[41u]; return Real(A_data[o + 0u]); }
fn A_x_mirror(i: u32) -> VecN { let o = A_meta[42u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_mirror_w(i: u32) -> Real { let o = A_meta[43u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_mirror_xw(i: u32) -> VecN { let o = A_meta[44u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_mirror_gw(i: u32) -> VecN { let o = A_meta[45u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_mirror_xgw(i: u32) -> MatN { let o = A_meta[46u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_mirror_rho_w(i: u32) -> Real { let o = A_meta[47u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_mirror_rho_gw(i: u32) -> VecN { let o = A_meta[48u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_mirror_p_w(i: u32) -> Real { let o = A_meta[49u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_mirror_p_gw(i: u32) -> VecN { let o = A_meta[50u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_mirror_v_w(i: u32) -> VecN { let o = A_meta[51u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_mirror_v_gw(i: u32) -> MatN { let o = A_meta[52u] + 4u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u]); }
fn A_colour(i: u32) -> Real { let o = A_meta[53u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_normal(i: u32) -> VecN { let o = A_meta[54u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_unit_normal(i: u32) -> VecN { let o = A_meta[55u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_curvature_sum(i: u32) -> Real { let o = A_meta[56u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_curvature_weight(i: u32) -> Real { let o = A_meta[57u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_mean_curvature_sum(i: u32) -> Real { let o = A_meta[58u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_mean_curvature_weight(i: u32) -> Real { let o = A_meta[59u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_sigma(i: u32) -> Real { let o = A_meta[60u]; return Real(A_data[o + 0u]); }
fn A_normal_threshold(i: u32) -> Real { let o = A_meta[61u]; return Real(A_data[o + 0u]); }
fn A_cohesion(i: u32) -> Real { let o = A_meta[62u]; return Real(A_data[o + 0u]); }
fn A_cohesion_radius(i: u32) -> Real { let o = A_meta[63u]; return Real(A_data[o + 0u]); }
fn A_adhesion(i: u32) -> Real { let o = A_meta[64u]; return Real(A_data[o + 0u]); }
fn A_shift_sum(i: u32) -> VecN { let o = A_meta[65u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_position_divergence(i: u32) -> Real { let o = A_meta[66u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_concentration_gradient(i: u32) -> VecN { let o = A_meta[67u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_wall_neighbours(i: u32) -> Real { let o = A_meta[68u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_surface_neighbours(i: u32) -> Real { let o = A_meta[69u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_shift_velocity(i: u32) -> VecN { let o = A_meta[70u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_shift_coefficient(i: u32) -> Real { let o = A_meta[71u]; return Real(A_data[o + 0u]); }
fn A_shift_limit(i: u32) -> Real { let o = A_meta[72u]; return Real(A_data[o + 0u]); }
fn A_kernel_at_spacing(i: u32) -> Real { let o = A_meta[73u]; return Real(A_data[o + 0u]); }
fn A_surface_divergence(i: u32) -> Real { let o = A_meta[74u]; return Real(A_data[o + 0u]); }
fn A_d_v(i: u32) -> VecN { let o = A_meta[75u] + 2u * i; return VecN(A_data[o + 0u], A_data[o + 1u]); }
fn A_d_rho(i: u32) -> Real { let o = A_meta[76u] + 1u * i; return Real(A_data[o + 0u]); }
fn body_force_step(l_h: Real, l_g: VecN, l_otherwise: Real) -> Real {
    let l_magnitude = length(l_g);
    return select(l_otherwise, (0.25 * sqrt((l_h / l_magnitude))), (l_magnitude > 0.0));
}
fn step_limit_fluid_step(i: u32, k: Step) -> Real {
    let l_acoustic = ((k.cfl * k.h) / ((A_c0(i) + length(A_v(i)))));
    let l_body = body_force_step(k.h, A_g(i), l_acoustic);
    let l_nu = dsl_max(A_nu(i), (((A_alpha(i) * k.h) * A_c0(i)) / 8.0));
    let l_viscous = select(l_acoustic, (((0.125 * k.h) * k.h) / l_nu), (l_nu > 0.0));
    return dsl_min(l_acoustic, dsl_min(l_body, l_viscous));
}
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>, @builtin(local_invocation_index) l: u32) {
    let i = gid.x + gid.y * nwg.x * 64u;
    var s = bitcast<f32>(2139095039u);
    if (i < A_meta[0]) {
        let b = step_limit_fluid_step(i, Step(smoothing.h, control.cfl));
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
