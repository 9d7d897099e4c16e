//! Benchmarks of `hydroarm sweep` on the packaged FMUs (`cargo xtask package` first):
//! `sweep/table2_4draws/threads=1` and `threads=2`, four draws of the Table 2 scenario's
//! `[sweep]` (every comparison's presets on each draw: 16 coupled 5 s runs) on a rayon pool
//! of 1 and 2 threads, checkpoint file included. Runs per second per core and the speed-up
//! from 1 to 2 threads follow from the two times (printed by `scripts/sweep_bench.sh`).

use criterion::{criterion_group, criterion_main, Criterion};
use hydroarm::scenario::Scenario;
use hydroarm::sweep::Sweep;
use hydroarm::Fmus;
use std::path::Path;
use std::time::Duration;

const DRAWS: u64 = 4;

fn bench(c: &mut Criterion) {
    let s = Scenario::from_toml(hydroarm::scenario::TABLE2).unwrap();
    let dir = std::env::var_os("HYDROARM_FMU_DIR").map_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu"), Into::into);
    let f = Fmus::open(&s, &dir).expect("packaged FMUs: run cargo xtask package");
    let sweep = Sweep::new(&s, &f, Some(DRAWS), None).unwrap();
    let checkpoint = std::env::temp_dir().join(format!("hydroarm-bench-sweep-{}.partial", std::process::id()));
    let mut g = c.benchmark_group("sweep");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        g.bench_function(format!("table2_{DRAWS}draws/threads={threads}"), |b| {
            b.iter(|| {
                let _ = std::fs::remove_file(&checkpoint);
                let (r, _) = pool.install(|| sweep.run_shard((0, 1), &checkpoint, false)).unwrap();
                assert_eq!(r.len() as u64, DRAWS);
                r
            })
        });
    }
    g.finish();
    let _ = std::fs::remove_file(&checkpoint);
    println!("sweep bench: {} coupled runs per iteration ({DRAWS} draws x {} presets)", DRAWS as usize * sweep.presets.len(), sweep.presets.len());
}

criterion_group!(benches, bench);
criterion_main!(benches);
