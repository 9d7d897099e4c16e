//! Paired statistics for the ablation study: medians and quantiles, the Wilcoxon
//! signed-rank test, the exact sign test, a seeded percentile bootstrap of the median paired
//! difference, and the verdict rule. A leaf module: it imports nothing from the harness.
//!
//! Signatures as specified for issue #23 are unchanged; added: [`try_paired_comparison`]
//! (the same with a `Result` for bad input), [`wilcoxon_signed_rank_with`] (a choice of zero
//! handling), [`ZeroMethod`], [`bootstrap`] and [`percentile_interval`] (also used by the
//! sweep's bootstrap of the mean), [`normal_sf`] and [`SplitMix64`].
//!
//! # Definitions
//!
//! * **Quantile** ([`quantile`]): Hyndman and Fan's type 7 (R's default, NumPy's `linear`):
//!   with `h = q (n - 1)` on the ascending sample `x_0 <= ... <= x_(n-1)`,
//!   `Q(q) = x_floor(h) + (h - floor h) (x_(floor h + 1) - x_floor(h))`.
//! * **Median** ([`median`]): type 7 at `q = 1/2` of the finite values (the middle value, or
//!   the mean of the two middle values); NaN if there is none.
//! * **Paired differences**: `d_i = baseline_i - candidate_i`; lower is better, so `d_i > 0`
//!   means the candidate improved on pair `i`. A pair with a non-finite value on either side
//!   is dropped and counted in [`PairedComparison::dropped`].
//! * **Relative differences**: `d_i / |baseline_i|` over the kept pairs with
//!   `baseline_i != 0`.
//! * **Bootstrap** ([`bootstrap`]): `resamples` resamples of the `n` kept pairs, drawn with
//!   replacement by a [`SplitMix64`] generator seeded with `seed` (index `floor(u n / 2^64)`
//!   for a 64-bit draw `u`, a bias below `n / 2^64`); the statistic of each resample is the
//!   median of its `d_i` (and, from the same resample, the median of its relative
//!   differences); the 95 % interval is the type 7 2.5 % and 97.5 % quantiles of the
//!   resampled medians (percentile interval). One generator, used sequentially: the same
//!   seed gives the same interval bit for bit whatever the thread count. With
//!   `resamples = 0` the interval is `[NaN, NaN]` (and the verdict `Indistinguishable`).
//! * **Wilcoxon signed-rank** ([`wilcoxon_signed_rank`]): zero differences are **dropped**
//!   (Wilcoxon's method, as the sign test does; [`ZeroMethod::Pratt`] keeps them in the
//!   ranking, see [`wilcoxon_signed_rank_with`]). The `|d_i|` are ranked with midranks for
//!   ties (exact equality of the `f64` values). `T+` is the sum of the ranks of the positive
//!   differences. If at most 30 ranks take part and no two nonzero `|d_i|` are tied, the
//!   p-value is exact: the null distribution of `T+` (each rank positive or negative with
//!   probability 1/2, independently) is counted by dynamic programming over rank sums, and
//!   `p = min(1, 2 min(P(T+ <= t), P(T+ >= t)))`. Otherwise (ties, or more than 30 ranks) the
//!   normal approximation: `E T+ = sum r_i / 2`, `Var T+ = sum r_i^2 / 4` (over the ranks that
//!   take part; with midranks this is the tie-corrected `n(n+1)(2n+1)/24 - sum (t^3 - t)/48`),
//!   `z = max(0, |T+ - E T+| - 1/2) / sqrt(Var T+)` (continuity correction of 1/2) and
//!   `p = 2 (1 - Phi(z))`, capped at 1. No nonzero difference gives `p = 1`.
//! * **Sign test** ([`sign_test`]): zeros dropped; with `n` nonzero differences of which `k`
//!   are positive, `p = min(1, 2 P(X <= min(k, n - k)))`, `X ~ Binomial(n, 1/2)` (exact sum);
//!   `p = 1` if `n = 0`.
//! * **Verdict** ([`Verdict`]): `Better` if `ci[0] > 0` and `median_difference > resolution`;
//!   `Worse` if `ci[1] < 0` and `-median_difference > resolution`; else `Indistinguishable`.
//!   The resolution is the smallest improvement that matters in practice, in the metric's
//!   unit (e.g. 1 ms of settling time, 1 % of F_d).

use serde::Serialize;

/// The verdict on a candidate against a baseline (lower is better).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Verdict {
    Better,
    Worse,
    Indistinguishable,
}

/// A candidate against a baseline over paired draws (see the module documentation).
#[derive(Clone, Debug, Serialize)]
pub struct PairedComparison {
    /// Pairs used (both values finite).
    pub n: usize,
    /// Pairs dropped (a non-finite value on either side).
    pub dropped: usize,
    /// Median of `d_i = baseline_i - candidate_i` (> 0: the candidate is lower, better).
    pub median_difference: f64,
    /// 95 % percentile bootstrap interval of that median.
    pub ci: [f64; 2],
    /// Median of `d_i / |baseline_i|` over the pairs with `baseline_i != 0` (a fraction).
    pub median_relative: f64,
    /// 95 % percentile bootstrap interval of that median.
    pub ci_relative: [f64; 2],
    /// Two-sided Wilcoxon signed-rank p-value (zeros dropped).
    pub wilcoxon_p: f64,
    /// Two-sided exact sign-test p-value (zeros dropped).
    pub sign_p: f64,
    /// The practical resolution used, in the metric's unit.
    pub resolution: f64,
    pub verdict: Verdict,
    /// Pairs with `baseline_i != 0` (those of the relative difference).
    pub n_relative: usize,
    /// Bootstrap resamples drawn.
    pub resamples: usize,
    /// Bootstrap seed.
    pub seed: u64,
}

/// SplitMix64 (Steele, Lea and Flood 2014), the bootstrap's generator.
#[derive(Clone, Debug)]
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// An index in `0..n` (`n > 0`): `floor(u n / 2^64)`.
    pub fn index(&mut self, n: usize) -> usize {
        ((self.next_u64() as u128 * n as u128) >> 64) as usize
    }
}

/// The type 7 `q`-quantile of ascending `sorted` values (see the module documentation);
/// NaN if `sorted` is empty or `q` is NaN; `q` is clamped to `[0, 1]`.
pub fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() || q.is_nan() {
        return f64::NAN;
    }
    let h = q.clamp(0.0, 1.0) * (sorted.len() - 1) as f64;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// The median of the finite values of `x` (type 7); NaN if there is none.
pub fn median(x: &[f64]) -> f64 {
    let mut s: Vec<f64> = x.iter().copied().filter(|v| v.is_finite()).collect();
    s.sort_by(f64::total_cmp);
    quantile(&s, 0.5)
}

/// [`median`] of finite values by selection instead of a sort (O(n); the same two middle
/// values in the same formula, so the same bits); reorders `x`.
fn median_in_place(x: &mut [f64]) -> f64 {
    let n = x.len();
    if n == 0 {
        return f64::NAN;
    }
    let h = 0.5 * (n - 1) as f64;
    let lo = h.floor() as usize;
    let (_, &mut a, upper) = x.select_nth_unstable_by(lo, f64::total_cmp);
    if lo + 1 >= n {
        return a;
    }
    let b = upper.iter().copied().fold(f64::INFINITY, f64::min);
    a + (h - lo as f64) * (b - a)
}

/// The `[2.5 %, 97.5 %]` type 7 quantiles of `values` (sorted in place); NaN if empty.
pub fn percentile_interval(values: &mut [f64]) -> [f64; 2] {
    values.sort_by(f64::total_cmp);
    [quantile(values, 0.025), quantile(values, 0.975)]
}

/// `resamples` bootstrap replicates of a statistic of `n` items: each replicate draws `n`
/// indices in order with `index(n)` and passes them to `statistic`. Any generator: the
/// ablation uses [`SplitMix64::index`], the sweep its ChaCha8 stream.
pub fn bootstrap(n: usize, resamples: usize, mut index: impl FnMut(usize) -> usize, mut statistic: impl FnMut(&[usize]) -> f64) -> Vec<f64> {
    let mut idx = vec![0usize; n];
    (0..resamples)
        .map(|_| {
            for i in idx.iter_mut() {
                *i = index(n);
            }
            statistic(&idx)
        })
        .collect()
}

/// How the Wilcoxon signed-rank test treats zero differences.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum ZeroMethod {
    /// Drop them before ranking (Wilcoxon's method; the default).
    Drop,
    /// Rank them with the others, then leave their ranks out of `T+` and of the null
    /// distribution (Pratt 1959): the null is conditional on the number of zeros.
    Pratt,
}

/// Two-sided Wilcoxon signed-rank p-value of the differences `d`, zeros dropped (see the
/// module documentation). Non-finite values are ignored.
pub fn wilcoxon_signed_rank(d: &[f64]) -> f64 {
    wilcoxon_signed_rank_with(d, ZeroMethod::Drop)
}

/// Midranks (1-based) of `v` in its own order.
fn midranks(v: &[f64]) -> (Vec<f64>, bool) {
    let mut order: Vec<usize> = (0..v.len()).collect();
    order.sort_by(|&a, &b| v[a].total_cmp(&v[b]));
    let mut r = vec![0.0; v.len()];
    let mut tied = false;
    let mut i = 0;
    while i < order.len() {
        let mut j = i + 1;
        while j < order.len() && v[order[j]] == v[order[i]] {
            j += 1;
        }
        // Positions i..j (0-based) share the mean of ranks i+1..=j.
        let m = (i + 1 + j) as f64 / 2.0;
        for &k in &order[i..j] {
            r[k] = m;
        }
        if j - i > 1 && v[order[i]] != 0.0 {
            tied = true;
        }
        i = j;
    }
    (r, tied)
}

/// Two-sided Wilcoxon signed-rank p-value with the given treatment of zeros.
pub fn wilcoxon_signed_rank_with(d: &[f64], zeros: ZeroMethod) -> f64 {
    let d: Vec<f64> = d.iter().copied().filter(|x| x.is_finite() && (zeros == ZeroMethod::Pratt || *x != 0.0)).collect();
    let a: Vec<f64> = d.iter().map(|x| x.abs()).collect();
    let (ranks, tied) = midranks(&a);
    // The ranks that take part: those of the nonzero differences, with their signs.
    let used: Vec<(f64, bool)> = d.iter().zip(&ranks).filter(|(x, _)| **x != 0.0).map(|(x, r)| (*r, *x > 0.0)).collect();
    if used.is_empty() {
        return 1.0;
    }
    let t_plus: f64 = used.iter().filter(|u| u.1).map(|u| u.0).sum();
    if !tied && used.len() <= 30 {
        // Every used rank is an integer (distinct nonzero |d|; Pratt's zeros rank below them).
        let rs: Vec<usize> = used.iter().map(|u| u.0 as usize).collect();
        let total: usize = rs.iter().sum();
        // counts[s] = number of sign patterns with T+ = s (at most 2^30: exact in u64).
        let mut counts = vec![0u64; total + 1];
        counts[0] = 1;
        let mut reach = 0;
        for &r in &rs {
            for s in (0..=reach).rev() {
                counts[s + r] += counts[s];
            }
            reach += r;
        }
        let t = t_plus as usize;
        let lower: u64 = counts[..=t].iter().sum();
        let upper: u64 = counts[t..].iter().sum();
        let all = (1u64 << rs.len()) as f64;
        return (2.0 * lower.min(upper) as f64 / all).min(1.0);
    }
    let mean: f64 = used.iter().map(|u| u.0).sum::<f64>() / 2.0;
    let var: f64 = used.iter().map(|u| u.0 * u.0).sum::<f64>() / 4.0;
    let z = ((t_plus - mean).abs() - 0.5).max(0.0) / var.sqrt();
    (2.0 * normal_sf(z)).min(1.0)
}

/// Two-sided exact sign-test p-value of `d` (zeros and non-finite values dropped).
pub fn sign_test(d: &[f64]) -> f64 {
    let pos = d.iter().filter(|x| x.is_finite() && **x > 0.0).count();
    let neg = d.iter().filter(|x| x.is_finite() && **x < 0.0).count();
    let n = pos + neg;
    if n == 0 {
        return 1.0;
    }
    let k = pos.min(neg);
    // P(X <= k) = sum_{i <= k} C(n, i) / 2^n, each term in logarithms (no overflow).
    let mut ln_c = 0.0f64;
    let ln2n = n as f64 * std::f64::consts::LN_2;
    let mut p = 0.0;
    for i in 0..=k {
        if i > 0 {
            ln_c += ((n - i + 1) as f64).ln() - (i as f64).ln();
        }
        p += (ln_c - ln2n).exp();
    }
    (2.0 * p).min(1.0)
}

/// `1 - Phi(z)`, the standard normal upper tail, to about 1e-15 relative accuracy:
/// `erfc(z / sqrt 2) / 2`, erfc by its power series below 3 and its continued fraction above.
pub fn normal_sf(z: f64) -> f64 {
    if z.is_nan() {
        return f64::NAN;
    }
    0.5 * erfc(z / std::f64::consts::SQRT_2)
}

fn erfc(x: f64) -> f64 {
    if x < 0.0 {
        return 2.0 - erfc(-x);
    }
    if x < 3.0 {
        // erf x = 2/sqrt(pi) exp(-x^2) sum_k 2^k x^(2k+1) / (1 3 5 ... (2k+1)), all terms > 0.
        let x2 = x * x;
        let (mut term, mut sum, mut k) = (x, x, 0.0);
        while term > 1e-17 * sum {
            k += 1.0;
            term *= 2.0 * x2 / (2.0 * k + 1.0);
            sum += term;
        }
        return 1.0 - 2.0 / std::f64::consts::PI.sqrt() * (-x2).exp() * sum;
    }
    // erfc x = exp(-x^2)/sqrt(pi) * 1/(x + (1/2)/(x + 1/(x + (3/2)/(x + 2/(x + ...))))),
    // evaluated by the modified Lentz method.
    let tiny = 1e-300;
    let mut f = x;
    let (mut c, mut dd) = (x, 0.0);
    let mut k = 1.0;
    loop {
        let a = k / 2.0;
        dd = x + a * dd;
        dd = if dd == 0.0 { tiny } else { 1.0 / dd };
        c = x + a / c;
        if c == 0.0 {
            c = tiny;
        }
        let delta = c * dd;
        f *= delta;
        if (delta - 1.0).abs() < 1e-16 || k > 500.0 {
            break;
        }
        k += 1.0;
    }
    (-x * x).exp() / std::f64::consts::PI.sqrt() / f
}

/// [`try_paired_comparison`], panicking with its message on bad input (lengths that differ,
/// a negative or NaN resolution): a caller's bug, never the data's.
pub fn paired_comparison(baseline: &[f64], candidate: &[f64], resolution: f64, resamples: usize, seed: u64) -> PairedComparison {
    try_paired_comparison(baseline, candidate, resolution, resamples, seed).unwrap_or_else(|e| panic!("paired_comparison: {e}"))
}

/// The paired comparison of `candidate` against `baseline` (lower is better; see the module
/// documentation for every definition). Errors if the lengths differ or the resolution is
/// negative or not finite.
pub fn try_paired_comparison(baseline: &[f64], candidate: &[f64], resolution: f64, resamples: usize, seed: u64) -> Result<PairedComparison, String> {
    if baseline.len() != candidate.len() {
        return Err(format!("{} baseline values but {} candidate values: the pairs must match", baseline.len(), candidate.len()));
    }
    if !(resolution >= 0.0 && resolution.is_finite()) {
        return Err(format!("the resolution must be finite and >= 0, not {resolution}"));
    }
    let pairs: Vec<(f64, f64)> = baseline.iter().zip(candidate).filter(|(b, c)| b.is_finite() && c.is_finite()).map(|(b, c)| (*b, *c)).collect();
    let dropped = baseline.len() - pairs.len();
    let d: Vec<f64> = pairs.iter().map(|(b, c)| b - c).collect();
    // The relative difference of each pair, NaN where baseline_i = 0 (left out of medians).
    let rel: Vec<f64> = pairs.iter().map(|(b, c)| if *b != 0.0 { (b - c) / b.abs() } else { f64::NAN }).collect();
    let n = d.len();
    let mut ci = [f64::NAN; 2];
    let mut ci_relative = [f64::NAN; 2];
    if n > 0 && resamples > 0 {
        let mut rng = SplitMix64(seed);
        let mut rel_medians = Vec::with_capacity(resamples);
        let mut buf = Vec::with_capacity(n);
        let mut medians = bootstrap(
            n,
            resamples,
            |n| rng.index(n),
            |idx| {
                buf.clear();
                buf.extend(idx.iter().map(|&i| rel[i]).filter(|r| !r.is_nan()));
                let m = median_in_place(&mut buf);
                if !m.is_nan() {
                    rel_medians.push(m);
                }
                buf.clear();
                buf.extend(idx.iter().map(|&i| d[i]));
                median_in_place(&mut buf)
            },
        );
        ci = percentile_interval(&mut medians);
        if !rel_medians.is_empty() {
            ci_relative = percentile_interval(&mut rel_medians);
        }
    }
    let median_difference = median(&d);
    let verdict = if ci[0] > 0.0 && median_difference > resolution {
        Verdict::Better
    } else if ci[1] < 0.0 && -median_difference > resolution {
        Verdict::Worse
    } else {
        Verdict::Indistinguishable
    };
    Ok(PairedComparison {
        n,
        dropped,
        median_difference,
        ci,
        median_relative: median(&rel),
        ci_relative,
        wilcoxon_p: wilcoxon_signed_rank(&d),
        sign_p: sign_test(&d),
        resolution,
        verdict,
        n_relative: rel.iter().filter(|r| !r.is_nan()).count(),
        resamples,
        seed,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn quantile_type_7_and_median_by_hand() {
        // [1, 2, 4, 8]: h = q (n - 1) = 3q. q = 0.5: h = 1.5 -> 2 + 0.5 (4 - 2) = 3.
        // q = 0.1: h = 0.3 -> 1 + 0.3 = 1.3. q = 1: 8; q = 0: 1.
        let s = [1.0, 2.0, 4.0, 8.0];
        assert_eq!(quantile(&s, 0.5), 3.0);
        assert!(close(quantile(&s, 0.1), 1.3, 1e-15));
        assert_eq!(quantile(&s, 1.0), 8.0);
        assert_eq!(quantile(&s, 0.0), 1.0);
        assert!(quantile(&[], 0.5).is_nan());
        assert_eq!(median(&[3.0, f64::NAN, 1.0, 2.0, f64::INFINITY]), 2.0);
        assert_eq!(median(&[4.0, 1.0]), 2.5);
        assert!(median(&[f64::NAN]).is_nan());
    }

    #[test]
    fn median_by_selection_is_the_median_bit_for_bit() {
        let mut rng = SplitMix64(3);
        for n in 1..60 {
            let x: Vec<f64> = (0..n).map(|_| (rng.next_u64() >> 11) as f64 * 1e-16 - 400.0 + (rng.index(3) as f64)).collect();
            let mut y = x.clone();
            assert_eq!(median_in_place(&mut y).to_bits(), median(&x).to_bits(), "n = {n}");
        }
        assert!(median_in_place(&mut []).is_nan());
    }

    #[test]
    fn wilcoxon_exact_small_cases() {
        // n = 5, all positive: T+ = 15 is the largest of 2^5 = 32 equally likely sums,
        // P(T+ >= 15) = 1/32, two-sided p = 2/32.
        assert_eq!(wilcoxon_signed_rank(&[1.0, 2.0, 3.0, 4.0, 5.0]), 2.0 / 32.0);
        assert_eq!(wilcoxon_signed_rank(&[-1.0, -2.5, -3.0, -4.0, -5.0]), 2.0 / 32.0);
        // n = 5, the rank-1 difference negative: T+ = 14; sums >= 14: {1..5} and {2,3,4,5}:
        // 2/32 -> p = 4/32.
        assert_eq!(wilcoxon_signed_rank(&[-0.1, 2.0, 3.0, 4.0, 5.0]), 4.0 / 32.0);
        // n = 1: p = 2 * 1/2 = 1.
        assert_eq!(wilcoxon_signed_rank(&[3.0]), 1.0);
    }

    #[test]
    fn wilcoxon_exact_agrees_with_enumerating_every_sign_pattern() {
        // An independent reference: enumerate the 2^10 sign patterns of ranks 1..10.
        let d = [0.3, -1.1, 2.0, 4.5, -0.2, 3.3, 5.0, 6.1, -7.7, 8.8];
        let mut a: Vec<(f64, bool)> = d.iter().map(|x: &f64| (x.abs(), *x > 0.0)).collect();
        a.sort_by(|x, y| x.0.total_cmp(&y.0));
        let t: usize = a.iter().enumerate().filter(|(_, x)| x.1).map(|(i, _)| i + 1).sum();
        let (mut le, mut ge) = (0u32, 0u32);
        for mask in 0u32..1024 {
            let s: usize = (0..10).filter(|i| mask >> i & 1 == 1).map(|i| i + 1).sum();
            le += (s <= t) as u32;
            ge += (s >= t) as u32;
        }
        let want = (2.0 * le.min(ge) as f64 / 1024.0).min(1.0);
        assert_eq!(wilcoxon_signed_rank(&d), want, "T+ = {t}");
    }

    #[test]
    fn wilcoxon_zeros_dropped_and_pratt() {
        // d = [0, -1, -2, 3, 4, 5].
        // Dropped: ranks 1..5, negatives {1, 2} -> T+ = 12, T- = 3. Sign patterns with
        // T- <= 3: {}, {1}, {2}, {3}, {1,2} = 5 of 32 -> p = 10/32.
        let d = [0.0, -1.0, -2.0, 3.0, 4.0, 5.0];
        assert_eq!(wilcoxon_signed_rank(&d), 10.0 / 32.0);
        assert_eq!(wilcoxon_signed_rank_with(&d, ZeroMethod::Drop), 10.0 / 32.0);
        // Pratt: the zero takes rank 1, the others 2..6; negatives {2, 3} -> T- = 5.
        // Patterns of {2..6} with sum <= 5: {}, {2}, {3}, {4}, {5}, {2,3} = 6 of 32 -> 12/32.
        assert_eq!(wilcoxon_signed_rank_with(&d, ZeroMethod::Pratt), 12.0 / 32.0);
        // All zero: no evidence, p = 1 both ways.
        assert_eq!(wilcoxon_signed_rank(&[0.0; 7]), 1.0);
        assert_eq!(wilcoxon_signed_rank_with(&[0.0; 7], ZeroMethod::Pratt), 1.0);
        assert_eq!(sign_test(&[0.0; 7]), 1.0);
    }

    #[test]
    fn wilcoxon_ties_use_the_tie_corrected_normal_approximation() {
        // d = [1, 1, 2, 2, 3, -3]: |d| midranks 1.5, 1.5, 3.5, 3.5, 5.5, 5.5.
        // T+ = 1.5 + 1.5 + 3.5 + 3.5 + 5.5 = 15.5; E = 21 / 2 = 10.5;
        // Var = sum r^2 / 4 = (2 * 2.25 + 2 * 12.25 + 2 * 30.25) / 4 = 22.375
        //     (= 6*7*13/24 - 3 * (2^3 - 2)/48 = 22.75 - 0.375).
        // z = (5 - 0.5) / sqrt(22.375) = 4.5 / 4.730222 = 0.9513296; p = 2 (1 - Phi(z))
        // = erfc(z / sqrt 2) = 0.3414371 (Python: math.erfc(0.9513295606 / math.sqrt(2))).
        let z: f64 = 4.5 / 22.375f64.sqrt();
        assert!(close(z, 0.951_329_6, 1e-7), "{z}");
        let p = wilcoxon_signed_rank(&[1.0, 1.0, 2.0, 2.0, 3.0, -3.0]);
        println!("ties p {p}");
        assert!(close(p, 0.341_437_1, 1e-7), "{p}");
    }

    #[test]
    fn wilcoxon_normal_approximation_above_30() {
        // d_i = i for i = 11..=31 and -i for i = 1..=10: n = 31 > 30, ranks = |d|.
        // T+ = 496 - 55 = 441; E = 31*32/4 = 248; Var = 31*32*63/24 = 2604;
        // z = (441 - 248 - 0.5) / sqrt(2604) = 192.5 / 51.029403 = 3.772335;
        // p = 2 (1 - Phi(3.772335)) = erfc(3.772335 / sqrt 2) = 1.61727e-4 (Python math.erfc).
        let d: Vec<f64> = (1..=31).map(|i| if i <= 10 { -(i as f64) } else { i as f64 }).collect();
        let p = wilcoxon_signed_rank(&d);
        println!("n = 31 p {p}");
        let z = 192.5 / 2604f64.sqrt();
        assert!(close(z, 3.772_335, 1e-6), "{z}");
        assert!(close(p, 1.617_27e-4, 0.000_01e-4), "{p}");
    }

    #[test]
    fn normal_tail_against_tabulated_values() {
        // 1 - Phi(z) = erfc(z / sqrt 2) / 2 (Python's math.erfc): z = 0 -> 1/2;
        // 1.959963985 -> 0.025; 1 -> 0.15865525393145707; 3 -> 1.3498980316300957e-3;
        // 5 -> 2.866515718791946e-7; 8 -> 6.220960574271819e-16.
        assert_eq!(normal_sf(0.0), 0.5);
        assert!(close(normal_sf(1.959_963_984_540_054), 0.025, 1e-15));
        assert!(close(normal_sf(1.0), 0.158_655_253_931_457, 1e-15));
        assert!(close(normal_sf(3.0) / 1.349_898_031_630_095_7e-3, 1.0, 1e-13));
        assert!(close(normal_sf(5.0) / 2.866_515_718_791_946e-7, 1.0, 1e-13));
        assert!(close(normal_sf(8.0) / 6.220_960_574_271_819e-16, 1.0, 1e-12));
        assert!(close(normal_sf(-1.0), 1.0 - 0.158_655_253_931_457, 1e-15));
    }

    #[test]
    fn sign_test_is_a_binomial_sum() {
        // n = 5 all positive: 2 * C(5,0)/32 = 2/32.
        assert_eq!(sign_test(&[1.0, 2.0, 3.0, 4.0, 5.0]), 2.0 / 32.0);
        // 8 of 10 positive (and a zero dropped): 2 (C(10,0) + C(10,1) + C(10,2)) / 1024
        // = 2 * 56 / 1024 = 0.109375.
        let d = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, -1.0, -2.0, 0.0];
        assert!(close(sign_test(&d), 0.109_375, 1e-15), "{}", sign_test(&d));
        // 5 of 10: 2 P(X <= 5) > 1 -> 1.
        let e = [1.0, 1.0, 1.0, 1.0, 1.0, -1.0, -1.0, -1.0, -1.0, -1.0];
        assert_eq!(sign_test(&e), 1.0);
        // n = 2000, 1060 positive: 2^2000 overflows f64, the sum in logarithms does not.
        // Exact: 2 sum_{i <= 940} C(2000, i) / 2^2000 = 0.007777118901978714 (Python's
        // integers: 2*sum(math.comb(2000,i) for i in range(941))/2**2000).
        let big: Vec<f64> = (0..2000).map(|i| if i < 1060 { 1.0 } else { -1.0 }).collect();
        let p = sign_test(&big);
        println!("sign n=2000 {p}");
        assert!(close(p / 0.007_777_118_901_978_714, 1.0, 1e-11), "{p}");
    }

    #[test]
    fn bootstrap_is_deterministic_and_brackets_the_median() {
        let b: Vec<f64> = (0..60).map(|i| 10.0 + (i as f64 * 0.37).sin()).collect();
        let c: Vec<f64> = b.iter().enumerate().map(|(i, x)| x - 0.5 - 0.2 * (i as f64 * 1.3).cos()).collect();
        let r1 = paired_comparison(&b, &c, 0.1, 2000, 42);
        let r2 = paired_comparison(&b, &c, 0.1, 2000, 42);
        assert_eq!(format!("{r1:?}"), format!("{r2:?}"));
        let r3 = paired_comparison(&b, &c, 0.1, 2000, 43);
        assert_ne!(r1.ci, r3.ci, "another seed draws other resamples");
        // Every d_i is in [0.3, 0.7]: the interval lies inside, around the median.
        assert!(r1.ci[0] >= 0.3 && r1.ci[1] <= 0.7 && r1.ci[0] <= r1.median_difference && r1.median_difference <= r1.ci[1], "{r1:?}");
        assert_eq!(r1.verdict, Verdict::Better);
        assert_eq!(r1.wilcoxon_p, wilcoxon_signed_rank(&b.iter().zip(&c).map(|(x, y)| x - y).collect::<Vec<_>>()));
        assert!(r1.wilcoxon_p < 1e-10);
        // 60 positive of 60: sign p = 2 / 2^60.
        assert!(close(r1.sign_p / (2.0 / 2f64.powi(60)), 1.0, 1e-12), "{}", r1.sign_p);
        // The same resamples by hand: SplitMix64(42), the median of each.
        let d: Vec<f64> = b.iter().zip(&c).map(|(x, y)| x - y).collect();
        let mut rng = SplitMix64(42);
        let mut meds: Vec<f64> = (0..2000).map(|_| median(&(0..60).map(|_| d[rng.index(60)]).collect::<Vec<_>>())).collect();
        assert_eq!(r1.ci, percentile_interval(&mut meds));
    }

    #[test]
    fn bootstrap_of_a_median_by_hand() {
        // Pairs with d = [0, 0, 1]: a resample's median is 0 when at least two of its
        // three draws are a zero (probability 1 - (1/3)^3 - 3 (1/3)^2 (2/3) = 20/27 = 0.74),
        // else 1. So the 2.5 % quantile is 0 and the 97.5 % quantile 1, and the interval
        // includes 0: Indistinguishable although the median is 0.
        let r = paired_comparison(&[1.0, 1.0, 2.0], &[1.0, 1.0, 1.0], 0.0, 4000, 7);
        assert_eq!(r.ci, [0.0, 1.0]);
        assert_eq!(r.median_difference, 0.0);
        assert_eq!(r.verdict, Verdict::Indistinguishable);
    }

    #[test]
    fn verdict_rule_on_constructed_data() {
        // Interval excludes 0 but the improvement (0.5 ms) is below the 1 ms resolution.
        let b = vec![0.300; 40];
        let c: Vec<f64> = (0..40).map(|i| 0.300 - 0.0005 - 1e-5 * (i % 5) as f64).collect();
        let r = paired_comparison(&b, &c, 1e-3, 1000, 1);
        assert!(r.ci[0] > 0.0, "{r:?}");
        assert_eq!(r.verdict, Verdict::Indistinguishable);
        // The same at a 0.1 ms resolution: Better. Swapped: Worse.
        assert_eq!(paired_comparison(&b, &c, 1e-4, 1000, 1).verdict, Verdict::Better);
        let w = paired_comparison(&c, &b, 1e-4, 1000, 1);
        assert_eq!(w.verdict, Verdict::Worse);
        assert!(w.ci[1] < 0.0 && w.median_difference < -1e-4);
        // Relative: d / |b| = 0.0005.. / 0.3.
        assert!(close(r.median_relative, (0.0005 + 2e-5) / 0.3, 1e-12), "{}", r.median_relative);
        // A big improvement whose interval includes 0 (half the pairs much better, half a
        // bit worse): Indistinguishable.
        let b2 = vec![1.0; 20];
        let c2: Vec<f64> = (0..20).map(|i| if i % 2 == 0 { 0.0 } else { 1.001 }).collect();
        let r2 = paired_comparison(&b2, &c2, 0.01, 2000, 3);
        assert!(r2.ci[0] < 0.0 && r2.ci[1] > 0.0, "{r2:?}");
        assert_eq!(r2.verdict, Verdict::Indistinguishable);
        // Ties: identical controllers -> all-zero differences: Indistinguishable, p = 1.
        let same = paired_comparison(&b2, &b2, 0.0, 500, 9);
        assert_eq!((same.median_difference, same.ci, same.wilcoxon_p, same.sign_p), (0.0, [0.0, 0.0], 1.0, 1.0));
        assert_eq!(same.verdict, Verdict::Indistinguishable);
        // No resamples: no interval, no verdict.
        let none = paired_comparison(&b, &c, 1e-4, 0, 1);
        assert!(none.ci[0].is_nan() && none.ci[1].is_nan());
        assert_eq!(none.verdict, Verdict::Indistinguishable);
    }

    #[test]
    fn non_finite_pairs_are_dropped_and_counted() {
        let b = [1.0, 2.0, f64::NAN, 4.0, 5.0, 6.0, 0.0];
        let c = [0.5, 1.0, 1.0, f64::INFINITY, 2.0, 1.0, -4.0];
        let r = paired_comparison(&b, &c, 0.0, 200, 5);
        assert_eq!((r.n, r.dropped), (5, 2));
        // Kept d = [0.5, 1, 3, 5, 4]: n = 5 distinct, all positive, exact p = 2/32.
        assert_eq!(r.wilcoxon_p, 2.0 / 32.0);
        assert_eq!(r.sign_p, 2.0 / 32.0);
        assert_eq!(r.median_difference, 3.0);
        // Relative over the 4 pairs with b != 0: 0.5/1, 1/2, 3/5, 5/6 -> median (0.5 + 0.6)/2.
        assert_eq!(r.n_relative, 4);
        assert!(close(r.median_relative, 0.55, 1e-15), "{}", r.median_relative);
        // Everything dropped: NaN medians, p = 1, Indistinguishable.
        let e = paired_comparison(&[f64::NAN], &[1.0], 0.0, 100, 1);
        assert_eq!((e.n, e.dropped, e.wilcoxon_p, e.sign_p, e.verdict), (0, 1, 1.0, 1.0, Verdict::Indistinguishable));
        assert!(e.median_difference.is_nan());
    }

    #[test]
    fn bad_input_is_an_error_naming_it() {
        let e = try_paired_comparison(&[1.0, 2.0], &[1.0], 0.0, 10, 1).unwrap_err();
        assert!(e.contains("2 baseline values but 1 candidate"), "{e}");
        let e = try_paired_comparison(&[1.0], &[1.0], -1.0, 10, 1).unwrap_err();
        assert!(e.contains("resolution"), "{e}");
        assert!(try_paired_comparison(&[1.0], &[1.0], f64::NAN, 10, 1).is_err());
    }
}
