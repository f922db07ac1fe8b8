//! The statistics `eval` prints: each metric's mean, sample standard deviation and the
//! half-width of its 95% interval (Student's t), and the same of paired differences.

/// Each metric's mean, sample standard deviation and the half-width of its 95% interval.
pub fn summarise(rows: &[Vec<(String, f64)>]) -> Vec<(String, (f64, f64, f64))> {
    let Some(first) = rows.first() else {
        return Vec::new();
    };
    let n = rows.len() as f64;
    first
        .iter()
        .enumerate()
        .map(|(j, (name, _))| {
            let xs: Vec<f64> = rows.iter().filter_map(|r| r.get(j).map(|x| x.1)).collect();
            let mean = xs.iter().sum::<f64>() / n;
            let var = if xs.len() > 1 {
                xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)
            } else {
                0.0
            };
            let std = var.sqrt();
            (name.clone(), (mean, std, t95(xs.len()) * std / n.sqrt()))
        })
        .collect()
}

/// Per metric, the statistics of the paired difference `b - a` (the same seed in both).
pub fn paired(
    a: &[Vec<(String, f64)>],
    b: &[Vec<(String, f64)>],
) -> Vec<(String, (f64, f64, f64))> {
    let diffs: Vec<Vec<(String, f64)>> = a
        .iter()
        .zip(b)
        .map(|(ra, rb)| {
            ra.iter()
                .filter_map(|(k, x)| {
                    rb.iter()
                        .find(|(j, _)| j == k)
                        .map(|(_, y)| (k.clone(), y - x))
                })
                .collect()
        })
        .collect();
    summarise(&diffs)
}

/// The two-sided 95% quantile of Student's t with n - 1 degrees of freedom (0 for one run,
/// whose interval is not defined and whose deviation is 0): the table below to 30 degrees,
/// then the Cornish-Fisher expansion around the normal quantile (error below 1e-4).
pub fn t95(n: usize) -> f64 {
    const T: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042,
    ];
    let df = n.saturating_sub(1);
    if df == 0 {
        return 0.0;
    }
    if let Some(t) = T.get(df - 1) {
        return *t;
    }
    let (z, d) = (1.959_963_984_540_054_f64, df as f64);
    z + (z.powi(3) + z) / (4.0 * d)
        + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * d * d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_of_known_numbers() {
        let rows: Vec<Vec<(String, f64)>> = [1.0, 2.0, 3.0, 4.0]
            .iter()
            .map(|x| vec![("m".to_string(), *x)])
            .collect();
        let s = summarise(&rows);
        assert_eq!(s[0].0, "m");
        let (mean, std, ci) = s[0].1;
        assert!((mean - 2.5).abs() < 1e-12);
        assert!((std - (5.0f64 / 3.0).sqrt()).abs() < 1e-12);
        // Student's t with 3 degrees of freedom, not the normal 1.96.
        assert!((ci - 3.182 * std / 2.0).abs() < 1e-12);
    }

    #[test]
    fn t_quantiles_match_the_table_and_tend_to_the_normal() {
        assert_eq!(t95(1), 0.0);
        assert_eq!(t95(2), 12.706);
        assert_eq!(t95(31), 2.042);
        // Published values: df 40 2.0211, 60 2.0003, 120 1.9799.
        for (n, t) in [(41, 2.0211), (61, 2.0003), (121, 1.9799)] {
            assert!((t95(n) - t).abs() < 2e-4, "df {}: {}", n - 1, t95(n));
        }
        assert!((t95(1_000_001) - 1.959_964).abs() < 1e-5);
    }

    #[test]
    fn paired_differences_are_taken_seed_by_seed() {
        let rows = |xs: &[f64]| -> Vec<Vec<(String, f64)>> {
            xs.iter().map(|x| vec![("m".to_string(), *x)]).collect()
        };
        // b - a = 1, 1, 1: the difference is exact although each side varies.
        let d = paired(&rows(&[1.0, 5.0, 9.0]), &rows(&[2.0, 6.0, 10.0]));
        assert_eq!(d[0].0, "m");
        assert_eq!(d[0].1, (1.0, 0.0, 0.0));
    }
}
