// pair grains <- walls: wall_contact, wall_friction, wall_rolling_resistance
alias Real = f32;
alias VecN = vec3<f32>;
alias MatN = mat3x3<f32>;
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
fn outer(a: VecN, b: VecN) -> MatN { return MatN(a * b.x, a * b.y, a * b.z); }
fn inverse_or_identity(m: MatN) -> MatN {
    let d = dsl_det(m);
    if (!(abs(d) > 1e-12)) { return identity(); }
    let adj = transpose(MatN(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1])));
    return adj * (1.0 / d);
}
fn trace(m: MatN) -> Real { return m[0][0] + m[1][1] + m[2][2]; }
fn dsl_det(m: MatN) -> Real {
    return m[0][0] * (m[1][1] * m[2][2] - m[2][1] * m[1][2])
        - m[1][0] * (m[0][1] * m[2][2] - m[2][1] * m[0][2])
        + m[2][0] * (m[0][1] * m[1][2] - m[1][1] * m[0][2]);
}
fn identity() -> MatN { return MatN(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0); }
fn zero_vector() -> VecN { return VecN(); }
fn zero_matrix() -> MatN { return MatN(); }
struct Pair { r_ab: VecN, r: Real, w: Real, dw: Real, grad_w: VecN, h: Real }
struct Kernel { h: Real, radius: Real, norm_w: Real, norm_dw: Real, inv_cell: Real, table_mask: u32, pad0: u32, pad1: u32 }
@group(0) @binding(0) var<storage, read_write> A_data: array<f32>;
@group(0) @binding(1) var<storage, read> A_meta: array<u32>;
@group(0) @binding(4) var<uniform> kernel: Kernel;
@group(0) @binding(5) var<storage, read> B_cell_start: array<u32>;
@group(0) @binding(6) var<storage, read> B_sorted: array<u32>;
fn grid_cell(x: VecN, inv_cell: f32) -> vec3<i32> { return vec3<i32>(floor(x * inv_cell)); }
fn morton_spread(v: u32) -> u32 {
    var x = v & 0x000003ffu;
    x = (x | (x << 16u)) & 0x030000ffu;
    x = (x | (x << 8u)) & 0x0300f00fu;
    x = (x | (x << 4u)) & 0x030c30c3u;
    return (x | (x << 2u)) & 0x09249249u;
}
fn grid_hash(c: vec3<i32>, mask: u32) -> u32 {
    return (morton_spread(bitcast<u32>(c.x)) | (morton_spread(bitcast<u32>(c.y)) << 1u) | (morton_spread(bitcast<u32>(c.z)) << 2u)) & mask;
}
fn grid_offset(c: u32) -> vec3<i32> { return vec3<i32>(i32(c % 3u) - 1, i32((c / 3u) % 3u) - 1, i32(c / 9u) - 1); }
const GRID_NEIGHBOR_CELLS: u32 = 27u;
fn A_x(i: u32) -> VecN { let o = A_meta[1u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_x(i: u32, v: VecN) { let o = A_meta[1u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_v(i: u32) -> VecN { let o = A_meta[2u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_v(i: u32, v: VecN) { let o = A_meta[2u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spin(i: u32) -> MatN { let o = A_meta[3u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_spin(i: u32, v: MatN) { let o = A_meta[3u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_radius(i: u32) -> Real { let o = A_meta[4u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_radius(i: u32, v: Real) { let o = A_meta[4u] + 1u * i; A_data[o + 0u] = v; }
fn A_id(i: u32) -> Real { let o = A_meta[5u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_id(i: u32, v: Real) { let o = A_meta[5u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_0(i: u32) -> VecN { let o = A_meta[6u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_0(i: u32, v: VecN) { let o = A_meta[6u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_1(i: u32) -> VecN { let o = A_meta[7u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_1(i: u32, v: VecN) { let o = A_meta[7u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_2(i: u32) -> VecN { let o = A_meta[8u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_2(i: u32, v: VecN) { let o = A_meta[8u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_3(i: u32) -> VecN { let o = A_meta[9u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_3(i: u32, v: VecN) { let o = A_meta[9u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_4(i: u32) -> VecN { let o = A_meta[10u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_4(i: u32, v: VecN) { let o = A_meta[10u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_5(i: u32) -> VecN { let o = A_meta[11u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_5(i: u32, v: VecN) { let o = A_meta[11u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_6(i: u32) -> VecN { let o = A_meta[12u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_6(i: u32, v: VecN) { let o = A_meta[12u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_7(i: u32) -> VecN { let o = A_meta[13u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_7(i: u32, v: VecN) { let o = A_meta[13u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_8(i: u32) -> VecN { let o = A_meta[14u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_8(i: u32, v: VecN) { let o = A_meta[14u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_9(i: u32) -> VecN { let o = A_meta[15u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_9(i: u32, v: VecN) { let o = A_meta[15u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_10(i: u32) -> VecN { let o = A_meta[16u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_10(i: u32, v: VecN) { let o = A_meta[16u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_11(i: u32) -> VecN { let o = A_meta[17u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_spring_11(i: u32, v: VecN) { let o = A_meta[17u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_spring_key_0(i: u32) -> Real { let o = A_meta[18u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_0(i: u32, v: Real) { let o = A_meta[18u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_key_1(i: u32) -> Real { let o = A_meta[19u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_1(i: u32, v: Real) { let o = A_meta[19u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_key_2(i: u32) -> Real { let o = A_meta[20u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_2(i: u32, v: Real) { let o = A_meta[20u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_key_3(i: u32) -> Real { let o = A_meta[21u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_3(i: u32, v: Real) { let o = A_meta[21u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_key_4(i: u32) -> Real { let o = A_meta[22u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_4(i: u32, v: Real) { let o = A_meta[22u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_key_5(i: u32) -> Real { let o = A_meta[23u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_5(i: u32, v: Real) { let o = A_meta[23u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_key_6(i: u32) -> Real { let o = A_meta[24u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_6(i: u32, v: Real) { let o = A_meta[24u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_key_7(i: u32) -> Real { let o = A_meta[25u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_7(i: u32, v: Real) { let o = A_meta[25u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_key_8(i: u32) -> Real { let o = A_meta[26u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_8(i: u32, v: Real) { let o = A_meta[26u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_key_9(i: u32) -> Real { let o = A_meta[27u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_9(i: u32, v: Real) { let o = A_meta[27u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_key_10(i: u32) -> Real { let o = A_meta[28u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_10(i: u32, v: Real) { let o = A_meta[28u] + 1u * i; A_data[o + 0u] = v; }
fn A_spring_key_11(i: u32) -> Real { let o = A_meta[29u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_spring_key_11(i: u32, v: Real) { let o = A_meta[29u] + 1u * i; A_data[o + 0u] = v; }
fn A_wall_spring_0(i: u32) -> VecN { let o = A_meta[30u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_wall_spring_0(i: u32, v: VecN) { let o = A_meta[30u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_wall_spring_1(i: u32) -> VecN { let o = A_meta[31u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_wall_spring_1(i: u32, v: VecN) { let o = A_meta[31u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_wall_spring_2(i: u32) -> VecN { let o = A_meta[32u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_wall_spring_2(i: u32, v: VecN) { let o = A_meta[32u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_wall_spring_key_0(i: u32) -> Real { let o = A_meta[33u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_wall_spring_key_0(i: u32, v: Real) { let o = A_meta[33u] + 1u * i; A_data[o + 0u] = v; }
fn A_wall_spring_key_1(i: u32) -> Real { let o = A_meta[34u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_wall_spring_key_1(i: u32, v: Real) { let o = A_meta[34u] + 1u * i; A_data[o + 0u] = v; }
fn A_wall_spring_key_2(i: u32) -> Real { let o = A_meta[35u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_wall_spring_key_2(i: u32, v: Real) { let o = A_meta[35u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_0(i: u32) -> MatN { let o = A_meta[36u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_0(i: u32, v: MatN) { let o = A_meta[36u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_1(i: u32) -> MatN { let o = A_meta[37u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_1(i: u32, v: MatN) { let o = A_meta[37u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_2(i: u32) -> MatN { let o = A_meta[38u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_2(i: u32, v: MatN) { let o = A_meta[38u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_3(i: u32) -> MatN { let o = A_meta[39u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_3(i: u32, v: MatN) { let o = A_meta[39u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_4(i: u32) -> MatN { let o = A_meta[40u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_4(i: u32, v: MatN) { let o = A_meta[40u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_5(i: u32) -> MatN { let o = A_meta[41u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_5(i: u32, v: MatN) { let o = A_meta[41u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_6(i: u32) -> MatN { let o = A_meta[42u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_6(i: u32, v: MatN) { let o = A_meta[42u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_7(i: u32) -> MatN { let o = A_meta[43u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_7(i: u32, v: MatN) { let o = A_meta[43u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_8(i: u32) -> MatN { let o = A_meta[44u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_8(i: u32, v: MatN) { let o = A_meta[44u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_9(i: u32) -> MatN { let o = A_meta[45u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_9(i: u32, v: MatN) { let o = A_meta[45u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_10(i: u32) -> MatN { let o = A_meta[46u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_10(i: u32, v: MatN) { let o = A_meta[46u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_11(i: u32) -> MatN { let o = A_meta[47u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_roll_11(i: u32, v: MatN) { let o = A_meta[47u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_roll_key_0(i: u32) -> Real { let o = A_meta[48u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_0(i: u32, v: Real) { let o = A_meta[48u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_key_1(i: u32) -> Real { let o = A_meta[49u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_1(i: u32, v: Real) { let o = A_meta[49u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_key_2(i: u32) -> Real { let o = A_meta[50u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_2(i: u32, v: Real) { let o = A_meta[50u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_key_3(i: u32) -> Real { let o = A_meta[51u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_3(i: u32, v: Real) { let o = A_meta[51u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_key_4(i: u32) -> Real { let o = A_meta[52u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_4(i: u32, v: Real) { let o = A_meta[52u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_key_5(i: u32) -> Real { let o = A_meta[53u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_5(i: u32, v: Real) { let o = A_meta[53u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_key_6(i: u32) -> Real { let o = A_meta[54u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_6(i: u32, v: Real) { let o = A_meta[54u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_key_7(i: u32) -> Real { let o = A_meta[55u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_7(i: u32, v: Real) { let o = A_meta[55u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_key_8(i: u32) -> Real { let o = A_meta[56u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_8(i: u32, v: Real) { let o = A_meta[56u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_key_9(i: u32) -> Real { let o = A_meta[57u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_9(i: u32, v: Real) { let o = A_meta[57u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_key_10(i: u32) -> Real { let o = A_meta[58u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_10(i: u32, v: Real) { let o = A_meta[58u] + 1u * i; A_data[o + 0u] = v; }
fn A_roll_key_11(i: u32) -> Real { let o = A_meta[59u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_roll_key_11(i: u32, v: Real) { let o = A_meta[59u] + 1u * i; A_data[o + 0u] = v; }
fn A_wall_roll_0(i: u32) -> MatN { let o = A_meta[60u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_wall_roll_0(i: u32, v: MatN) { let o = A_meta[60u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_wall_roll_1(i: u32) -> MatN { let o = A_meta[61u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_wall_roll_1(i: u32, v: MatN) { let o = A_meta[61u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_wall_roll_2(i: u32) -> MatN { let o = A_meta[62u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_wall_roll_2(i: u32, v: MatN) { let o = A_meta[62u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_wall_roll_key_0(i: u32) -> Real { let o = A_meta[63u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_wall_roll_key_0(i: u32, v: Real) { let o = A_meta[63u] + 1u * i; A_data[o + 0u] = v; }
fn A_wall_roll_key_1(i: u32) -> Real { let o = A_meta[64u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_wall_roll_key_1(i: u32, v: Real) { let o = A_meta[64u] + 1u * i; A_data[o + 0u] = v; }
fn A_wall_roll_key_2(i: u32) -> Real { let o = A_meta[65u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_wall_roll_key_2(i: u32, v: Real) { let o = A_meta[65u] + 1u * i; A_data[o + 0u] = v; }
fn A_m(i: u32) -> Real { let o = A_meta[66u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_m(i: u32, v: Real) { let o = A_meta[66u] + 1u * i; A_data[o + 0u] = v; }
fn A_inertia(i: u32) -> Real { let o = A_meta[67u] + 1u * i; return Real(A_data[o + 0u]); }
fn A_set_inertia(i: u32, v: Real) { let o = A_meta[67u] + 1u * i; A_data[o + 0u] = v; }
fn A_stiffness(i: u32) -> Real { let o = A_meta[68u]; return Real(A_data[o + 0u]); }
fn A_e_star(i: u32) -> Real { let o = A_meta[69u]; return Real(A_data[o + 0u]); }
fn A_zeta(i: u32) -> Real { let o = A_meta[70u]; return Real(A_data[o + 0u]); }
fn A_mu(i: u32) -> Real { let o = A_meta[71u]; return Real(A_data[o + 0u]); }
fn A_mu_r(i: u32) -> Real { let o = A_meta[72u]; return Real(A_data[o + 0u]); }
fn A_eta_t(i: u32) -> Real { let o = A_meta[73u]; return Real(A_data[o + 0u]); }
fn A_stiffness_ratio(i: u32) -> Real { let o = A_meta[74u]; return Real(A_data[o + 0u]); }
fn A_g(i: u32) -> VecN { let o = A_meta[75u]; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_damping(i: u32) -> Real { let o = A_meta[76u]; return Real(A_data[o + 0u]); }
fn A_d_v(i: u32) -> VecN { let o = A_meta[77u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_v(i: u32, v: VecN) { let o = A_meta[77u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spin(i: u32) -> MatN { let o = A_meta[78u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_spin(i: u32, v: MatN) { let o = A_meta[78u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_spring_0(i: u32) -> VecN { let o = A_meta[79u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_0(i: u32, v: VecN) { let o = A_meta[79u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spring_1(i: u32) -> VecN { let o = A_meta[80u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_1(i: u32, v: VecN) { let o = A_meta[80u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spring_2(i: u32) -> VecN { let o = A_meta[81u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_2(i: u32, v: VecN) { let o = A_meta[81u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spring_3(i: u32) -> VecN { let o = A_meta[82u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_3(i: u32, v: VecN) { let o = A_meta[82u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spring_4(i: u32) -> VecN { let o = A_meta[83u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_4(i: u32, v: VecN) { let o = A_meta[83u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spring_5(i: u32) -> VecN { let o = A_meta[84u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_5(i: u32, v: VecN) { let o = A_meta[84u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spring_6(i: u32) -> VecN { let o = A_meta[85u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_6(i: u32, v: VecN) { let o = A_meta[85u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spring_7(i: u32) -> VecN { let o = A_meta[86u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_7(i: u32, v: VecN) { let o = A_meta[86u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spring_8(i: u32) -> VecN { let o = A_meta[87u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_8(i: u32, v: VecN) { let o = A_meta[87u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spring_9(i: u32) -> VecN { let o = A_meta[88u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_9(i: u32, v: VecN) { let o = A_meta[88u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spring_10(i: u32) -> VecN { let o = A_meta[89u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_10(i: u32, v: VecN) { let o = A_meta[89u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_spring_11(i: u32) -> VecN { let o = A_meta[90u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_spring_11(i: u32, v: VecN) { let o = A_meta[90u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_wall_spring_0(i: u32) -> VecN { let o = A_meta[91u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_wall_spring_0(i: u32, v: VecN) { let o = A_meta[91u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_wall_spring_1(i: u32) -> VecN { let o = A_meta[92u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_wall_spring_1(i: u32, v: VecN) { let o = A_meta[92u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_wall_spring_2(i: u32) -> VecN { let o = A_meta[93u] + 3u * i; return VecN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u]); }
fn A_set_d_wall_spring_2(i: u32, v: VecN) { let o = A_meta[93u] + 3u * i; A_data[o + 0u] = v[0]; A_data[o + 1u] = v[1]; A_data[o + 2u] = v[2]; }
fn A_d_roll_0(i: u32) -> MatN { let o = A_meta[94u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_0(i: u32, v: MatN) { let o = A_meta[94u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_roll_1(i: u32) -> MatN { let o = A_meta[95u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_1(i: u32, v: MatN) { let o = A_meta[95u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_roll_2(i: u32) -> MatN { let o = A_meta[96u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_2(i: u32, v: MatN) { let o = A_meta[96u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_roll_3(i: u32) -> MatN { let o = A_meta[97u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_3(i: u32, v: MatN) { let o = A_meta[97u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_roll_4(i: u32) -> MatN { let o = A_meta[98u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_4(i: u32, v: MatN) { let o = A_meta[98u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_roll_5(i: u32) -> MatN { let o = A_meta[99u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_5(i: u32, v: MatN) { let o = A_meta[99u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_roll_6(i: u32) -> MatN { let o = A_meta[100u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_6(i: u32, v: MatN) { let o = A_meta[100u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_roll_7(i: u32) -> MatN { let o = A_meta[101u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_7(i: u32, v: MatN) { let o = A_meta[101u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_roll_8(i: u32) -> MatN { let o = A_meta[102u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_8(i: u32, v: MatN) { let o = A_meta[102u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_roll_9(i: u32) -> MatN { let o = A_meta[103u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_9(i: u32, v: MatN) { let o = A_meta[103u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_roll_10(i: u32) -> MatN { let o = A_meta[104u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_10(i: u32, v: MatN) { let o = A_meta[104u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_roll_11(i: u32) -> MatN { let o = A_meta[105u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_roll_11(i: u32, v: MatN) { let o = A_meta[105u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_wall_roll_0(i: u32) -> MatN { let o = A_meta[106u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_wall_roll_0(i: u32, v: MatN) { let o = A_meta[106u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_wall_roll_1(i: u32) -> MatN { let o = A_meta[107u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_wall_roll_1(i: u32, v: MatN) { let o = A_meta[107u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
fn A_d_wall_roll_2(i: u32) -> MatN { let o = A_meta[108u] + 9u * i; return MatN(A_data[o + 0u], A_data[o + 1u], A_data[o + 2u], A_data[o + 3u], A_data[o + 4u], A_data[o + 5u], A_data[o + 6u], A_data[o + 7u], A_data[o + 8u]); }
fn A_set_d_wall_roll_2(i: u32, v: MatN) { let o = A_meta[108u] + 9u * i; A_data[o + 0u] = v[0][0]; A_data[o + 1u] = v[0][1]; A_data[o + 2u] = v[0][2]; A_data[o + 3u] = v[1][0]; A_data[o + 4u] = v[1][1]; A_data[o + 5u] = v[1][2]; A_data[o + 6u] = v[2][0]; A_data[o + 7u] = v[2][1]; A_data[o + 8u] = v[2][2]; }
@group(0) @binding(2) var<storage, read> B_data: array<f32>;
@group(0) @binding(3) var<storage, read> B_meta: array<u32>;
fn B_x(i: u32) -> VecN { let o = B_meta[1u] + 3u * i; return VecN(B_data[o + 0u], B_data[o + 1u], B_data[o + 2u]); }
fn B_normal(i: u32) -> VecN { let o = B_meta[2u] + 3u * i; return VecN(B_data[o + 0u], B_data[o + 1u], B_data[o + 2u]); }
fn B_t1(i: u32) -> VecN { let o = B_meta[3u] + 3u * i; return VecN(B_data[o + 0u], B_data[o + 1u], B_data[o + 2u]); }
fn B_t2(i: u32) -> VecN { let o = B_meta[4u] + 3u * i; return VecN(B_data[o + 0u], B_data[o + 1u], B_data[o + 2u]); }
fn B_half(i: u32) -> Real { let o = B_meta[5u]; return Real(B_data[o + 0u]); }
fn B_id(i: u32) -> Real { let o = B_meta[6u] + 1u * i; return Real(B_data[o + 0u]); }
struct AccA { d_v: VecN, d_spin: MatN }
fn wendland_c2_shape(l_q: Real) -> Real {
    return (powi(dsl_max((1.0 - (0.5 * l_q)), 0.0), 4) * (((2.0 * l_q) + 1.0)));
}
fn wendland_c2_derivative(l_q: Real) -> Real {
    return (((-5.0) * l_q) * powi(dsl_max((1.0 - (0.5 * l_q)), 0.0), 3));
}
fn tile_overlap(l_r_ab: VecN, l_normal: VecN, l_t1: VecN, l_t2: VecN, l_half: Real, l_radius: Real) -> Real {
    let l_d = dot(l_r_ab, l_normal);
    let l_o = (l_r_ab - (l_d * l_normal));
    var l_overlap = 0.0;
    if ((((l_d > 0.0) && (abs(dot(l_o, l_t1)) <= l_half)) && (abs(dot(l_o, l_t2)) <= l_half))) {
        l_overlap = (l_radius - l_d);
    }
    return l_overlap;
}
fn hertz_normal_force(l_overlap: Real, l_rate: Real, l_m_eff: Real, l_r_eff: Real, l_stiffness: Real, l_e_star: Real, l_zeta: Real) -> Real {
    let l_root = sqrt((l_r_eff * l_overlap));
    return (((((4.0 / 3.0) * l_e_star) * l_root) * l_overlap) + (((1.8257418583505538 * l_zeta) * sqrt((((2.0 * l_m_eff) * l_e_star) * l_root))) * l_rate));
}
fn law_NormalForce(l_overlap: Real, l_rate: Real, l_m_eff: Real, l_r_eff: Real, l_stiffness: Real, l_e_star: Real, l_zeta: Real) -> Real {
    return hertz_normal_force(l_overlap, l_rate, l_m_eff, l_r_eff, l_stiffness, l_e_star, l_zeta);
}
fn coulomb_friction(l_v_t: VecN, l_normal_force: Real, l_m_eff: Real, l_eta_t: Real, l_mu: Real) -> VecN {
    let l_slip = length(l_v_t);
    let l_force = dsl_min(((l_m_eff * l_eta_t) * l_slip), (l_mu * dsl_max(l_normal_force, 0.0)));
    return (((0.0 - (l_force / dsl_max(l_slip, 1e-30)))) * l_v_t);
}
fn spin_rate(l_d: VecN, l_f: VecN, l_inertia: Real) -> MatN {
    return (((1.0 / l_inertia)) * ((outer(l_f, l_d) - outer(l_d, l_f))));
}
fn rolling_rate(l_w_rel: MatN, l_normal_force: Real, l_r_eff: Real, l_inertia: Real, l_eta_t: Real, l_mu_r: Real) -> MatN {
    let l_omega = sqrt((0.5 * trace((transpose(l_w_rel) * l_w_rel))));
    let l_torque = dsl_min(((l_inertia * l_eta_t) * l_omega), ((l_mu_r * l_r_eff) * dsl_max(l_normal_force, 0.0)));
    return (((0.0 - (l_torque / ((l_inertia * dsl_max(l_omega, 1e-30)))))) * l_w_rel);
}
fn pair_wall_contact(i: u32, j: u32, k: Pair, acc: ptr<function, AccA>) {
    let l_overlap = tile_overlap(k.r_ab, B_normal(j), B_t1(j), B_t2(j), B_half(j), A_radius(i));
    if ((l_overlap > 0.0)) {
        let l_n = B_normal(j);
        let l_rate = (0.0 - dot(A_v(i), l_n));
        let l_e_star = (2.0 * A_e_star(i));
        let l_f_n = law_NormalForce(l_overlap, l_rate, A_m(i), A_radius(i), A_stiffness(i), l_e_star, A_zeta(i));
        (*acc).d_v += (((l_f_n / A_m(i))) * l_n);
    }
}
fn pair_wall_friction(i: u32, j: u32, k: Pair, acc: ptr<function, AccA>) {
    let l_overlap = tile_overlap(k.r_ab, B_normal(j), B_t1(j), B_t2(j), B_half(j), A_radius(i));
    if ((l_overlap > 0.0)) {
        let l_n = B_normal(j);
        let l_rate = (0.0 - dot(A_v(i), l_n));
        let l_e_star = (2.0 * A_e_star(i));
        let l_f_n = law_NormalForce(l_overlap, l_rate, A_m(i), A_radius(i), A_stiffness(i), l_e_star, A_zeta(i));
        let l_slip = (A_v(i) - (A_radius(i) * ((A_spin(i) * l_n))));
        let l_f_t = coulomb_friction((l_slip - (dot(l_slip, l_n) * l_n)), l_f_n, A_m(i), A_eta_t(i), A_mu(i));
        (*acc).d_v += (l_f_t / A_m(i));
        (*acc).d_spin += spin_rate((((0.0 - A_radius(i))) * l_n), l_f_t, A_inertia(i));
    }
}
fn pair_wall_rolling_resistance(i: u32, j: u32, k: Pair, acc: ptr<function, AccA>) {
    let l_overlap = tile_overlap(k.r_ab, B_normal(j), B_t1(j), B_t2(j), B_half(j), A_radius(i));
    if ((l_overlap > 0.0)) {
        let l_n = B_normal(j);
        let l_rate = (0.0 - dot(A_v(i), l_n));
        let l_e_star = (2.0 * A_e_star(i));
        let l_f_n = law_NormalForce(l_overlap, l_rate, A_m(i), A_radius(i), A_stiffness(i), l_e_star, A_zeta(i));
        (*acc).d_spin += rolling_rate(A_spin(i), l_f_n, A_radius(i), A_inertia(i), A_eta_t(i), A_mu_r(i));
    }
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
            pair_wall_contact(i, j, k, &acc);
            pair_wall_friction(i, j, k, &acc);
            pair_wall_rolling_resistance(i, j, k, &acc);
        }
    }
    A_set_d_spin(i, A_d_spin(i) + acc.d_spin);
    A_set_d_v(i, A_d_v(i) + acc.d_v);
}
