//! The shapes against each other and against exact counts; the files read back.

use super::*;
use crate::Vector;

type V2 = Vector<f64, 2>;
type V3 = Vector<f64, 3>;

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("sph-geometry-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn sorted<const D: usize>(mut v: Vec<Vector<f64, D>>) -> Vec<Vector<f64, D>> {
    v.sort_by(|a, b| a.as_slice().partial_cmp(b.as_slice()).unwrap());
    v
}

#[test]
fn a_box_fills_its_lattice_and_its_walls_round_the_corners() {
    let lattice = Lattice::new(0.1).unwrap();
    let b = Cuboid::new([0.0, 0.0], [1.0, 0.5]).unwrap();
    let fluid: Vec<V2> = fill(&b, lattice).unwrap();
    assert_eq!(fluid.len(), 50);
    assert!(fluid
        .iter()
        .all(|p| p[0] > 0.0 && p[0] < 1.0 && p[1] > 0.0 && p[1] < 0.5));
    // Three layers round a 10 x 5 block: 16 x 11 - 50, less the one point at each corner
    // farther than three spacings from the box (2.5 spacings along both axes).
    let wall: Vec<V2> = wall_layers(&b, lattice, 3).unwrap();
    assert_eq!(wall.len(), 16 * 11 - 50 - 4);
}

#[test]
fn a_polygon_samples_as_the_box_it_outlines() {
    let lattice = Lattice::new(0.1).unwrap();
    let b = Cuboid::new([0.0, 0.0], [1.0, 0.5]).unwrap();
    // Clockwise, and closed by repeating the first corner.
    let p = Polygon::new(vec![
        [0.0, 0.0],
        [0.0, 0.5],
        [1.0, 0.5],
        [1.0, 0.0],
        [0.0, 0.0],
    ])
    .unwrap();
    assert_eq!(p.corners().len(), 4);
    assert!((p.area() + 0.5).abs() < 1e-15);
    let (f1, f2): (Vec<V2>, Vec<V2>) = (fill(&b, lattice).unwrap(), fill(&p, lattice).unwrap());
    assert_eq!(f1, f2);
    let (w1, w2): (Vec<V2>, Vec<V2>) = (
        wall_layers(&b, lattice, 3).unwrap(),
        wall_layers(&p, lattice, 3).unwrap(),
    );
    assert_eq!(w1, w2);
}

/// A lattice through the boundary: each point on an edge is fluid or wall, never both.
#[test]
fn a_point_on_the_boundary_is_inside_or_a_wall_not_both() {
    let lattice = Lattice::new(0.1).unwrap().with_origin([-0.05, -0.05]);
    let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
    let hole = Cuboid::new([0.3, 0.3], [0.6, 0.6]).unwrap();
    let shapes: Vec<Box<dyn Shape<2>>> =
        vec![Box::new(square.clone()), Box::new(difference(square, hole))];
    for shape in &shapes {
        let inside: Vec<V2> = fill(shape.as_ref(), lattice).unwrap();
        let wall: Vec<V2> = wall_layers(shape.as_ref(), lattice, 2).unwrap();
        assert!(wall.iter().all(|p| !inside.contains(p)), "a point in both");
        // Every lattice point near the square is one or the other.
        let near = (-2..=12)
            .flat_map(|i| (-2..=12).map(move |j| (i, j)))
            .filter(|(i, j)| (0..=10).contains(i) && (0..=10).contains(j))
            .count();
        assert!(
            inside.len() + wall.len() >= near,
            "{} + {} < {near}",
            inside.len(),
            wall.len()
        );
    }
}

#[test]
fn a_triangle_holds_its_area() {
    let dp = 0.01;
    let t = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [0.3, 0.8]]).unwrap();
    let n = fill::<f64, 2>(&t, Lattice::new(dp).unwrap()).unwrap().len() as f64;
    let expected = 0.4 / (dp * dp);
    // The lattice miscounts by about the points along the boundary (perimeter / dp = 250).
    assert!((n - expected).abs() < 100.0, "{n} points for {expected}");
}

#[test]
fn bad_polygons_are_refused_with_the_reason() {
    let err = |c: Vec<[f64; 2]>| Polygon::new(c).unwrap_err().to_string();
    assert!(err(vec![[0.0, 0.0], [1.0, 0.0]]).contains("at least 3 corners"));
    assert!(err(vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]).contains("no area"));
    let bow_tie = err(vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]);
    assert!(bow_tie.contains("cross"), "{bow_tie}");
    assert!(err(vec![[0.0, 0.0], [f64::NAN, 0.0], [0.0, 1.0]]).contains("not a finite"));
}

/// A box from 0 to `size` as 12 triangles, outward.
fn cube_triangles(size: [f64; 3]) -> (Vec<[f64; 3]>, Vec<[usize; 3]>) {
    let v: Vec<[f64; 3]> = (0..8)
        .map(|i| std::array::from_fn(|k| if (i >> k) & 1 == 1 { size[k] } else { 0.0 }))
        .collect();
    let quads = [
        [0, 2, 3, 1], // z = 0
        [4, 5, 7, 6], // z = 1
        [0, 1, 5, 4], // y = 0
        [2, 6, 7, 3], // y = 1
        [0, 4, 6, 2], // x = 0
        [1, 3, 7, 5], // x = 1
    ];
    let t = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    (v, t)
}

/// A latitude-longitude sphere: poles and `rings` - 1 rings of `around` vertices.
fn uv_sphere(center: [f64; 3], r: f64, rings: usize, around: usize) -> TriangleMesh {
    let mut v = vec![
        [center[0], center[1], center[2] + r],
        [center[0], center[1], center[2] - r],
    ];
    for i in 1..rings {
        let theta = std::f64::consts::PI * i as f64 / rings as f64;
        for j in 0..around {
            let phi = 2.0 * std::f64::consts::PI * j as f64 / around as f64;
            v.push([
                center[0] + r * theta.sin() * phi.cos(),
                center[1] + r * theta.sin() * phi.sin(),
                center[2] + r * theta.cos(),
            ]);
        }
    }
    let at = |i: usize, j: usize| 2 + (i - 1) * around + j % around;
    let mut t = Vec::new();
    for j in 0..around {
        t.push([0, at(1, j), at(1, j + 1)]);
        t.push([1, at(rings - 1, j + 1), at(rings - 1, j)]);
        for i in 1..rings - 1 {
            t.push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            t.push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    TriangleMesh::new(v, t).unwrap()
}

fn write_binary_stl(path: &std::path::Path, v: &[[f64; 3]], t: &[[usize; 3]]) {
    let tris: Vec<stl_io::Triangle> = t
        .iter()
        .map(|t| stl_io::Triangle {
            normal: stl_io::Normal::new([0.0; 3]),
            vertices: t.map(|i| stl_io::Vertex::new(v[i].map(|x| x as f32))),
        })
        .collect();
    let mut f = std::fs::File::create(path).unwrap();
    stl_io::write_stl(&mut f, tris.iter()).unwrap();
}

fn write_ascii_stl(path: &std::path::Path, v: &[[f64; 3]], t: &[[usize; 3]]) {
    let mut s = String::from("solid cube\n");
    for t in t {
        s.push_str("facet normal 0 0 0\n outer loop\n");
        for &i in t {
            s.push_str(&format!("  vertex {} {} {}\n", v[i][0], v[i][1], v[i][2]));
        }
        s.push_str(" endloop\nendfacet\n");
    }
    s.push_str("endsolid cube\n");
    std::fs::write(path, s).unwrap();
}

#[test]
fn an_stl_cube_samples_as_the_box_binary_and_ascii() {
    // The lattice's rays run along the cube's face diagonals: the parity test must not
    // count a crossing twice or not at all there.
    let size = [0.4, 0.3, 0.2];
    let (v, t) = cube_triangles(size);
    let lattice = Lattice::new(0.05).unwrap();
    let b = Cuboid::new([0.0; 3], size).unwrap();
    let box_fill: Vec<V3> = fill(&b, lattice).unwrap();
    let box_wall: Vec<V3> = wall_layers(&b, lattice, 2).unwrap();
    assert_eq!(box_fill.len(), 8 * 6 * 4);
    for (name, write) in [
        ("cube_binary.stl", write_binary_stl as fn(&_, &_, &_)),
        ("cube_ascii.stl", write_ascii_stl),
    ] {
        let path = temp(name);
        write(&path, &v, &t);
        let mesh = TriangleMesh::from_stl(&path).unwrap();
        assert_eq!(mesh.triangle_count(), 12);
        assert_eq!(fill::<f64, 3>(&mesh, lattice).unwrap(), box_fill, "{name}");
        assert_eq!(
            wall_layers::<f64, 3>(&mesh, lattice, 2).unwrap(),
            box_wall,
            "{name}"
        );
    }
}

#[test]
fn an_stl_sphere_holds_the_lattice_points_of_the_ball_it_approximates() {
    let (c, r) = ([0.013, -0.02, 0.007], 0.5);
    let (rings, around) = (24, 48);
    let mesh = uv_sphere(c, r, rings, around);
    let dp = 0.04;
    let lattice = Lattice::new(dp).unwrap();
    // The polyhedron lies between the sphere and a sphere smaller by its largest gap (a
    // quad's centre is inside by about r (1 - cos(pi / rings) cos(pi / around))).
    let gap = r
        * (1.0
            - (std::f64::consts::PI / rings as f64).cos()
                * (std::f64::consts::PI / around as f64).cos());
    let inner = Ball::new(c, r - gap).unwrap();
    let outer = Ball::new(c, r).unwrap();
    let inside: Vec<V3> = fill(&mesh, lattice).unwrap();
    let must: Vec<V3> = fill(&inner, lattice).unwrap();
    let may: Vec<V3> = fill(&outer, lattice).unwrap();
    let radius = |p: &V3| (p - V3::from(c)).norm();
    assert!(
        inside.iter().all(|p| radius(p) < r),
        "a point outside the sphere"
    );
    assert!(
        must.iter().all(|p| inside.contains(p)),
        "a point of the inner ball missed"
    );
    assert!(inside.len() <= may.len());
    println!(
        "{} inside, {} in the inner ball, {} in the ball",
        inside.len(),
        must.len(),
        may.len()
    );
    // The walls: outside the polyhedron, within two spacings of it.
    let wall: Vec<V3> = wall_layers(&mesh, lattice, 2).unwrap();
    assert!(wall
        .iter()
        .all(|p| radius(p) > r - gap - 1e-12 && radius(p) < r + 2.0 * dp));
    assert!(wall.iter().all(|p| !inside.contains(p)));
    let shell =
        (4.0 / 3.0 * std::f64::consts::PI * ((r + 2.0 * dp).powi(3) - r.powi(3))) / dp.powi(3);
    let n = wall.len() as f64;
    assert!(
        (n / shell - 1.0).abs() < 0.1,
        "{n} wall points for a shell of {shell:.0}"
    );
}

#[test]
fn an_open_surface_is_refused() {
    let (v, mut t) = cube_triangles([1.0; 3]);
    t.pop();
    let err = TriangleMesh::new(v.clone(), t).err().unwrap().to_string();
    assert!(
        err.contains("not closed") && err.contains("3 edges"),
        "{err}"
    );
    let path = temp("not_an_stl.stl");
    std::fs::write(&path, b"solid x\nfacet normal oops\n").unwrap();
    let err = TriangleMesh::from_stl(&path).err().unwrap().to_string();
    assert!(err.contains("not_an_stl.stl"), "{err}");
}

#[test]
fn a_tank_minus_an_obstacle() {
    let lattice = Lattice::new(0.02).unwrap();
    let tank = Cuboid::new([0.0, 0.0], [1.0, 0.6]).unwrap();
    let obstacle = Ball::new([0.5, 0.3], 0.1).unwrap();
    let water = difference(tank.clone(), obstacle.clone());
    let all: Vec<V2> = fill(&tank, lattice).unwrap();
    let hole: Vec<V2> = fill(&obstacle, lattice).unwrap();
    let left: Vec<V2> = fill(&water, lattice).unwrap();
    assert_eq!(left.len(), all.len() - hole.len());
    assert!(left.iter().all(|p| (p - V2::new(0.5, 0.3)).norm() > 0.1));
    // The walls of the water: the tank's and the obstacle's outer layers, no point twice.
    let wall: Vec<V2> = wall_layers(&water, lattice, 3).unwrap();
    let in_obstacle = wall
        .iter()
        .filter(|p| (*p - V2::new(0.5, 0.3)).norm() < 0.1)
        .count();
    let ring: Vec<V2> = fill(&obstacle, lattice).unwrap();
    let ring = ring
        .iter()
        .filter(|p| (*p - V2::new(0.5, 0.3)).norm() >= 0.1 - 3.0 * 0.02)
        .count();
    assert_eq!(in_obstacle, ring);
    assert_eq!(
        sorted(wall.clone())
            .windows(2)
            .filter(|w| w[0] == w[1])
            .count(),
        0
    );
    // A union of two boxes is the box they make.
    let u = union(vec![
        Box::new(Cuboid::new([0.0, 0.0], [0.5, 0.6]).unwrap()),
        Box::new(Cuboid::new([0.5, 0.0], [1.0, 0.6]).unwrap()),
    ])
    .unwrap();
    assert_eq!(fill::<f64, 2>(&u, lattice).unwrap(), all);
    assert_eq!(
        wall_layers::<f64, 2>(&u, lattice, 2).unwrap(),
        wall_layers::<f64, 2>(&tank, lattice, 2).unwrap()
    );
    let i = intersection(vec![Box::new(tank), Box::new(obstacle)]).unwrap();
    assert_eq!(fill::<f64, 2>(&i, lattice).unwrap(), hole);
}

#[test]
fn sampling_refuses_what_it_cannot_do() {
    assert!(Lattice::<2>::new(-0.1).is_err());
    let b = Cuboid::new([0.0, 0.0], [0.01, 0.01]).unwrap();
    let err = fill::<f64, 2>(&b, Lattice::new(0.1).unwrap().with_origin([0.05, 0.05])).unwrap_err();
    assert!(err.to_string().contains("no lattice point"), "{err}");
    let err = fill::<f64, 2>(&b, Lattice::new(1e-7).unwrap()).unwrap_err();
    assert!(err.to_string().contains("larger spacing"), "{err}");
    assert!(Cuboid::new([0.0, 0.0], [0.0, 1.0]).is_err());
}

#[test]
fn a_csv_set_reads_back_with_its_fields_and_its_errors_name_the_line() {
    let path = temp("set.csv");
    std::fs::write(
        &path,
        "x, y, v:0, v:1, rho\n0.5, 1.0, 0.1, -0.2, 1000\n1.5, 2.0, 0.3, 0.4, 1001\n",
    )
    .unwrap();
    let set = ParticleSet::<2>::read(&path).unwrap();
    assert_eq!(set.len(), 2);
    assert_eq!(set.positions, vec![[0.5, 1.0], [1.5, 2.0]]);
    assert_eq!(
        set.vector::<f64>("v").unwrap(),
        vec![V2::new(0.1, -0.2), V2::new(0.3, 0.4)]
    );
    assert_eq!(set.scalar::<f64>("rho").unwrap(), vec![1000.0, 1001.0]);
    let err = set.scalar::<f64>("p").unwrap_err().to_string();
    assert!(
        err.contains("no field `p`") && err.contains("v, rho"),
        "{err}"
    );
    // ParaView's names, a 3D set with z = 0 into 2D.
    std::fs::write(&path, "\"Points:0\",\"Points:1\",\"Points:2\"\n1,2,0\n").unwrap();
    assert_eq!(
        ParticleSet::<2>::read(&path).unwrap().positions,
        vec![[1.0, 2.0]]
    );
    for (text, says) in [
        ("x,y\n1,2\n3,nan\n", "line 3"),
        ("x,y\n1,2\n3,oops\n", "`oops` is not a number"),
        ("x,rho\n1,2\n", "a 2D scene needs 2"),
        ("x,y,z\n1,2,3\n", "coordinate 2 = 3"),
        ("x,y,v:1\n1,2,3\n", "component 0"),
        ("x,y\n1,2,3\n", "line 2"),
    ] {
        std::fs::write(&path, text).unwrap();
        let err = ParticleSet::<2>::read(&path).unwrap_err().to_string();
        assert!(err.contains(says), "{text:?}: {err}");
    }
}
