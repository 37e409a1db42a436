//! The cell grid finds exactly the neighbour sets of the all-pairs reference.

use sph::neighbors::{AllPairs, CellGrid, NeighborSearch};
use sph::Vector;

mod common;
use common::Rng;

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
    let mut rng = Rng(seed);
    let mut points: Vec<Vector<f64, D>> = (0..3000)
        .map(|_| Vector::from_fn(|_, _| rng.next()))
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
            -0.15 + 1.3 * rng.next() + if i % 7 == 0 && k == 0 { 5.0 } else { 0.0 }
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
