/// The St. Venant-Kirchhoff strain energy per unit reference volume,
/// W = mu E:E + lambda / 2 tr(E)^2 with E = (F^T F - I) / 2, from the deformation gradient
/// F (row-major, `dim` x `dim`): what the stress `StVenantKirchhoffStress` derives from.
pub fn st_venant_kirchhoff_energy(f: &[f64], dim: usize, lambda: f64, mu: f64) -> f64 {
    let e = |i: usize, j: usize| {
        let ftf: f64 = (0..dim).map(|k| f[k * dim + i] * f[k * dim + j]).sum();
        0.5 * (ftf - if i == j { 1.0 } else { 0.0 })
    };
    let (mut ee, mut tr) = (0.0, 0.0);
    for i in 0..dim {
        tr += e(i, i);
        for j in 0..dim {
            ee += e(i, j) * e(i, j);
        }
    }
    mu * ee + 0.5 * lambda * tr * tr
}
