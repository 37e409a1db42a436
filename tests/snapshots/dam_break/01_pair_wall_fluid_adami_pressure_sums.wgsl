// pair wall <- fluid: adami_pressure_sums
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
struct Kernel { h: Real, radius: Real, norm_w: Real, norm_dw: Real, inv_cell: Real, table_mask: u32, pad0: u32, pad1: u32 }
@group(0) @binding(0) var<storage, read_write> A_data: array<f32>;
@group(0) @binding(1) var<storage, read> A_meta: array<u32>;
@group(0) @binding(4) var<uniform> kernel: Kernel;
@group(0) @binding(5) var<storage, read> B_cell_start: array<u32>;
@group(0) @binding(6) var<storage, read> B_sorted: array<u32>;
fn grid_cell(x: VecN, inv_cell: f32) -> vec2<i32> { return vec2<i32>(floor(x * inv_cell)); }
fn morton_spread(v: u32) -> u32 {
    var x = v & 0x0000ffffu;
    x = (x | (x << 8u)) & 0x00ff00ffu;
    x = (x | (x << 4u)) & 0x0f0f0f0fu;
    x = (x | (x << 2u)) & 0x33333333u;
    return (x | (x << 1u)) & 0x55555555u;
}
fn grid_hash(c: vec2<i32>, mask: u32) -> u32 {
    return (morton_spread(bitcast<u32>(c.x)) | (morton_spread(bitcast<u32>(c.y)) << 1u)) & mask;
}
fn grid_offset(c: u32) -> vec2<i32> { return vec2<i32>(i32(c % 3u) - 1, i32(c / 3u) - 1); }
const GRID_NEIGHBOR_CELLS: u32 = 9u;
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
@group(0) @binding(2) var<storage, read> B_data: array<f32>;
@group(0) @binding(3) var<storage, read> B_meta: array<u32>;
fn B_x(i: u32) -> VecN { let o = B_meta[1u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_v(i: u32) -> VecN { let o = B_meta[2u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_v_adv(i: u32) -> VecN { let o = B_meta[3u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_rho(i: u32) -> Real { let o = B_meta[4u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_m(i: u32) -> Real { let o = B_meta[5u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_p(i: u32) -> Real { let o = B_meta[6u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_rho_sum(i: u32) -> Real { let o = B_meta[7u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_grad_rho_raw(i: u32) -> VecN { let o = B_meta[8u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_correction(i: u32) -> MatN { let o = B_meta[9u] + 4u * i; return MatN(B_data[o + 0u], B_data[o + 1u], B_data[o + 2u], B_data[o + 3u]); }
fn B_grad_rho(i: u32) -> VecN { let o = B_meta[10u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_a_tv(i: u32) -> VecN { let o = B_meta[11u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_rho0(i: u32) -> Real { let o = B_meta[12u]; return Real(B_data[o + 0u]); }
fn B_c0(i: u32) -> Real { let o = B_meta[13u]; return Real(B_data[o + 0u]); }
fn B_gamma(i: u32) -> Real { let o = B_meta[14u]; return Real(B_data[o + 0u]); }
fn B_p_bg(i: u32) -> Real { let o = B_meta[15u]; return Real(B_data[o + 0u]); }
fn B_alpha(i: u32) -> Real { let o = B_meta[16u]; return Real(B_data[o + 0u]); }
fn B_beta(i: u32) -> Real { let o = B_meta[17u]; return Real(B_data[o + 0u]); }
fn B_delta(i: u32) -> Real { let o = B_meta[18u]; return Real(B_data[o + 0u]); }
fn B_nu(i: u32) -> Real { let o = B_meta[19u]; return Real(B_data[o + 0u]); }
fn B_p_tv(i: u32) -> Real { let o = B_meta[20u]; return Real(B_data[o + 0u]); }
fn B_tv_time(i: u32) -> Real { let o = B_meta[21u]; return Real(B_data[o + 0u]); }
fn B_g(i: u32) -> VecN { let o = B_meta[22u]; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_rho_ref(i: u32) -> Real { let o = B_meta[23u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_p_ref(i: u32) -> Real { let o = B_meta[24u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_v_ref(i: u32) -> VecN { let o = B_meta[25u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_j1(i: u32) -> Real { let o = B_meta[26u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_j2(i: u32) -> Real { let o = B_meta[27u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_j3(i: u32) -> Real { let o = B_meta[28u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_j_w(i: u32) -> Real { let o = B_meta[29u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_rho_w(i: u32) -> Real { let o = B_meta[30u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_p_w(i: u32) -> Real { let o = B_meta[31u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_v_w(i: u32) -> VecN { let o = B_meta[32u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_flow_direction(i: u32) -> VecN { let o = B_meta[33u]; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_inflow(i: u32) -> Real { let o = B_meta[34u]; return Real(B_data[o + 0u]); }
fn B_bidirectional(i: u32) -> Real { let o = B_meta[35u]; return Real(B_data[o + 0u]); }
fn B_free_rho(i: u32) -> Real { let o = B_meta[36u]; return Real(B_data[o + 0u]); }
fn B_free_p(i: u32) -> Real { let o = B_meta[37u]; return Real(B_data[o + 0u]); }
fn B_free_v(i: u32) -> Real { let o = B_meta[38u]; return Real(B_data[o + 0u]); }
fn B_face_point(i: u32) -> VecN { let o = B_meta[39u]; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_face_normal(i: u32) -> VecN { let o = B_meta[40u]; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_mirror_order(i: u32) -> Real { let o = B_meta[41u]; return Real(B_data[o + 0u]); }
fn B_x_mirror(i: u32) -> VecN { let o = B_meta[42u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_mirror_w(i: u32) -> Real { let o = B_meta[43u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_mirror_xw(i: u32) -> VecN { let o = B_meta[44u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_mirror_gw(i: u32) -> VecN { let o = B_meta[45u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_mirror_xgw(i: u32) -> MatN { let o = B_meta[46u] + 4u * i; return MatN(B_data[o + 0u], B_data[o + 1u], B_data[o + 2u], B_data[o + 3u]); }
fn B_mirror_rho_w(i: u32) -> Real { let o = B_meta[47u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_mirror_rho_gw(i: u32) -> VecN { let o = B_meta[48u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_mirror_p_w(i: u32) -> Real { let o = B_meta[49u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_mirror_p_gw(i: u32) -> VecN { let o = B_meta[50u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_mirror_v_w(i: u32) -> VecN { let o = B_meta[51u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_mirror_v_gw(i: u32) -> MatN { let o = B_meta[52u] + 4u * i; return MatN(B_data[o + 0u], B_data[o + 1u], B_data[o + 2u], B_data[o + 3u]); }
fn B_colour(i: u32) -> Real { let o = B_meta[53u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_normal(i: u32) -> VecN { let o = B_meta[54u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_unit_normal(i: u32) -> VecN { let o = B_meta[55u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_curvature_sum(i: u32) -> Real { let o = B_meta[56u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_curvature_weight(i: u32) -> Real { let o = B_meta[57u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_mean_curvature_sum(i: u32) -> Real { let o = B_meta[58u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_mean_curvature_weight(i: u32) -> Real { let o = B_meta[59u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_sigma(i: u32) -> Real { let o = B_meta[60u]; return Real(B_data[o + 0u]); }
fn B_normal_threshold(i: u32) -> Real { let o = B_meta[61u]; return Real(B_data[o + 0u]); }
fn B_cohesion(i: u32) -> Real { let o = B_meta[62u]; return Real(B_data[o + 0u]); }
fn B_cohesion_radius(i: u32) -> Real { let o = B_meta[63u]; return Real(B_data[o + 0u]); }
fn B_adhesion(i: u32) -> Real { let o = B_meta[64u]; return Real(B_data[o + 0u]); }
fn B_shift_sum(i: u32) -> VecN { let o = B_meta[65u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_position_divergence(i: u32) -> Real { let o = B_meta[66u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_concentration_gradient(i: u32) -> VecN { let o = B_meta[67u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_wall_neighbours(i: u32) -> Real { let o = B_meta[68u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_surface_neighbours(i: u32) -> Real { let o = B_meta[69u] + 1u * i; return Real(B_data[o + 0u]); }
fn B_shift_velocity(i: u32) -> VecN { let o = B_meta[70u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_shift_coefficient(i: u32) -> Real { let o = B_meta[71u]; return Real(B_data[o + 0u]); }
fn B_shift_limit(i: u32) -> Real { let o = B_meta[72u]; return Real(B_data[o + 0u]); }
fn B_kernel_at_spacing(i: u32) -> Real { let o = B_meta[73u]; return Real(B_data[o + 0u]); }
fn B_surface_divergence(i: u32) -> Real { let o = B_meta[74u]; return Real(B_data[o + 0u]); }
fn B_d_v(i: u32) -> VecN { let o = B_meta[75u] + 2u * i; return VecN(B_data[o + 0u], B_data[o + 1u]); }
fn B_d_rho(i: u32) -> Real { let o = B_meta[76u] + 1u * i; return Real(B_data[o + 0u]); }
struct AccA { rho: Real, p: Real, sum_w: Real, sum_pw: Real, sum_rho_r_w: VecN, v: VecN, sum_vw: VecN }
fn wendland_c2_shape(l_q: Real) -> Real {
    return (powi(dsl_max((1.0 - (0.5 * l_q)), 0.0), 4) * (((2.0 * l_q) + 1.0)));
}
fn wendland_c2_derivative(l_q: Real) -> Real {
    return (((-5.0) * l_q) * powi(dsl_max((1.0 - (0.5 * l_q)), 0.0), 3));
}
fn pair_adami_pressure_sums(i: u32, j: u32, k: Pair, acc: ptr<function, AccA>) {
    (*acc).sum_w += k.w;
    (*acc).sum_pw += (B_p(j) * k.w);
    (*acc).sum_rho_r_w += ((B_rho(j) * k.w) * k.r_ab);
}
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = gid.x + gid.y * nwg.x * 64u;
    if (i >= A_meta[0]) { return; }
    var acc = AccA();
    let xi = A_x(i);
    let ci = grid_cell(xi, kernel.inv_cell);
    for (var c = 0u; c < GRID_NEIGHBOR_CELLS; c++) {
        let cell = ci + grid_offset(c);
        let bucket = grid_hash(cell, kernel.table_mask);
        let end = B_cell_start[bucket + 1u];
        for (var q = B_cell_start[bucket]; q < end; q++) {
            let j = B_sorted[q];
            let xj = B_x(j);
            // A bucket may hold other cells too (hash collisions): take each
            // particle from its own cell only, so none is visited twice.
            if (any(grid_cell(xj, kernel.inv_cell) != cell)) { continue; }
            let r_ab = xi - xj;
            let r2 = dot(r_ab, r_ab);
            if (r2 >= kernel.radius * kernel.radius) { continue; }
            var k: Pair;
            k.r_ab = r_ab;
            k.r = sqrt(r2);
            k.h = kernel.h;
            k.w = kernel.norm_w * wendland_c2_shape(k.r / kernel.h);
            k.dw = kernel.norm_dw * wendland_c2_derivative(k.r / kernel.h);
            k.grad_w = select(VecN(), r_ab * (k.dw / k.r), k.r > 1e-9 * kernel.h);
            pair_adami_pressure_sums(i, j, k, &acc);
        }
    }
    A_set_sum_pw(i, A_sum_pw(i) + acc.sum_pw);
    A_set_sum_rho_r_w(i, A_sum_rho_r_w(i) + acc.sum_rho_r_w);
    A_set_sum_w(i, A_sum_w(i) + acc.sum_w);
}
