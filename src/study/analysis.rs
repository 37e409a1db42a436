//! What the rows say: the Pareto front of error against wall time, observed orders of
//! convergence, the cheapest setting that reaches an error, the cost of halving the error,
//! and a run's time predicted at another particle count.

use super::results::{counts, num, Row};

/// The runs that no other run beats in both wall time and error, fastest first (so from
/// the largest error to the smallest). Only runs whose timing counts take part.
pub fn pareto_front<'a>(rows: &[&'a Row]) -> Vec<&'a Row> {
    let mut runs: Vec<(&Row, f64, f64)> = rows
        .iter()
        .filter(|r| counts(r))
        .map(|r| {
            (
                *r,
                num(r, "wall_seconds").unwrap(),
                num(r, "error").unwrap(),
            )
        })
        .collect();
    runs.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.2.total_cmp(&b.2)));
    let mut front = Vec::new();
    let mut best = f64::INFINITY;
    for (r, _, e) in runs {
        if e < best {
            best = e;
            front.push(r);
        }
    }
    front
}

/// Least-squares slope and intercept of ln y against ln x (None with fewer than two
/// distinct positive points).
pub fn log_log_fit(points: &[(f64, f64)]) -> Option<(f64, f64)> {
    let pts: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.0 > 0.0 && p.1 > 0.0 && p.0.is_finite() && p.1.is_finite())
        .map(|p| (p.0.ln(), p.1.ln()))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let (mx, my) = pts
        .iter()
        .fold((0.0, 0.0), |s, p| (s.0 + p.0 / n, s.1 + p.1 / n));
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    if sxx <= 0.0 {
        return None;
    }
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let slope = sxy / sxx;
    Some((slope, my - slope * mx))
}

/// The observed order of convergence of one variation over the levels: the slope of
/// ln error against ln spacing, with the points it used.
pub fn order(rows: &[&Row]) -> Option<(f64, usize)> {
    let pts: Vec<(f64, f64)> = rows
        .iter()
        .filter(|r| r.get("status").map(String::as_str) == Some("ok"))
        .filter_map(|r| Some((num(r, "spacing")?, num(r, "error")?)))
        .collect();
    log_log_fit(&pts).map(|(p, _)| (p, pts.len()))
}

/// The cheapest run (by wall time) whose error is at most `target`.
pub fn cheapest<'a>(rows: &[&'a Row], target: f64) -> Option<&'a Row> {
    rows.iter()
        .filter(|r| counts(r) && num(r, "error").unwrap() <= target)
        .min_by(|a, b| {
            num(a, "wall_seconds")
                .unwrap()
                .total_cmp(&num(b, "wall_seconds").unwrap())
        })
        .copied()
}

/// Along the front, the time each halving of the error cost: from a run, the cheapest
/// run with at most half its error; (error before, error after, wall before, wall after),
/// starting at the fastest run.
pub fn halvings(front: &[&Row]) -> Vec<(f64, f64, f64, f64)> {
    let Some(first) = front.first() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let (mut e, mut w) = (
        num(first, "error").unwrap(),
        num(first, "wall_seconds").unwrap(),
    );
    while e > 0.0 {
        // The front is sorted by time, so the first run at half the error is the cheapest.
        let Some(next) = front.iter().find(|r| num(r, "error").unwrap() <= 0.5 * e) else {
            break;
        };
        let (e2, w2) = (
            num(next, "error").unwrap(),
            num(next, "wall_seconds").unwrap(),
        );
        out.push((e, e2, w, w2));
        e = e2;
        w = w2;
    }
    out
}

/// How a variation's wall time and step count grow with the particle count: the fitted
/// exponents (wall ~ N^q, steps ~ N^s) over its levels.
pub fn growth(family: &[&Row]) -> Option<(f64, f64)> {
    let ok: Vec<&&Row> = family
        .iter()
        .filter(|r| r.get("status").map(String::as_str) == Some("ok"))
        .collect();
    let wall: Vec<(f64, f64)> = ok
        .iter()
        .filter_map(|r| Some((num(r, "particles")?, num(r, "wall_seconds")?)))
        .collect();
    let steps: Vec<(f64, f64)> = ok
        .iter()
        .filter_map(|r| Some((num(r, "particles")?, num(r, "time_steps")?)))
        .collect();
    Some((log_log_fit(&wall)?.0, log_log_fit(&steps)?.0))
}

/// The wall time a run would take at `particles`: its own time scaled by (N / N_run)^q,
/// q the wall-time exponent of its variation over the levels (or, with one level only,
/// 1 + 1 / dimension for the particle-steps of a CFL step: `fallback`).
pub fn predict(
    run: &Row,
    family: &[&Row],
    particles: f64,
    fallback: f64,
) -> (f64, f64, Option<f64>) {
    let (q, s) = match growth(family) {
        Some((q, s)) => (q, Some(s)),
        None => (fallback, None),
    };
    let n = num(run, "particles").unwrap_or(1.0);
    let w = num(run, "wall_seconds").unwrap_or(0.0);
    (w * (particles / n).powf(q), q, s)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(wall: f64, error: f64) -> Row {
        [
            ("status", "ok".to_string()),
            ("wall_seconds", wall.to_string()),
            ("error", error.to_string()),
        ]
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect()
    }

    #[test]
    fn the_front_is_non_dominated_and_ordered() {
        let rows = [
            row(1.0, 0.2),
            row(2.0, 0.25),
            row(3.0, 0.1),
            row(4.0, 0.1),
            row(5.0, 0.04),
        ];
        let refs: Vec<&Row> = rows.iter().collect();
        let front = pareto_front(&refs);
        let walls: Vec<f64> = front
            .iter()
            .map(|r| num(r, "wall_seconds").unwrap())
            .collect();
        assert_eq!(walls, vec![1.0, 3.0, 5.0]);
        let h = halvings(&front);
        assert_eq!(h.len(), 2, "{h:?}");
        assert_eq!((h[0].2, h[0].3), (1.0, 3.0));
        assert_eq!((h[1].2, h[1].3), (3.0, 5.0));
    }

    #[test]
    fn a_second_order_series_fits_order_two() {
        let pts: Vec<(f64, f64)> = [0.1, 0.05, 0.025]
            .iter()
            .map(|h| (*h, 3.0 * h * h))
            .collect();
        let (p, _) = log_log_fit(&pts).unwrap();
        assert!((p - 2.0).abs() < 1e-12, "{p}");
    }
}
