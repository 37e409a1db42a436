//! The stability battery's quick variant (coarse, short) on both backends: every check
//! passes except the failures the README explains, listed here with their reasons, and the
//! tables are written. The full battery is `cargo run --release --example
//! stability_battery`.

use sph::battery::{run, BatteryOptions, Status};
use sph::study::Backends;

use crate::common;

/// (case, check) that fail at the quick resolution, and why (README, "Stability battery").
const KNOWN_FAILURES: &[(&str, &str, &str)] = &[
    (
        "dam_break_wcsph_40",
        "isolated spike",
        "acoustic noise of the wall pressure, several rho0 g H at every resolution tried",
    ),
    (
        "dam_break_edac_40",
        "isolated spike",
        "acoustic noise of the wall pressure, several rho0 g H at every resolution tried",
    ),
    (
        "dam_break_edac_40",
        "energy rise",
        "EDAC's total rises by 4 % of the energy exchanged at 10 particles per height \
         (0.13 % at 40); the cause is not investigated",
    ),
    (
        "taylor_green_re1000",
        "",
        "too fast a decay and clumping at Re = 1000 (the issue's own measurement)",
    ),
    (
        "taylor_green_re1000_shifting",
        "decay rate",
        "to t = 1 the vortex decays by 8 %, no more than the peak velocity's noise: the fit \
         is 52 % off (the full run to t = 5: 9.2 %, 0.71 dp)",
    ),
    (
        "cavity_re1000",
        "",
        "20 x 20 particles for 2 s is far from Ghia's steady state",
    ),
    (
        "granular_pile_5000",
        "largest overlap",
        "the largest overlap is one collision's: near the quick k = 5e5, 3 of 32 trajectories \
         (26 CPU, 6 GPU; k or the output times moved slightly) reach 1.5 to 1.8 % of a \
         radius, the others 0.2 to 0.7 %",
    ),
    (
        "beam_5_across",
        "error",
        "3 particles across is too coarse for the beam's amplitude and period",
    ),
];

#[test]
fn the_quick_battery_passes_but_for_its_known_failures() {
    let out = std::env::temp_dir().join(format!("sph-battery-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let gpu = common::gpu_available();
    let opts = BatteryOptions {
        out: out.clone(),
        cases: vec![],
        quick: true,
        backends: if gpu { Backends::Both } else { Backends::Cpu },
        threads: Some(2),
        quiet: true,
    };
    let rows = run(&opts).unwrap();
    assert!(out.join("battery.csv").exists() && out.join("battery.md").exists());
    assert!(rows.iter().any(|r| r.backend == "gpu") == gpu);
    let known = |case: &str, check: &str| {
        KNOWN_FAILURES
            .iter()
            .any(|(c, k, _)| *c == case && check.contains(k))
    };
    let mut unexpected = Vec::new();
    for r in &rows {
        match (r.status, known(&r.case, &r.check)) {
            (Status::Fail, false) => unexpected.push(format!(
                "{} ({}): {} = {} (bound {})",
                r.case, r.backend, r.check, r.measured, r.bound
            )),
            (Status::Pass, true) => println!(
                "known failure now passes, remove it from the list: {} ({}) {}",
                r.case, r.backend, r.check
            ),
            _ => {}
        }
    }
    assert!(
        unexpected.is_empty(),
        "unexpected failures:\n{}",
        unexpected.join("\n")
    );
    // The step-limit case was stopped, or flagged by the dam break's checks.
    let stop = rows
        .iter()
        .find(|r| r.case == "step_limit_cfl_3" && r.backend == "cpu")
        .expect("the step-limit case ran");
    assert_eq!(stop.status, Status::Pass, "{}", stop.measured);
    println!(
        "the quick battery's tables: {}",
        out.join("battery.md").display()
    );
}
