//! Engineering axis labels: a unit scaled to the data (mm, µm, mN, mm/s, ...) so that tick
//! labels are short numbers, and tick text without `-0` or long decimal tails.

/// The display unit and factor for values up to `max_abs` in `unit`: SI prefixes m (1e-3)
/// and µ (1e-6) for the units this crate plots (`m`, `N`, `m/s`, `N m`, `rad`); other
/// units unchanged. The values are multiplied by the factor.
pub fn scale_for(unit: &str, max_abs: f64) -> (f64, String) {
    let prefixable = matches!(unit, "m" | "N" | "m/s" | "N m" | "rad" | "s");
    if !prefixable || !(max_abs.is_finite()) || max_abs == 0.0 || max_abs >= 0.5 {
        return (1.0, unit.to_string());
    }
    if max_abs >= 5e-4 {
        (1e3, format!("m{unit}"))
    } else {
        (1e6, format!("µ{unit}"))
    }
}

/// Decimals for tick labels `step` apart: enough to tell neighbours apart, no more.
pub fn decimals_for(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 0;
    }
    (-(step.log10() + 1e-9).floor()).max(0.0) as usize
}

/// `v` with `decimals` decimals, `0` for anything that rounds to zero (never `-0.0`).
pub fn tick(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        format!("{:.decimals$}", 0.0)
    } else {
        s
    }
}

/// The decimals of an axis over `range` with about `n` ticks (plotters' 1-2-5 steps).
pub fn axis_decimals(range: (f64, f64), n: usize) -> usize {
    let span = (range.1 - range.0).abs();
    if !(span > 0.0) {
        return 0;
    }
    let raw = span / n.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].iter().map(|m| m * mag).find(|s| *s >= raw * 0.999).unwrap_or(10.0 * mag);
    decimals_for(step)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_are_scaled_to_the_data() {
        assert_eq!(scale_for("m", 8e-5), (1e6, "µm".into()));
        assert_eq!(scale_for("m", 0.004), (1e3, "mm".into()));
        assert_eq!(scale_for("m", 0.3), (1e3, "mm".into()));
        assert_eq!(scale_for("m", 0.6), (1.0, "m".into()));
        assert_eq!(scale_for("N", 0.2), (1e3, "mN".into()));
        assert_eq!(scale_for("N", 12.0), (1.0, "N".into()));
        assert_eq!(scale_for("%", 0.001), (1.0, "%".into()));
        assert_eq!(scale_for("m", 0.0), (1.0, "m".into()));
    }

    #[test]
    fn ticks_have_no_negative_zero_and_no_long_tails() {
        assert_eq!(tick(-0.00001, 1), "0.0");
        assert_eq!(tick(-0.04, 1), "0.0");
        assert_eq!(tick(-0.0, 0), "0");
        assert_eq!(tick(-0.2, 1), "-0.2");
        assert_eq!(tick(80.0, 0), "80");
        assert_eq!(decimals_for(0.2), 1);
        assert_eq!(decimals_for(0.05), 2);
        assert_eq!(decimals_for(20.0), 0);
        assert_eq!(decimals_for(1.0), 0);
        // a 0..100 µm axis with 5 ticks steps by 20: no decimals; 0..0.5 by 0.1: one
        assert_eq!(axis_decimals((0.0, 100.0), 5), 0);
        assert_eq!(axis_decimals((0.0, 0.5), 5), 1);
        assert_eq!(axis_decimals((-0.3, 0.25), 10), 1);
    }
}
