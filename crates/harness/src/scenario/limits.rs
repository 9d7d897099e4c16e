//! The limits the scenario reader enforces (see `docs/scenario-validation.md`).

/// Most communication steps `(stop - start) / step` of one run.
pub const MAX_STEPS: f64 = 1e8;
/// Largest communication step, s: the controller samples its inputs once per
/// communication step (zero-order hold), so the step is its sample period; beyond 0.1 s
/// (10 Hz) it cannot track the 4 s approach nor resolve the settling metrics.
pub const MAX_STEP: f64 = 0.1;
/// `(stop - start) / step` must be within this relative distance of a whole number.
pub const STEP_ROUNDING: f64 = 1e-9;
/// Most retry levels after a discarded step: sub-steps 2, 4, ... 2^16 (65536; the
/// retries of one step then cost at most 131070 `fmi2DoStep` calls).
pub const MAX_REFINEMENTS: u32 = 16;
/// The trace a run holds in memory: (steps + 1) x (recorded signals x 8 + 32) bytes
/// must stay within this budget (4 GiB), checked before the run allocates.
pub const TRACE_MEMORY_BUDGET: u64 = 4 << 30;
/// Most sweep draws (the results of every draw are held in memory to summarize them).
pub const MAX_DRAWS: u64 = 1_000_000;
/// Most bootstrap resamples, and most resample-values `bootstrap x draws` per series.
pub const MAX_BOOTSTRAP: usize = 100_000;
pub const MAX_BOOTSTRAP_WORK: f64 = 1e9;
/// A truncated normal law must keep at least this probability mass in its window (it
/// is sampled by rejection: at most 1000 tries per number on average).
pub const MIN_TRUNCATED_MASS: f64 = 1e-3;
/// Most Nelder-Mead restarts and iterations per restart of `hydroarm tune`.
pub const MAX_RESTARTS: usize = 1024;
/// Values of one `choice` sweep law.
pub const MAX_CHOICES: usize = 1000;
pub const MAX_ITERATIONS: u64 = 1_000_000;
