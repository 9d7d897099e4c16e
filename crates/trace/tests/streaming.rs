//! The streaming MCAP recorder holds about one chunk, not the run: the heap it holds while
//! it writes 100,000 points of 50 signals (about 100 MB of JSON before compression) stays
//! below a bound independent of the number of points.

use hydroarm_trace::{McapRecorder, Recorder, Signal, SignalKind};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct PeakAllocator;

thread_local! {
    static TRACK: Cell<(bool, isize, isize)> = const { Cell::new((false, 0, 0)) };
}

fn account(delta: isize) {
    let _ = TRACK.try_with(|t| {
        let (on, live, peak) = t.get();
        if on {
            t.set((on, live + delta, peak.max(live + delta)));
        }
    });
}

unsafe impl GlobalAlloc for PeakAllocator {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        account(l.size() as isize);
        System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        account(-(l.size() as isize));
        System.dealloc(p, l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        account(n as isize - l.size() as isize);
        System.realloc(p, l, n)
    }
}

#[global_allocator]
static GLOBAL: PeakAllocator = PeakAllocator;

/// Peak heap bytes held at once on this thread while recording `points` points; the file size.
fn record(points: usize) -> (usize, u64) {
    let signals: Vec<Signal> = (0..50)
        .map(|j| Signal { name: format!("plant.s{j}"), kind: if j == 0 { SignalKind::Integer } else { SignalKind::Real }, ..Default::default() })
        .collect();
    let path = std::env::temp_dir().join(format!("hydroarm-streaming-{}-{points}.mcap", std::process::id()));
    TRACK.with(|t| t.set((true, 0, 0)));
    let mut rec = McapRecorder::create(&path, "run", None).unwrap();
    rec.begin(&signals).unwrap();
    let mut row = vec![0.0; signals.len()];
    for k in 0..points {
        let t = k as f64 * 1e-3;
        for (j, v) in row.iter_mut().enumerate() {
            *v = if j == 0 { k as f64 } else { (t * j as f64).sin() };
        }
        rec.record(t, &row).unwrap();
    }
    rec.finish().unwrap();
    let (_, _, peak) = TRACK.with(|t| t.replace((false, 0, 0)));
    let size = std::fs::metadata(&path).unwrap().len();
    std::fs::remove_file(&path).unwrap();
    (peak as usize, size)
}

#[test]
fn memory_does_not_grow_with_the_number_of_points() {
    let (small, small_size) = record(10_000);
    let (large, large_size) = record(100_000);
    println!("10,000 points: peak heap {small} B, file {small_size} B; 100,000 points: peak heap {large} B, file {large_size} B");
    // Ten times the points: the file grows about tenfold, the heap by less than a chunk's
    // index entries (the summary keeps one message index entry per message of the open chunk
    // and about 100 bytes per chunk written).
    assert!(large_size > 8 * small_size, "{small_size} -> {large_size}");
    assert!(large < small + (2 << 20), "{small} B -> {large} B");
    assert!(large < 16 << 20, "{large} B");
}
