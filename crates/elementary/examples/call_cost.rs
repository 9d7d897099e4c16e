//! Instructions per call of `sin_cos`, `sin_cos_pair` and `tanh` against std, independent of the machine's
//! load: each `measured_*` function makes 10^5 calls on the bench's argument distributions
//! (`benches/args.rs`, 1024 arguments cycled). Under callgrind:
//!
//! ```sh
//! cargo build --release -p hydroarm-elementary --example call_cost
//! valgrind --tool=callgrind --callgrind-out-file=cg.out target/release/examples/call_cost
//! callgrind_annotate --inclusive=yes cg.out | grep measured_
//! ```
//!
//! and each function's inclusive count divided by 10^5 is the cost of one call plus the loop's
//! own few instructions (`measured_loop`). `call_cost <set>` runs only that tanh set
//! (`joint_friction`, `contact`, `small_0.75`, `mid_0.75_19`).
use std::hint::black_box;

#[path = "../benches/args.rs"]
mod args;

const CALLS: usize = 100_000;

/// The loop alone (load, black_box, sum), to subtract.
#[inline(never)]
fn measured_loop(xs: &[f64]) -> f64 {
    (0..CALLS).map(|i| black_box(xs[i % args::N])).sum()
}

#[inline(never)]
fn measured_sin_cos_std(xs: &[f64]) -> f64 {
    (0..CALLS)
        .map(|i| {
            let (s, c) = black_box(xs[i % args::N]).sin_cos();
            s + c
        })
        .sum()
}

#[inline(never)]
fn measured_sin_cos_elementary(xs: &[f64]) -> f64 {
    (0..CALLS)
        .map(|i| {
            let (s, c) = hydroarm_elementary::sin_cos(black_box(xs[i % args::N]));
            s + c
        })
        .sum()
}

/// `CALLS` angles, two per call of `sin_cos_pair` (the loop's own instructions per angle
/// are those of `measured_loop`).
#[inline(never)]
fn measured_sin_cos_pair(xs: &[f64]) -> f64 {
    (0..CALLS / 2)
        .map(|i| {
            let x = [black_box(xs[(2 * i) % args::N]), black_box(xs[(2 * i + 1) % args::N])];
            let [(s0, c0), (s1, c1)] = hydroarm_elementary::sin_cos_pair(x);
            (s0 + c0) + (s1 + c1)
        })
        .sum()
}

#[inline(never)]
fn measured_tanh_std(xs: &[f64]) -> f64 {
    (0..CALLS).map(|i| black_box(xs[i % args::N]).tanh()).sum()
}

#[inline(never)]
fn measured_tanh_elementary(xs: &[f64]) -> f64 {
    (0..CALLS)
        .map(|i| hydroarm_elementary::tanh(black_box(xs[i % args::N])))
        .sum()
}

fn main() {
    let angles = args::angles();
    println!("loop {:e}", measured_loop(&angles));
    println!(
        "sin_cos std {:e} elementary {:e}",
        measured_sin_cos_std(&angles),
        measured_sin_cos_elementary(&angles)
    );
    println!("sin_cos_pair {:e}", measured_sin_cos_pair(&angles));
    for (name, xs) in args::tanh_sets() {
        // one pair of calls per set; callgrind_annotate sums them, so run one set per process
        if std::env::args().nth(1).as_deref().map_or(true, |s| s == name) {
            println!(
                "tanh {name} std {:e} elementary {:e}",
                measured_tanh_std(&xs),
                measured_tanh_elementary(&xs)
            );
        }
    }
}
