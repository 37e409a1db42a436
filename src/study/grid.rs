//! The study's grid, read from a TOML file (`docs/accuracy_cost/grid.toml` is the shipped
//! one): per case, the example it runs, its resolution axis and levels, and one-at-a-time
//! variations around its defaults, each a set of the example's own flags.

use crate::{input, Result};
use serde::Deserialize;
use std::collections::BTreeMap;

/// The shipped grid, compiled in so the study runs from anywhere.
pub const SHIPPED_GRID: &str = include_str!("../../docs/accuracy_cost/grid.toml");

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Grid {
    #[serde(rename = "case")]
    pub cases: Vec<CaseGrid>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseGrid {
    /// The case's name in the study (`--cases`, `--case`).
    pub name: String,
    /// The example that runs it (`sph::examples::CASES`).
    pub example: String,
    /// One line on what the case checks.
    pub description: String,
    /// The headline error: a key of the summary's `errors`, relative.
    pub error: String,
    /// The summary key that measures resolution for the convergence plot (a length or a
    /// step fraction: smaller is finer).
    pub spacing: String,
    /// What `spacing` is, for the plot's axis.
    pub spacing_label: String,
    /// The resolution flag (`--particles-per-height`) and its levels, coarse to fine.
    pub resolution: String,
    pub levels: Vec<f64>,
    /// Flags of every run of the case.
    #[serde(default)]
    pub flags: String,
    /// One-at-a-time variations: axis name -> values, each the flags that make it.
    #[serde(default)]
    pub vary: BTreeMap<String, Vec<Variation>>,
    /// Axes that do not apply, and why (shown in the report).
    #[serde(default)]
    pub not_applicable: BTreeMap<String, String>,
    /// What `--quick` runs instead (the tests).
    pub quick: Option<Quick>,
}

/// A variation's flags, optionally limited to some levels (slow backends).
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum Variation {
    Flags(String),
    Limited { flags: String, levels: Vec<f64> },
}

impl Variation {
    pub fn flags(&self) -> &str {
        match self {
            Variation::Flags(f) | Variation::Limited { flags: f, .. } => f,
        }
    }
    fn at(&self, level: f64) -> bool {
        match self {
            Variation::Flags(_) => true,
            Variation::Limited { levels, .. } => levels.contains(&level),
        }
    }
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Quick {
    pub levels: Vec<f64>,
    /// Flags added after the case's own (a later flag wins in clap).
    #[serde(default)]
    pub flags: String,
    /// The axes to vary, each with its first value only.
    #[serde(default)]
    pub vary: Vec<String>,
}

/// An axis and the variations of it a study runs.
type Axis<'a> = (&'a String, Vec<&'a Variation>);

/// One run of the study.
#[derive(Clone, Debug, PartialEq)]
pub struct RunSpec {
    pub case: String,
    pub example: String,
    /// "default" or the variation's axis.
    pub axis: String,
    /// The variation's flags ("" for the default).
    pub variation: String,
    pub level: f64,
    /// The example's flags for this run, without the study's own (output, quiet).
    pub flags: Vec<String>,
}

impl RunSpec {
    /// What identifies the run in `results.csv`: a run with the same key is not run again.
    pub fn key(&self) -> String {
        format!("{} {}", self.case, self.flags.join(" "))
    }
    /// A short label: the variation at its level.
    pub fn label(&self) -> String {
        let v = if self.axis == "default" {
            "defaults".to_string()
        } else {
            self.variation.trim_start_matches("--").to_string()
        };
        format!("{v} @ {}", crate::cli::number(self.level))
    }
}

fn words(s: &str) -> Vec<String> {
    s.split_whitespace().map(str::to_string).collect()
}

impl Grid {
    pub fn parse(text: &str, origin: &str) -> Result<Grid> {
        let grid: Grid =
            toml::from_str(text).map_err(|e| crate::Error::Input(format!("{origin}: {e}")))?;
        for c in &grid.cases {
            if c.levels.is_empty() {
                return input(format!("{origin}: case `{}` has no levels", c.name));
            }
            if !c.resolution.starts_with("--") {
                return input(format!(
                    "{origin}: case `{}`: the resolution is a flag such as --particles-per-height, got `{}`",
                    c.name, c.resolution
                ));
            }
            if !crate::examples::CASES.iter().any(|e| e.name == c.example) {
                return input(format!(
                    "{origin}: case `{}` names the example `{}`, which the study cannot run: use one of {}",
                    c.name,
                    c.example,
                    crate::examples::CASES.iter().map(|e| e.name).collect::<Vec<_>>().join(", ")
                ));
            }
            if let Some(axis) = c.vary.keys().find(|a| c.not_applicable.contains_key(*a)) {
                return input(format!(
                    "{origin}: case `{}` varies `{axis}` and says it does not apply",
                    c.name
                ));
            }
        }
        Ok(grid)
    }

    pub fn case(&self, name: &str) -> Option<&CaseGrid> {
        self.cases.iter().find(|c| c.name == name)
    }

    /// The runs of the chosen cases (all when `cases` is empty), case by case, coarse
    /// levels first, so the first results come early and estimate the later ones.
    pub fn runs(&self, cases: &[String], quick: bool) -> Result<Vec<RunSpec>> {
        if let Some(bad) = cases.iter().find(|n| self.case(n).is_none()) {
            return input(format!(
                "no case `{bad}` in the grid: use {}",
                self.cases
                    .iter()
                    .map(|c| c.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        let mut runs = Vec::new();
        for c in &self.cases {
            if !cases.is_empty() && !cases.contains(&c.name) {
                continue;
            }
            let (levels, extra, axes): (Vec<f64>, String, Vec<Axis>) = if quick {
                let Some(q) = &c.quick else {
                    if cases.is_empty() {
                        continue; // --quick runs the cases that have quick settings
                    }
                    return input(format!(
                        "case `{}` has no quick settings in the grid",
                        c.name
                    ));
                };
                let axes = q
                    .vary
                    .iter()
                    .map(|a| {
                        c.vary
                            .get_key_value(a)
                            .map(|(k, v)| (k, v.iter().take(1).collect()))
                            .ok_or_else(|| {
                                crate::Error::Input(format!(
                                    "case `{}`: quick varies `{a}`, which the case does not",
                                    c.name
                                ))
                            })
                    })
                    .collect::<Result<_>>()?;
                (q.levels.clone(), q.flags.clone(), axes)
            } else {
                (
                    c.levels.clone(),
                    String::new(),
                    c.vary
                        .iter()
                        .map(|(k, v)| (k, v.iter().collect()))
                        .collect(),
                )
            };
            for &level in &levels {
                let base = {
                    let mut f = words(&c.flags);
                    f.extend(words(&extra));
                    f.push(c.resolution.clone());
                    f.push(crate::cli::number(level));
                    f
                };
                let spec = |axis: &str, variation: &str| RunSpec {
                    case: c.name.clone(),
                    example: c.example.clone(),
                    axis: axis.into(),
                    variation: variation.into(),
                    level,
                    flags: base.iter().cloned().chain(words(variation)).collect(),
                };
                runs.push(spec("default", ""));
                for (axis, values) in &axes {
                    for v in values.iter().filter(|v| quick || v.at(level)) {
                        runs.push(spec(axis, v.flags()));
                    }
                }
            }
        }
        Ok(runs)
    }
}
