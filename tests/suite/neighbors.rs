//! The cell grid finds exactly the neighbour sets of the all-pairs reference; on both
//! backends, the pair loops see exactly the neighbours within the support.

use sph::integrators::Backend;
use sph::methods::kernels::WendlandC2;
use sph::neighbors::{AllPairs, CellGrid, NeighborSearch};
use sph::{Kernel, Real, Scene, Vector};

use crate::common;
use sph::setups::Random;

/// Each particle counts its neighbours and sums their ids and squared ids: equal counts and
/// sums mean equal neighbour sets (up to coincidences the random layout makes unlikely).
#[sph::system]
pub struct Counter {
    #[position]
    pub x: Vector,
    #[constant]
    pub id: Real,
    #[aux]
    pub count: Real,
    #[aux]
    pub id_sum: Real,
    #[aux]
    pub id_sq: Real,
}

#[sph::pair]
fn count_neighbors(a: &mut Counter, b: &Counter, k: &Pair) {
    a.count += 1.0;
    a.id_sum += b.id;
    a.id_sq += b.id * b.id;
}

/// The side of the box `points` fills.
fn side<const D: usize>(n: usize, radius: f64) -> f64 {
    (n as f64).powf(1.0 / D as f64) * radius / 2.5
}

/// The distance of two points, across the faces of the box along `periodic` axes.
fn distance<const D: usize>(
    p: &Vector<f64, D>,
    q: &Vector<f64, D>,
    side: f64,
    periodic: &[usize],
) -> f64 {
    let mut r = p - q;
    for &k in periodic {
        r[k] -= side * (r[k] / side).round();
    }
    r.norm()
}

/// Random points in the box [-0.3, 0.7) side, none within 1e-4 (relative) of the support
/// radius from another, so that f32 and f64 agree on which pairs are neighbours.
fn points<const D: usize>(
    n: usize,
    radius: f64,
    seed: u64,
    periodic: &[usize],
) -> Vec<Vector<f64, D>> {
    let mut rng = Random::new(seed);
    let side = side::<D>(n, radius);
    let mut out: Vec<Vector<f64, D>> = Vec::new();
    while out.len() < n {
        let p = Vector::<f64, D>::from_fn(|_, _| side * rng.uniform() - 0.3 * side);
        if out
            .iter()
            .all(|q| (distance(&p, q, side, periodic) / radius - 1.0).abs() > 1e-4)
        {
            out.push(p);
        }
    }
    out
}

/// Exact neighbour sets on a backend, across the faces of the box along `periodic`.
fn device_neighbor_sets<T: Real, const D: usize>(backend: Backend, periodic: &[usize]) {
    let h = 0.05;
    let radius = h * WendlandC2::SUPPORT;
    let n = if D == 2 { 400 } else { 600 };
    let x = points::<D>(n, radius, 7 + D as u64, periodic);
    let side = side::<D>(n, radius);
    let mut c = Counter::<T, D>::new(x.iter().map(|p| p.map(T::of)).collect());
    c.id = (0..n).map(|i| T::of(i as f64)).collect();
    let mut scene = Scene::<T, D, WendlandC2>::new(h).unwrap();
    let hc = scene.add("points", c);
    scene.pairs(hc, hc, (CountNeighbors,));
    if !periodic.is_empty() {
        scene
            .set_periodic([-0.3 * side; D], [0.7 * side; D], periodic)
            .unwrap();
    }
    common::evaluate(&mut scene, backend);
    let c = scene.get(hc);
    let mut with_neighbors = 0;
    let mut across = 0;
    for i in 0..n {
        let (mut count, mut sum, mut sq) = (0.0, 0.0, 0.0);
        for (j, p) in x.iter().enumerate() {
            let d = distance(&x[i], p, side, periodic);
            across += usize::from(d < radius && (x[i] - p).norm() >= radius);
            if d < radius {
                count += 1.0;
                sum += j as f64;
                sq += (j * j) as f64;
            }
        }
        with_neighbors += usize::from(count > 1.0);
        let got = (c.count[i].f64(), c.id_sum[i].f64(), c.id_sq[i].f64());
        assert_eq!(
            got,
            (count, sum, sq),
            "{backend:?} {D}D periodic {periodic:?}: particle {i}"
        );
    }
    assert!(
        with_neighbors > n / 2,
        "too sparse a test: {with_neighbors} of {n}"
    );
    assert_eq!(
        across > 0,
        !periodic.is_empty(),
        "pairs across the faces: {across}"
    );
}

fn the_pair_loops_see_exactly_the_neighbors_within_the_support<T: Real>(backend: Backend) {
    device_neighbor_sets::<T, 2>(backend, &[]);
    device_neighbor_sets::<T, 3>(backend, &[]);
}

/// Periodic along both axes in 2D, along a subset (x and z) in 3D.
fn periodic_pair_loops_find_neighbors_across_the_faces<T: Real>(backend: Backend) {
    device_neighbor_sets::<T, 2>(backend, &[0, 1]);
    device_neighbor_sets::<T, 3>(backend, &[0, 2]);
}

on_both_backends!(
    the_pair_loops_see_exactly_the_neighbors_within_the_support,
    periodic_pair_loops_find_neighbors_across_the_faces
);

fn sets<N: NeighborSearch<f64, D>, const D: usize>(
    ns: &N,
    queries: &[Vector<f64, D>],
) -> Vec<Vec<usize>> {
    queries
        .iter()
        .map(|q| {
            let mut v = Vec::new();
            ns.for_each_neighbor(q, |j, _, _| v.push(j));
            v.sort();
            v
        })
        .collect()
}

fn compare<const D: usize>(seed: u64) {
    let radius = 0.1;
    let mut rng = Random::new(seed);
    let mut points: Vec<Vector<f64, D>> = (0..3000)
        .map(|_| Vector::from_fn(|_, _| rng.uniform()))
        .collect();
    // Points exactly on cell borders (multiples of the radius) and at the same place.
    for i in 0..200 {
        points.push(Vector::from_fn(|k, _| ((i * (k + 3)) % 11) as f64 * radius));
    }
    points.push(points[0]);
    let mut queries = points.clone();
    // Queries outside the points' box, near and far.
    for i in 0..200 {
        queries.push(Vector::from_fn(|k, _| {
            -0.15 + 1.3 * rng.uniform() + if i % 7 == 0 && k == 0 { 5.0 } else { 0.0 }
        }));
    }
    queries.push(Vector::from_fn(|_, _| 1.0 + 0.99 * radius));
    let mut grid = CellGrid::new(radius);
    grid.update(&points);
    let mut all = AllPairs::new(radius);
    all.update(&points);
    let (g, a) = (sets(&grid, &queries), sets(&all, &queries));
    let total: usize = a.iter().map(|s| s.len()).sum();
    assert!(
        total > queries.len(),
        "the test must find neighbours at all"
    );
    for (i, (gs, as_)) in g.iter().zip(&a).enumerate() {
        assert_eq!(gs, as_, "{D}D query {i} at {:?}", queries[i]);
    }
    // Points move outside the first box: a rebuild still agrees.
    for p in points.iter_mut() {
        *p = *p * 1.7 - Vector::from_element(0.4);
    }
    grid.update(&points);
    all.update(&points);
    assert_eq!(
        sets(&grid, &queries),
        sets(&all, &queries),
        "{D}D after the points moved"
    );
}

#[test]
fn grid_matches_all_pairs_2d() {
    compare::<2>(0x9e3779b97f4a7c15);
}

#[test]
fn grid_matches_all_pairs_3d() {
    compare::<3>(0x2545f4914f6cdd1d);
}
