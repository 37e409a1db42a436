//! Snapshots of the WGSL the macros generate for the built-in methods, composed per pass
//! of the built-in scenes, so that any change in code generation shows up in review as a
//! diff of `tests/snapshots/`. After an intended change:
//! `SPH_UPDATE_SNAPSHOTS=1 cargo test --test suite wgsl_snapshots`, and review the diff.

use sph::methods::kernels::*;
use sph::scenes::tank::{DensityDiffusion, DensityModel, TankSetup};
use sph::Kernel;
use std::path::{Path, PathBuf};

fn slug(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.ends_with('_') {
            out.push('_');
        }
    }
    out.trim_matches('_').chars().take(80).collect()
}

fn check<K: Kernel>(name: &str, setup: &TankSetup) {
    let tank = setup.build::<f32, K>().unwrap();
    check_modules(name, &tank.scene.wgsl_modules());
}

fn check_modules(name: &str, modules: &[(String, String)]) {
    let dir: PathBuf = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/snapshots")
        .join(name);
    let update = std::env::var_os("SPH_UPDATE_SNAPSHOTS").is_some();
    if update {
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
    }
    let mut expected = Vec::new();
    for (i, (pass, source)) in modules.iter().enumerate() {
        let file = dir.join(format!("{i:02}_{}.wgsl", slug(pass)));
        let text = format!("// {pass}\n{source}");
        expected.push(file.file_name().unwrap().to_owned());
        if update {
            std::fs::write(&file, &text).unwrap();
            continue;
        }
        let old = std::fs::read_to_string(&file).unwrap_or_else(|_| {
            panic!(
                "no snapshot {}: run `SPH_UPDATE_SNAPSHOTS=1 cargo test --test suite wgsl_snapshots` and review it",
                file.display()
            )
        });
        if old != text {
            let line = old
                .lines()
                .zip(text.lines())
                .position(|(a, b)| a != b)
                .unwrap_or(old.lines().count().min(text.lines().count()));
            panic!(
                "the generated WGSL of `{pass}` changed ({}, first at line {}):\n  was: {}\n  now: {}\n\
                 If intended: `SPH_UPDATE_SNAPSHOTS=1 cargo test --test suite wgsl_snapshots`, and review the diff.",
                file.display(),
                line + 1,
                old.lines().nth(line).unwrap_or("<end>"),
                text.lines().nth(line).unwrap_or("<end>")
            );
        }
    }
    let mut present: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    present.sort();
    expected.sort();
    assert_eq!(
        present,
        expected,
        "stale or missing snapshots in {}",
        dir.display()
    );
}

#[test]
fn dam_break_wcsph_molteni_colagrossi() {
    check::<WendlandC2>("dam_break", &TankSetup::dam_break(8));
}

#[test]
fn hydrostatic_wcsph_antuono() {
    check::<WendlandC2>("hydrostatic", &TankSetup::hydrostatic(8));
}

#[test]
fn summation_density_cubic_spline() {
    let s = TankSetup {
        density: DensityModel::Summation,
        diffusion: DensityDiffusion::None,
        ..TankSetup::dam_break(8)
    };
    check::<CubicSpline>("summation_density", &s);
}

#[test]
fn wendland_c4_and_quintic_kernels() {
    let s = TankSetup {
        alpha: 0.0,
        diffusion: DensityDiffusion::None,
        ..TankSetup::dam_break(8)
    };
    check::<WendlandC4>("wendland_c4", &s);
    check::<QuinticSpline>("quintic_spline", &s);
}

#[test]
fn granular_linear_2d_and_hertz_3d() {
    use sph::scenes::granular::ContactLaw;
    use sph::scenes::granular_cases::{ColumnSetup, RockTankSetup};
    let tank = RockTankSetup::default().build::<f32, WendlandC2>().unwrap();
    check_modules("granular_tank", &tank.scene.wgsl_modules());
    let mut column = ColumnSetup::default();
    column.material.law = ContactLaw::Hertz {
        young: 1e7,
        poisson: 0.3,
    };
    let column = column.build::<f32, WendlandC2>().unwrap();
    check_modules("granular_column_hertz", &column.scene.wgsl_modules());
}
